#pragma once
// The boats of a scene: each [[boat]] table made a Vessel (hull, mass from the
// design draft, radii of gyration 0.35 B, 0.25 L, 0.25 L, added mass 5 % / 50 % / 50 % of the
// mass in surge / sway / heave, a stern thruster, the water sampled under the hull on a grid of
// L / 20 once a step unless the boat says otherwise) and moved together from the scene's start time
// on the sea the renderer draws: the FFT ocean when the scene has one (the world's, or a copy of
// its own, with the orbital velocities, advanced to each physics step: deep water, and the depth
// bands of the water under some boat, each boat feeling the depth at its centre of gravity), else
// calm water at the sea level.
// With wakes on (enable_wakes), every boat launches wave particles from the volume its hull
// sweeps (vessel/wake_sources.hpp, wake/wave_particles.hpp), lays foam where its wake breaks and
// in its trail (wake/foam_patches.hpp), and each feels the total surface:
// the sea plus every wake, its own only once it has travelled clear of it (after the time it
// takes to cover two hull lengths, 1-30 s), so boats close together push each other. The wake
// rides on the waves' lattice: at a point x it is the particles' sum at the undisplaced grid
// point p of the waves (x = p + D(p)), as the water pass draws it (render/water_pass.hpp).
// Physics runs on a fixed 1/30 s step from the start, whatever the frames asked for, so a frame
// gets the same boats in any order, shard or rerun (going back in time restarts from the start).
// Plain C++.

#include "vessel/boat_config.hpp"
#include "geo/scene_frame.hpp"
#include "ocean/ocean_surface.hpp"
#include "vessel/autopilot.hpp"
#include "vessel/vessel.hpp"
#include "vessel/wake_sources.hpp"
#include "wake/foam_patches.hpp"
#include "wake/wave_particles.hpp"

#include <glm/vec2.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace littoral::vessel {

inline constexpr double kFleetStep_s = 1.0 / 30.0;

// Where a boat starts: the scene frame position and the still-water level there (height above
// the ellipsoid: the geoid for egm96 terrain).
struct BoatStart {
  BoatConfig config;
  double x_m = 0.0, y_m = 0.0;
  double sea_level_m = 0.0;
};

// The hull a boat's table describes (parametric, or its OBJ read now), its body frame as in
// boat_config.hpp: z = 0 at the design waterline.
HullMesh boat_hull(const BoatConfig& boat);
// The hull and dynamics a boat's table describes.
VesselConfig vessel_config(const BoatConfig& boat);

class Fleet {
 public:
  // The still water's depth (m) at a scene-frame point (ocean::kDeep where unknown).
  using DepthAt = std::function<double(double x_m, double y_m)>;

  // `ocean`: the scene's sea, a copy of its own (its config is copied, with velocities); none:
  // calm water. `depth`: the depth under the boats (none: deep water everywhere). Boats with
  // waypoints get an autopilot that steers them along geodesics (`frame` must outlive the fleet).
  Fleet(std::vector<BoatStart> boats, const std::optional<ocean::OceanConfig>& ocean,
        double start_time_s, const geo::SceneFrame& frame, DepthAt depth = {});
  // On a sea that others draw too (world/world.hpp): `ocean` (with velocities; not owned, null
  // for calm water) is advanced to each physics step, its depth bands those under the boats.
  Fleet(std::vector<BoatStart> boats, ocean::OceanSurface* ocean, double start_time_s,
        const geo::SceneFrame& frame, DepthAt depth = {});

  // Wakes from the scene's start (restarts the fleet); `config` as wake/wave_particles.hpp, `foam`
  // as wake/foam_patches.hpp (its patches drift with the ocean's wind; none on calm water).
  void enable_wakes(const wake::WakeConfig& config, const wake::FoamConfig& foam = {});
  // The wave particles; null without wakes.
  const wake::WaveParticles* wakes() const { return wakes_ ? &*wakes_ : nullptr; }
  // The wakes' foam; null without wakes or with their foam off.
  const wake::FoamPatches* foam() const { return foam_ ? &*foam_ : nullptr; }
  // The volume boat i's hull has swept since the start (signed, absolute); 0 without wakes.
  double swept_volume_m3(std::size_t i) const { return wakes_ ? accumulators_.at(i).swept_m3() : 0.0; }
  double swept_abs_volume_m3(std::size_t i) const {
    return wakes_ ? accumulators_.at(i).swept_abs_m3() : 0.0;
  }
  // The surface boat i felt at its last step: the sea plus the wakes (as water_surface.hpp).
  WaterState water_at(std::size_t i, double x_m, double y_m) const;

  // Brings every boat to time t (to the nearest physics step at or before it).
  void advance_to(double t_s);
  double time() const { return start_s_ + static_cast<double>(steps_) * kFleetStep_s; }

  std::size_t size() const { return vessels_.size(); }
  const BoatConfig& config(std::size_t i) const { return starts_.at(i).config; }
  const Vessel& vessel(std::size_t i) const { return vessels_.at(i); }
  // The boat's autopilot; null for a boat without waypoints.
  const Autopilot* autopilot(std::size_t i) const {
    return autopilots_.at(i) ? &*autopilots_.at(i) : nullptr;
  }
  // The hull's vertices at the present pose, scene frame (x east, y north, z above the ellipsoid).
  std::vector<glm::dvec3> hull_vertices(std::size_t i) const;
  // The hull's extent in its body frame: length and beam over all, the stern's x.
  double length_m(std::size_t i) const { return lengths_.at(i); }
  double beam_m(std::size_t i) const { return beams_.at(i); }
  double stern_x_m(std::size_t i) const { return sterns_.at(i); }
  // The ocean's wind at 10 m (scene frame x east, y north); zero on calm water.
  glm::dvec2 wind_mps() const;
  // The depth of the water the boat felt at its last physics step (ocean::kDeep: deep water).
  double water_depth_m(std::size_t i) const { return depths_.at(i); }

 private:
  void reset();
  void update_ocean(double t);
  void step_boat(std::size_t i);
  void step_wakes();
  void lay_foam();
  // How long boat i ignores the particles it launched itself.
  double own_wake_delay_s(std::size_t i) const;

  std::vector<BoatStart> starts_;
  std::vector<Vessel> vessels_;
  std::vector<std::optional<Autopilot>> autopilots_;
  const geo::SceneFrame* frame_;
  std::unique_ptr<ocean::OceanSurface> own_ocean_;
  ocean::OceanSurface* ocean_ = nullptr;
  DepthAt depth_;
  std::vector<double> depths_;  // per boat, at its last step
  std::optional<wake::WakeConfig> wake_config_;
  std::optional<wake::WaveParticles> wakes_;
  std::vector<WakeAccumulator> accumulators_;  // per boat, since the last launch
  std::vector<double> lengths_;                // per boat, the hull's length
  std::vector<double> beams_, sterns_;         // per boat, the beam and the stern's body x
  std::optional<wake::FoamConfig> foam_config_;
  std::optional<wake::FoamPatches> foam_;
  std::vector<std::optional<glm::dvec2>> last_sterns_;  // per boat, where its trail was last laid
  double start_s_ = 0.0;
  long long steps_ = 0;
};

}  // namespace littoral::vessel
