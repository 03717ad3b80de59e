#include "clipmap/level_set.hpp"

#include "core/check.hpp"
#include "core/log.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace littoral::clipmap {
namespace {

DeltaBounds widened(DeltaBounds bounds, float reach_m) {
  for (std::size_t k = 0; k < 3; ++k) {
    bounds.lo[k] -= reach_m;
    bounds.hi[k] += reach_m;
  }
  return bounds;
}

}  // namespace

int first_drawn_level(LevelDrop rule, const ClipmapLayout& layout, const LevelStore& store,
                      double height_m, double pixel_rad) {
  if (rule == LevelDrop::kNone) return 0;
  auto dropped = [&](int level) {
    const double cell = store.cell_size_m(level);
    return rule == LevelDrop::kPixel ? cell < 0.5 * height_m * pixel_rad
                                     : (layout.n() - 1) * cell < 2.5 * height_m;
  };
  const int coarsest = layout.level_count() - 1;
  int first = 0;
  while (first < coarsest && dropped(first)) ++first;
  return first;
}

LevelSet::LevelSet(const package::TerrainPackage& package, const geo::SceneFrame& frame,
                   const LevelSetOptions& options)
    : package_(&package), frame_(&frame), options_(options),
      layout_(options.n, options.water ? options.levels : std::max(options.land_levels, 1),
              options.water ? options.water_finer : 0),
      land_layout_(options.n, std::max(options.land_levels, 1)) {
  LITTORAL_CHECK(options.land_levels > 0 || options.water, "a level set with some layer");
  LITTORAL_CHECK(!options.water || options.levels >= options.water_finer + options.land_levels,
                 "the water's levels hold the land's");
  LITTORAL_CHECK(options.water || options.water_finer == 0, "finer levels only for the water");
  if (options.land_levels > 0) {
    land_ = std::make_unique<LevelStore>(package, frame, land_layout_);
    land_coverage_ = std::make_unique<LevelCoverage>(land_layout_.n(), land_layout_.level_count());
    land_errors_.n = options.n;
    land_errors_.cell_m = land_->cell_size_m(0);
    const package::PackageManifest& manifest = package.manifest();
    const bool tiled = manifest.height_error_tile_columns > 0;
    for (const package::LevelHeightError& e : manifest.height_errors) {
      land_errors_.height_error_m.push_back(e.p95_m);
      land_errors_.height_error_max_m.push_back(e.max_m);
      if (tiled) land_errors_.tile_error_max_m.push_back(e.tile_max_m);
    }
    if (tiled) {
      land_errors_.tile_columns = manifest.height_error_tile_columns;
      land_errors_.tile_rows = manifest.height_error_tile_rows;
    }
    land_errors_.slope_rad = manifest.height_error_slope_deg * std::numbers::pi / 180.0;
    // The level-0 grid's extent, map frame (the geotransform's x_min, dx, 0, y_max, 0, -dy).
    const std::array<double, 6>& g = manifest.geotransform;
    const package::LevelSize& level0 = manifest.levels.front();
    land_errors_.data_min = {g[0], g[3] + level0.height_px * g[5]};
    land_errors_.data_max = {g[0] + level0.width_px * g[1], g[3]};
  }
  if (options.water) {
    water_ = std::make_unique<LevelStore>(package, frame, layout_, StoreLayer::kWater,
                                          -options.water_finer);
    water_->set_sea_beyond_data(options.sea_beyond_data);
    water_coverage_ = std::make_unique<LevelCoverage>(layout_.n(), layout_.level_count());
  }
}

LevelSet::~LevelSet() = default;

void LevelSet::enable_streaming(const StreamOptions& options) {
  std::vector<StreamLayer> layers;
  if (land_) layers.push_back({land_.get(), land_layout_, land_offset()});
  if (water_) layers.push_back({water_.get(), layout_, 0});
  streamer_ = std::make_unique<LevelStreamer>(*package_, *frame_, std::move(layers), options);
}

// A coarsest-level node's ground height: a read that failed while streaming keeps the last
// height for a second before the read is tried again (streaming never stops for a read that
// failed, streamer.hpp).
double LevelSet::ground_at_node(std::pair<std::int64_t, std::int64_t> node) {
  if (const auto found = grounds_.find(node); found != grounds_.end()) return found->second;
  const auto now = std::chrono::steady_clock::now();
  if (ground_retry_at_ && *ground_retry_at_ > now) return ground_m_;
  const int coarsest = land_layout_.level_count() - 1;
  std::optional<Texel> cached;
  if (streamer_) cached = streamer_->cached_texel(coarsest, node.first, node.second, 0);
  try {
    const Texel texel = cached ? *cached : land_->texel_at(coarsest, node.first, node.second);
    if (grounds_.size() >= 4096) grounds_.clear();
    ground_m_ = texel[3];
    grounds_.emplace(node, ground_m_);
    ground_retry_at_.reset();
  } catch (const std::exception& e) {
    if (!streamer_) throw;
    land_->reopen_package();
    ground_retry_at_ = now + std::chrono::seconds(1);
    log::debug("streaming: the ground under the viewer cannot be read ({})", e.what());
  }
  return ground_m_;
}

double LevelSet::surface_cell_m() const {
  return land_ ? land_->cell_size_m(land_layout_.level_count() - 1) : water_->cell_size_m(layout_.level_count() - 1);
}

double LevelSet::surface_height_m(double x_m, double y_m) {
  double ground = std::nan("");
  if (land_) {
    const double s = land_->cell_size_m(land_layout_.level_count() - 1);
    const auto node = [&](double map_m) {
      return static_cast<std::int64_t>(std::llround(land_->viewer_cells(map_m) * land_->cell_size_m(0) / s));
    };
    ground = ground_at_node({node(x_m), node(y_m)});
  }
  if (!water_) return std::isnan(ground) ? 0.0 : ground;
  const double sea = water_->sea_level_m(x_m, y_m);
  return std::isnan(ground) ? sea : std::max(ground, sea);
}

const LevelSetUpdate& LevelSet::update(double x_m, double y_m, double height_m, double pixel_rad,
                                       std::span<const SightPoint> sight) {
  // Signed over land alone (as Losasso & Hoppe's height); either side of the sea surface.
  const double surface = surface_height_m(x_m, y_m);
  return update_levels(x_m, y_m, water_ ? std::abs(height_m - surface) : height_m - surface, pixel_rad, sight);
}

const LevelSetUpdate& LevelSet::update_on_footprint(double x_m, double y_m, double range_m, double pixel_rad,
                                                    std::span<const SightPoint> sight) {
  const LevelSetUpdate& u = update_levels(x_m, y_m, range_m, pixel_rad, sight);
  update_.on_footprint = true;
  return u;
}

int LevelSet::land_first_by_budget(int by_height, std::span<const SightPoint> sight, LevelSetUpdate& u) const {
  if (!land_errors_.known() || sight.empty()) return by_height;
  const int last = land_layout_.level_count() - 1;
  int first = by_height;
  if (options_.range_error_m > 0.0) {
    first = coarsest_first_within(options_.range_error_m, sight, u.centre_map, by_height, last, land_errors_);
  }
  u.land_by_budget = first - by_height;
  u.range_error_m = predicted_range_error_m(sight, u.centre_map, first, last, land_errors_);
  return first;
}

const LevelSetUpdate& LevelSet::update_levels(double x_m, double y_m, double above_m, double pixel_rad,
                                              std::span<const SightPoint> sight) {
  const auto start = std::chrono::steady_clock::now();
  update_ = LevelSetUpdate{};
  LevelSetUpdate& u = update_;
  u.centre_map = {x_m, y_m};
  u.first = first_drawn_level(options_.drop, layout_, water_ ? *water_ : *land_, above_m, pixel_rad);
  const int land_by_height =
      land_ ? land_first_by_budget(std::clamp(u.first - land_offset(), 0, land_layout_.level_count() - 1), sight, u)
            : 0;
  // The sea's waves need vertices finer than the pixels of a high sensor may: the coarsest
  // level whose cells carry them, if finer than the drop rule's.
  int water_first = u.first;
  if (water_ && options_.water_relief_cell_m > 0.0) {
    int relief = 0;
    while (relief + 1 < layout_.level_count() && water_->cell_size_m(relief + 1) <= options_.water_relief_cell_m) {
      ++relief;
    }
    water_first = std::min(water_first, relief);
  }
  if (streamer_) {
    std::vector<int> first;
    if (land_) first.push_back(land_by_height);
    if (water_) first.push_back(water_first);
    std::vector<StreamUpdate> updates = streamer_->update(x_m, y_m, first);
    if (land_) u.land = std::move(updates.front());
    if (water_) u.water = std::move(updates.back());
  } else {
    // The two layers' stores are independent: read on a thread each.
    parallel_for(2, [&](std::size_t layer) {
      if (layer == 0 && land_) u.land = update_level_data(*land_, nullptr, x_m, y_m, land_by_height, options_.toroidal);
      if (layer == 1 && water_) u.water = update_level_data(*water_, nullptr, x_m, y_m, water_first, options_.toroidal);
    });
  }
  u.data_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (land_) {
    for (const TexelUpload& upload : u.land.uploads) land_coverage_->apply(upload);
    u.land_first = u.land.first_current;
    u.land_lowered = u.land.first_current > land_by_height;
  }
  if (water_) {
    for (const TexelUpload& upload : u.water.uploads) water_coverage_->apply(upload);
    u.water_first = u.water.first_current;
    u.water_lowered = u.water.first_current > water_first;
  }
  return u;
}

DeltaBounds LevelSet::bounds(Layer layer, int level) const {
  if (layer == Layer::kLand) {
    const int l = level - land_offset();
    const bool blends = l + 1 < land_layout_.level_count();
    return blends ? merged(land_->delta_bounds(l), land_->delta_bounds(l + 1)) : land_->delta_bounds(l);
  }
  const bool blends = level + 1 < layout_.level_count();
  return widened(blends ? merged(water_->delta_bounds(level), water_->delta_bounds(level + 1))
                        : water_->delta_bounds(level),
                 options_.water_reach_m);
}

bool LevelSet::culled(Layer layer, const glm::dmat4& view_projection, const glm::dvec3& camera_enu,
                      int level, const LevelLayout& laid_out, const Region& region) const {
  if (!options_.culling) return false;
  const DeltaBounds b = bounds(layer, level);
  const double cell = layer == Layer::kLand ? land_->cell_size_m(level - land_offset())
                                            : water_->cell_size_m(level);
  if (!b.any || outside_frustum(view_projection, region_box(laid_out, region, cell, camera_enu, b)))
    return true;
  return layer == Layer::kLand
             ? !land_coverage_->any_data(level - land_offset(), laid_out.origin, region)
             : !water_coverage_->any_data(level, laid_out.origin, region);
}

}  // namespace littoral::clipmap
