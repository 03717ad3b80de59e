#pragma once
// The frame (docs/design.md, "The frame"): built from the world and its plan alone, it draws
// each sensor's list of passes — sky, land (the clipmap's or the reference mesh's), water,
// boats, puffs — into the frame's targets, from one level set for land and sea
// (clipmap/level_set.hpp); then the steps that read the G-buffer: the infrared images
// (lcc/infrared.hpp) and the flash ladar (ladar/ladar_frame.hpp, at its subsamples through a
// second draw of the same passes). Before drawing it brings the world to the frame's time; the
// passes read the world and hold no simulation state. Needs a current OpenGL 4.5 context.

#include "clipmap/level_set.hpp"
#include "gl/objects.hpp"
#include "ladar/ladar_frame.hpp"
#include "ladar/ladar_summary.hpp"
#include "ladar/signal_model.hpp"
#include "lcc/infrared.hpp"
#include "output/frame_images.hpp"
#include "render/clipmap_draw.hpp"
#include "render/clipmap_renderer.hpp"
#include "render/frame_targets.hpp"
#include "render/pass.hpp"
#include "render/view.hpp"
#include "world/sidecar.hpp"
#include "world/world.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace littoral::render {

class BoatPass;
class ClipmapLandPass;
class PuffPass;
class ReferenceLandPass;
class SkyPass;
class WaterPass;

struct SensorFrame {
  const SensorConfig* sensor = nullptr;  // the scene's
  SensorConfig posed;                    // at the frame's time (trajectory, boat mount)
  int frame = 0;
  geo::SensorPose pose;
  output::FrameImages images;
  FrameTimings timings;    // cpu_ms: the level set's update, the passes' uploads, the ocean
  ClipmapTimings clipmap;  // the level set: uploads, culling, the finest levels drawn
  std::vector<PassKind> passes;  // drawn, in order
  std::size_t triangles = 0;
  double fleet_ms = 0.0;   // the world's physics steps up to the frame's time
  double ocean_ms = 0.0;   // the world's ocean evaluated at it (0: already was; in timings.cpu_ms)
  double ocean_ahead_ms = 0.0;  // its evaluation on a thread of its own while the last frame drew
  std::optional<ladar::LadarSummary> ladar;  // a flash ladar's parameters and statistics
  ladar::LadarTimings ladar_timings;
};

class FrameRenderer {
 public:
  // `world` must outlive the renderer; its plan decides every pass.
  explicit FrameRenderer(world::World& world);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Frame `frame_index` of `sensor` (one of the scene's) at the scenario's time for it
  // (FramesConfig::time_of) unless `time_s` says otherwise (the fly window's clock).
  SensorFrame render(const SensorConfig& sensor, int frame_index = 0,
                     std::optional<double> time_s = std::nullopt);
  std::vector<SensorFrame> render_all(int frame_index = 0);
  // The scenario frame the caller renders after this one (none: unknown): the world then
  // evaluates the sea for it while this one draws (world::World::evaluate_ahead).
  void set_next_frame(std::optional<int> frame_index) { next_frame_ = frame_index; }
  // The time the caller's next render with an explicit time_s will ask for (the fly window's
  // clock; none: unknown): likewise, the sea for it is evaluated while this frame draws.
  void set_next_time(std::optional<double> time_s) { next_clock_s_ = time_s; }

  // Switches the infrared images on or off in the running renderer (the terrain stays loaded):
  // each band newly switched to converts the class table to in-band radiance once. Returns the
  // time that took, ms. (The visual image is compiled into the passes: it stays as planned.)
  double set_infrared(bool mwir, bool lwir);
  // Keep the G-buffer's surface attachment (normal, class) and the puffs' veil in the frame's
  // images (tests).
  void keep_surface(bool keep) { keep_surface_ = keep; }

  const world::World& world() const { return *world_; }
  // The level set; null when the plan has none (the reference mesh over a DEM without sea).
  // Sensors whose levels move to their footprint draw through a second one (last_levels()).
  const clipmap::LevelSet* levels() const { return levels_.get(); }
  // The level set the last frame was drawn through (null without one).
  const clipmap::LevelSet* last_levels() const { return last_levels_; }
  // The streaming counters of every level set (none without streaming).
  std::optional<clipmap::StreamCounters> stream_counters() const;
  const WaterPass* water() const { return water_.get(); }
  const ClipmapLandPass* clipmap_land() const { return clipmap_land_.get(); }
  // Bytes of the level set's index buffers built so far (one per region shape drawn: they depend
  // on what was drawn before, so they go to the timings, never the sidecar).
  std::size_t index_bytes() const { return geometry_ ? geometry_->index_bytes() : 0; }
  // GPU memory of the passes' level textures and buffers now (a figure of the run, not of the
  // frame: it is in `--timings`, never in a sidecar, which must not depend on what came before).
  std::size_t gpu_bytes() const;
  // The renderer, its GL and the GPU memory its passes hold, for the frame's record.
  const world::RenderRecord& record() const { return record_; }
  // What the sidecar of one of this renderer's frames is built from.
  world::FrameRecord frame_record(const SensorFrame& frame) const;

 private:
  // The level set, land and water passes of the sensors whose levels are on their footprint
  // (render.clipmap_centre), built the first time one draws: the sensors centred on themselves
  // and those centred on their footprint then do not refill each other's levels every frame.
  struct FootprintLevels {
    std::unique_ptr<clipmap::LevelSet> set;
    std::unique_ptr<ClipmapLandPass> land;
    std::unique_ptr<WaterPass> water;
  };
  std::unique_ptr<clipmap::LevelSet> make_level_set() const;
  FootprintLevels& footprint_levels();
  void build_land();
  output::FrameImages draw(const SensorView& view, SensorFrame& frame);
  // draw() through the sensor's lens: the pinhole base drawn and resampled (output/lens_remap.hpp).
  output::FrameImages draw_through_lens(const SensorView& view, SensorFrame& frame);
  void run_ladar(const SensorView& view, int frame_index, SensorFrame& frame);
  void run_infrared(const SensorView& view, SensorFrame& frame) const;
  const ladar::SignalModel& ladar_model(const SensorConfig& sensor);
  const ladar::SampleOptics& ladar_optics(const SensorConfig& sensor,
                                          const geo::PinholeIntrinsics& grid);

  world::World* world_;
  const Plan* plan_;
  bool with_visual_;
  Lighting lighting_;
  gl::Texture sky_map_;  // the visual sky map, when the scene has one
  FrameTargets targets_;
  std::unique_ptr<clipmap::LevelSet> levels_;
  std::unique_ptr<ClipmapGeometry> geometry_;
  std::unique_ptr<SkyPass> sky_;
  std::unique_ptr<ClipmapLandPass> clipmap_land_;
  std::unique_ptr<ReferenceLandPass> reference_land_;
  std::unique_ptr<WaterPass> water_;
  std::unique_ptr<BoatPass> boats_;
  std::unique_ptr<PuffPass> puffs_;
  std::map<PassKind, Pass*> passes_;
  FootprintLevels footprint_;
  // By sensor: its levels' last centre (the focus's hysteresis, while streaming).
  std::map<std::string, bool, std::less<>> on_footprint_;
  const clipmap::LevelSet* last_levels_ = nullptr;
  world::RenderRecord record_;
  std::map<std::string, ladar::SignalModel> ladars_;  // by sensor name
  std::map<std::string, ladar::SampleOptics> ladar_optics_;  // by sensor name, of its last grid
  // The infrared bands the scene asks for, converted once (the "mode switch").
  std::vector<std::pair<ImageKind, lcc::InfraredBand>> infrared_;
  std::map<ImageKind, lcc::InfraredConditions> ir_conditions_;  // read once (tables) per band
  std::optional<int> next_frame_;                               // set_next_frame
  std::optional<double> next_clock_s_;                          // set_next_time
  std::optional<double> next_time_s_;  // its time, for the frame being rendered
  bool keep_surface_ = false;
};

}  // namespace littoral::render
