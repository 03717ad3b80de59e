#include "render/clipmap_draw.hpp"

#include "clipmap/culling.hpp"
#include "clipmap/level_focus.hpp"
#include "core/log.hpp"

#include <algorithm>
#include <numbers>
#include <tuple>
#include <vector>

namespace littoral::render {
namespace {

int positive_mod(std::int64_t value, int modulus) {
  const auto r = static_cast<int>(value % modulus);
  return r < 0 ? r + modulus : r;
}

constexpr double kEarthRadiusM = 6.371e6;

// ENU (x, y) about the camera to the map frame: the affine map that matches the exact one at
// the camera and 1 km east and north of it (0.1 m off at 20 km).
struct EnuToMap {
  EnuToMap(const geo::SceneFrame& frame, const glm::dvec3& camera_enu) : camera(camera_enu) {
    const auto map_of = [&](double dx, double dy) {
      const LocalPosition m = frame.to_local(frame.enu_to_geodetic(camera + glm::dvec3{dx, dy, 0.0}));
      return glm::dvec2{m.x_m, m.y_m};
    };
    origin = map_of(0.0, 0.0);
    east = (map_of(1000.0, 0.0) - origin) / 1000.0;
    north = (map_of(0.0, 1000.0) - origin) / 1000.0;
  }
  glm::dvec2 operator()(double x, double y) const {
    return origin + (x - camera.x) * east + (y - camera.y) * north;
  }
  glm::dvec3 camera;
  glm::dvec2 origin{0.0}, east{0.0}, north{0.0};
};

// The level set's surface for the focus's march, in the camera's ENU: ENU (x, y) taken to the
// map frame (EnuToMap), and a height above the ellipsoid to ENU up by the Earth's curvature
// about the anchor, with the camera's own pair for the datum.
clipmap::SurfaceUp surface_up(clipmap::LevelSet& levels, const EnuToMap& to_map, const SensorView& view) {
  const glm::dvec3 c = view.pose.position_enu;
  const auto drop = [](double x, double y) { return (x * x + y * y) / (2.0 * kEarthRadiusM); };
  const double datum = view.pose.geodetic.height_m - c.z - drop(c.x, c.y);
  return [&levels, to_map, datum, drop](double x, double y) {
    const glm::dvec2 m = to_map(x, y);
    return levels.surface_height_m(m.x, m.y) - datum - drop(x, y);
  };
}

// Steps of half the surface's cells, at most 64 to the sensor's reach.
double focus_step_m(const clipmap::LevelSet& levels, const SensorView& view) {
  return std::max(0.5 * levels.surface_cell_m(), view.max_range_m / 64.0);
}

}  // namespace

LevelsCentre levels_centre(clipmap::LevelSet& levels, const geo::SceneFrame& frame, const SensorView& view,
                           bool was_on_footprint) {
  const LocalPosition map = frame.to_local(frame.enu_to_geodetic(view.pose.position_enu));
  const double pixel_rad = view.intrinsics.fov_x_deg * std::numbers::pi / 180.0 /
                           static_cast<double>(view.intrinsics.width_px);
  LevelsCentre centre{false, map.x_m, map.y_m, view.pose.geodetic.height_m, pixel_rad, {}};
  const bool focus = levels.options().footprint_focus;
  const bool predict = levels.has_land() && levels.land_errors().known();
  if (!focus && !predict) return centre;
  const EnuToMap to_map(frame, view.pose.position_enu);
  const clipmap::SurfaceUp surface = surface_up(levels, to_map, view);
  const clipmap::Sight sight =
      clipmap::sensor_sight(view.intrinsics, view.pose, surface, view.max_range_m, focus_step_m(levels, view));
  // The prediction's sight lines (clipmap/range_error.hpp): on the plane through the axis's hit
  // for levels on the viewer, marched to the terrain for levels on the footprint.
  const auto predict_on = [&](const std::vector<clipmap::SightHit>& hits) {
    if (!predict) return;
    for (const clipmap::SightHit& hit : hits) {
      centre.sight.push_back({to_map(hit.point_enu.x, hit.point_enu.y), hit.sin_grazing});
    }
  };
  const clipmap::LevelFocus f =
      focus ? clipmap::level_focus(sight, view.pose, surface, was_on_footprint)
            : clipmap::LevelFocus{};
  if (!f.on_footprint) {
    predict_on(sight.hits);
    return centre;
  }
  if (predict) {  // 81 marches, only for a prediction to feed
    predict_on(clipmap::terrain_sight(view.intrinsics, view.pose, surface, view.max_range_m,
                                      focus_step_m(levels, view)));
  }
  const LocalPosition at = frame.to_local(frame.enu_to_geodetic(f.centre_enu));
  log::debug("levels centred on the footprint at map ({:.0f}, {:.0f}), {:.0f} m away (gain {:.2f})",
             at.x_m, at.y_m, f.range_m, f.gain);
  centre.on_footprint = true;
  std::tie(centre.x_m, centre.y_m, centre.height_m) = std::tuple{at.x_m, at.y_m, f.range_m};
  return centre;
}

const clipmap::LevelSetUpdate& update_levels(clipmap::LevelSet& levels, const LevelsCentre& c) {
  return c.on_footprint ? levels.update_on_footprint(c.x_m, c.y_m, c.height_m, c.pixel_rad, c.sight)
                        : levels.update(c.x_m, c.y_m, c.height_m, c.pixel_rad, c.sight);
}

const clipmap::LevelSetUpdate& update_levels(clipmap::LevelSet& levels, const geo::SceneFrame& frame,
                                             const SensorView& view) {
  return update_levels(levels, levels_centre(levels, frame, view));
}

void upload_texels(GLuint texture, const clipmap::TexelUpload& upload) {
  glTextureSubImage3D(texture, 0, upload.rect.x, upload.rect.y, upload.level, upload.rect.width,
                      upload.rect.height, 1, GL_RGBA, GL_FLOAT, upload.texels.data());
}

ClipmapGeometry::ClipmapGeometry(int n) {
  vertex_array_ = gl::VertexArray::create();
  // Degenerate triangles on the outer ring: vertex side * n + k (see the vertex shaders).
  std::vector<GLuint> ring;
  for (GLuint k = 0; k + 2 < static_cast<GLuint>(n); k += 2) {
    for (GLuint side = 0; side < 4; ++side) {
      const GLuint base = side * static_cast<GLuint>(n);
      ring.insert(ring.end(), {base + k, base + k + 1, base + k + 2});
    }
  }
  boundary_count_ = static_cast<GLsizei>(ring.size());
  boundary_indices_ = gl::Buffer::create();
  glNamedBufferStorage(boundary_indices_.name(),
                       static_cast<GLsizeiptr>(ring.size() * sizeof(GLuint)), ring.data(), 0);
}

std::size_t ClipmapGeometry::index_bytes() const {
  std::size_t bytes = static_cast<std::size_t>(boundary_count_) * sizeof(GLuint);
  for (const auto& [shape, entry] : grids_) {
    bytes += static_cast<std::size_t>(entry.second) * sizeof(GLuint);
  }
  return bytes;
}

std::pair<GLuint, GLsizei> ClipmapGeometry::grid_indices(int width, int height) {
  auto& entry = grids_[{width, height}];
  if (!entry.first) {
    std::vector<GLuint> indices;
    indices.reserve(static_cast<std::size_t>(width) * height * 6);
    const auto row = static_cast<GLuint>(width + 1);
    for (GLuint j = 0; j < static_cast<GLuint>(height); ++j) {
      for (GLuint i = 0; i < static_cast<GLuint>(width); ++i) {
        const GLuint v = j * row + i;
        indices.insert(indices.end(), {v, v + 1, v + row + 1, v, v + row + 1, v + row});
      }
    }
    entry.first = gl::Buffer::create();
    glNamedBufferStorage(entry.first.name(),
                         static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
                         0);
    entry.second = static_cast<GLsizei>(indices.size());
  }
  return {entry.first.name(), entry.second};
}

ClipmapDrawStats ClipmapGeometry::draw(GLuint program, const clipmap::ClipmapLayout& layout,
                                       const clipmap::LevelStore& store,
                                       const glm::dvec2& centre_map, int first_level,
                                       const SensorView& view, const Culled& culled,
                                       const std::function<void(int level)>& per_level) {
  const glm::dvec3& camera_enu = view.pose.position_enu;
  const auto location = [&](const char* name) { return glGetUniformLocation(program, name); };
  const int n = layout.n();
  glUniform1i(location("n"), n);
  glUniform1f(location("camera_up_m"), static_cast<float>(camera_enu.z));
  glUniform1f(location("blend_width"), static_cast<float>(std::max(1, n / 10)));
  glBindVertexArray(vertex_array_.name());
  ClipmapDrawStats stats;
  const auto levels = layout.levels_around(store.viewer_cells(centre_map.x),
                                           store.viewer_cells(centre_map.y), first_level);
  const double offset = store.lattice_offset_m();
  for (const clipmap::LevelLayout& level : levels) {
    const double s = store.cell_size_m(level.level);
    const bool blends = level.level + 1 < layout.level_count();
    glUniform1i(location("level"), level.level);
    glUniform1i(location("coarsest"), !blends);
    glUniform2i(location("origin_mod_2n"), positive_mod(level.origin.x, 2 * n),
                positive_mod(level.origin.y, 2 * n));
    glUniform2i(location("origin_mod_noise"), positive_mod(level.origin.x, 64),
                positive_mod(level.origin.y, 64));  // LandCoverSplat::kNoiseCells
    glUniform2f(location("origin_rel_m"),
                static_cast<float>(static_cast<double>(level.origin.x) * s - camera_enu.x),
                static_cast<float>(static_cast<double>(level.origin.y) * s - camera_enu.y));
    glUniform1f(location("cell_m"), static_cast<float>(s));
    glUniform2f(location("viewer_cells"),
                static_cast<float>((centre_map.x - offset) / s - static_cast<double>(level.origin.x)),
                static_cast<float>((centre_map.y - offset) / s - static_cast<double>(level.origin.y)));
    glUniform1i(location("boundary"), 0);
    if (per_level) per_level(level.level);
    const auto culled_here = [&](const clipmap::Region& region) {
      return culled && culled(level, region);
    };
    for (const clipmap::Region& whole : level.regions) {
      // A block the frustum meets is culled again by pieces (clipmap/culling.hpp).
      const clipmap::DrawnPieces parts = clipmap::drawn_pieces(whole, culled_here);
      stats.regions_culled += static_cast<std::size_t>(parts.culled_count);
      for (const clipmap::Region& region : parts.drawn) {
        ++stats.regions_drawn;
        const auto [indices, count] = grid_indices(region.width, region.height);
        glVertexArrayElementBuffer(vertex_array_.name(), indices);
        glUniform2i(location("region"), region.x, region.y);
        glUniform1i(location("region_width"), region.width);
        glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
        stats.triangles += static_cast<std::size_t>(count / 3);
      }
    }
    if (blends) {
      glUniform1i(location("boundary"), 1);
      glVertexArrayElementBuffer(vertex_array_.name(), boundary_indices_.name());
      glDrawElements(GL_TRIANGLES, boundary_count_, GL_UNSIGNED_INT, nullptr);
      stats.triangles += static_cast<std::size_t>(boundary_count_ / 3);
    }
  }
  return stats;
}

}  // namespace littoral::render
