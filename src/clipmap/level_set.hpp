#pragma once
// One level set for land and sea (Losasso & Hoppe 2004, sec. 2-4; docs/design.md, "One level set
// for land and sea"): a single clipmap layout over the package's lattice, snapped once a frame to
// the viewer (or to its footprint, level_focus.hpp), with one decision of the finest level drawn
// and one culling rule, whose levels carry the layers they need — the land's elevation, normals
// and classes (level_store.hpp's terrain layer) on the levels of the package's cells and
// coarser, the still water and its depth (the water layer) on every level that holds sea. Levels finer than the package's cells are the
// water's alone: the land's inner rings stripped, as the seed's "strip inner rings until the mesh
// resolution matches the data". Unified level u has cells of s_0 2^(u - f), s_0 the package's and
// f = water_finer; the land's level u - f is level u. The layout is centred on the land's finest
// level (layout.hpp), so the land's levels are exactly those of a land-only clipmap.
// Plain C++: the passes upload each layer's texels and draw (render/clipmap_land_pass.hpp,
// render/water_pass.hpp).

#include "clipmap/culling.hpp"
#include "clipmap/layout.hpp"
#include "clipmap/level_coverage.hpp"
#include "clipmap/level_drop.hpp"
#include "clipmap/level_store.hpp"
#include "clipmap/range_error.hpp"
#include "clipmap/streamer.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <chrono>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <utility>

namespace littoral::clipmap {

struct LevelSetOptions {
  int n = 255;
  int land_levels = 0;        // 0: no land layer (the reference mesh draws the land)
  bool water = false;         // a water layer on every level
  int water_finer = 0;        // levels finer than the package's cells (water only)
  int levels = 0;             // in all, with the water; at least water_finer + land_levels
  bool sea_beyond_data = true;
  LevelDrop drop = LevelDrop::kPixel;
  bool toroidal = true;       // false: every moved level refreshed whole (the baseline)
  bool culling = true;
  float water_reach_m = 0.0f;  // culling margin of the water: the waves' displacement
  // The sea's relief: the water draws levels down to this cell size however high the viewer
  // (the waves keep their height on its vertices: ocean::relief_cell_m; 0: the drop rule
  // alone). The land does not.
  double water_relief_cell_m = 0.0;
  // The levels centred on a sensor's footprint where that serves its pixels better than the
  // viewer (level_focus.hpp; the caller decides with level_focus()); false: always the viewer.
  bool footprint_focus = true;
  // The range-error budget (range_error.hpp), metres: finer land levels are dropped while the
  // predicted p95 range error of the sensor's sight lines, with each level's largest height
  // error, stays within it (0: the drop rule alone). Needs the package's height errors (prep
  // records them).
  double range_error_m = 0.0;
};

// The finest level to draw for a sensor `height_m` above the surface under it whose pixels
// subtend `pixel_rad`, by `rule` (level_drop.hpp), over levels of the cells `store` gives.
int first_drawn_level(LevelDrop rule, const ClipmapLayout& layout, const LevelStore& store,
                      double height_m, double pixel_rad);

// What one frame's update did: the level decision, and each layer's uploads from there on.
struct LevelSetUpdate {
  glm::dvec2 centre_map{0.0};  // the levels' centre, map frame: the viewer, or its footprint
  bool on_footprint = false;   // centred on the sensor's footprint (level_focus.hpp)
  int first = 0;               // the finest level by the height rule (unified)
  int land_first = 0;          // the land's finest level drawn (land levels; streaming may lower it)
  int water_first = 0;         // the water's (unified levels; the relief rule may keep it finer)
  StreamUpdate land, water;    // uploads, bytes
  // Streaming: a level's data had not arrived, and a coarser one is drawn in its place.
  bool land_lowered = false, water_lowered = false;
  // The predicted p95 range error of the land levels drawn at the sensor's sight lines
  // (range_error.hpp); NaN without sight lines or without the package's height errors.
  double range_error_m = std::numeric_limits<double>::quiet_NaN();
  int land_by_budget = 0;      // land levels the budget dropped beyond the height rule's
  double data_ms = 0.0;  // CPU: both layers' level data read (or taken from the streamer)
  bool detail_lowered() const { return land_lowered || water_lowered; }
};

class LevelSet {
 public:
  // `package` and `frame` must outlive the set.
  LevelSet(const package::TerrainPackage& package, const geo::SceneFrame& frame,
           const LevelSetOptions& options);
  ~LevelSet();

  // Streams every layer from I/O threads from now on (streamer.hpp: one pool, one byte budget).
  void enable_streaming(const StreamOptions& options);
  void set_level_drop(LevelDrop rule) { options_.drop = rule; }
  void set_culling(bool on) { options_.culling = on; }
  void set_footprint_focus(bool on) { options_.footprint_focus = on; }
  void set_range_error_budget(double metres) { options_.range_error_m = metres; }
  const LevelSetOptions& options() const { return options_; }

  const ClipmapLayout& layout() const { return layout_; }
  bool has_land() const { return land_ != nullptr; }
  bool has_water() const { return water_ != nullptr; }
  // The land's own layout (its levels 0 .. land_levels - 1 are the set's water_finer ...).
  const ClipmapLayout& land_layout() const { return land_layout_; }
  int land_offset() const { return options_.water_finer; }
  LevelStore& land_store() { return *land_; }
  const LevelStore& land_store() const { return *land_; }
  LevelStore& water_store() { return *water_; }
  const LevelStore& water_store() const { return *water_; }
  // The one streamer of every layer (null: the levels come synchronously).
  const LevelStreamer* streamer() const { return streamer_.get(); }

  // Brings the layers to a viewer at map (x, y), `height_m` above the ellipsoid, whose pixels
  // subtend `pixel_rad`: one snap, one level decision (the height above the surface under the
  // viewer: the land's, or the sea level where the sea lies above it), every layer's texels.
  // The update is kept (last_update()) until the next: the passes upload from it.
  // `sight`: the sensor's sight lines on the surface (map frame), for the range-error budget
  // and prediction (range_error.hpp); none: neither.
  const LevelSetUpdate& update(double x_m, double y_m, double height_m, double pixel_rad,
                               std::span<const SightPoint> sight = {});
  // The same with the levels centred on a point of the sensor's footprint at map (x, y),
  // `range_m` from the sensor (level_focus.hpp): the level decision takes that range for the
  // height above the surface.
  const LevelSetUpdate& update_on_footprint(double x_m, double y_m, double range_m, double pixel_rad,
                                            std::span<const SightPoint> sight = {});
  // The land levels' height errors for the prediction (empty: the package records none).
  const LandErrorModel& land_errors() const { return land_errors_; }
  const LevelSetUpdate& last_update() const { return update_; }

  // The height above the ellipsoid of the surface at map (x, y): the land's coarsest level at
  // its nearest node (read once per node; while streaming, from the coarsest cache when it
  // holds the node: no I/O on the render thread), or the sea level where the sea lies above it
  // (or where there is no land).
  double surface_height_m(double x_m, double y_m);
  // The cells of the level surface_height_m() reads (the land's coarsest, else the water's).
  double surface_cell_m() const;

  // One culling rule for every layer (culling.hpp): whether the region of a level (unified
  // index `level`, as `laid_out` places it) is outside the camera-relative frustum, with the
  // layer's delta bounds on the level and the coarser one it blends into (the water's widened
  // by its reach); a level where the layer has no data at all is culled whole, and a region
  // with nothing to draw (level_coverage.hpp: no land data, or a water region over land) is
  // culled too. Always false with culling off.
  enum class Layer { kLand, kWater };
  bool culled(Layer layer, const glm::dmat4& view_projection, const glm::dvec3& camera_enu,
              int level, const LevelLayout& laid_out, const Region& region) const;

 private:
  const LevelSetUpdate& update_levels(double x_m, double y_m, double above_m, double pixel_rad,
                                      std::span<const SightPoint> sight);
  // The land's finest level from the height rule's, by the budget; the prediction into `u`.
  int land_first_by_budget(int by_height, std::span<const SightPoint> sight, LevelSetUpdate& u) const;
  double ground_at_node(std::pair<std::int64_t, std::int64_t> node);
  // The layer's bounds on unified level `level` merged with the coarser one where it blends.
  DeltaBounds bounds(Layer layer, int level) const;

  const package::TerrainPackage* package_;
  const geo::SceneFrame* frame_;
  LevelSetOptions options_;
  ClipmapLayout layout_;
  ClipmapLayout land_layout_;
  std::unique_ptr<LevelStore> land_;
  std::unique_ptr<LevelStore> water_;
  std::unique_ptr<LevelCoverage> land_coverage_, water_coverage_;  // their texels, as uploaded
  std::unique_ptr<LevelStreamer> streamer_;  // its layers: the land's (if any), then the water's
  LandErrorModel land_errors_;
  // The ground's memo: coarsest-level nodes already read (a handful a flight: the viewer's and
  // its footprint's), the last height read.
  std::map<std::pair<std::int64_t, std::int64_t>, double> grounds_;
  double ground_m_ = 0.0;
  // Streaming: when the package could not be read for the ground, not before then.
  std::optional<std::chrono::steady_clock::time_point> ground_retry_at_;
  LevelSetUpdate update_;
};

}  // namespace littoral::clipmap
