#include "vessel/vessel.hpp"

#include "core/error.hpp"
#include "vessel/gridded_water.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace littoral::vessel {
namespace {

constexpr int kMaxSubsteps = 100000;

}  // namespace

glm::dmat3 uniform_inertia(const HullMesh& hull, double mass_kg) {
  const SolidProperties solid = solid_properties(hull);
  return solid.inertia_per_density * (mass_kg / solid.volume_m3);
}

glm::dmat3 gyration_inertia(double mass_kg, const glm::dvec3& radii_m) {
  glm::dmat3 inertia(0.0);
  for (int i = 0; i < 3; ++i) inertia[i][i] = mass_kg * radii_m[i] * radii_m[i];
  return inertia;
}

Vessel::Vessel(VesselConfig config, const VesselState& initial)
    : config_(std::move(config)), state_(initial) {
  check_watertight(config_.hull, "the hull");
  if (!(config_.mass_kg > 0.0)) throw DataError("the hull", "a positive mass, not " + std::to_string(config_.mass_kg));
  mass_body_ = glm::dvec3(config_.mass_kg) + config_.added_mass_kg;
  inertia_eff_ = config_.inertia_body;
  for (int i = 0; i < 3; ++i) inertia_eff_[i][i] += config_.added_inertia_kg_m2[i];
  if (!(glm::determinant(inertia_eff_) > 0.0)) {
    throw DataError("the hull", "a positive-definite inertia tensor");
  }
  inertia_inv_ = glm::inverse(inertia_eff_);
  body_lo_ = glm::dvec3(std::numeric_limits<double>::max());
  body_hi_ = glm::dvec3(-std::numeric_limits<double>::max());
  for (const glm::dvec3& v : config_.hull.vertices) {
    body_lo_ = glm::min(body_lo_, v);
    body_hi_ = glm::max(body_hi_, v);
  }
  const glm::dvec3 size = body_hi_ - body_lo_;
  const double rg = config_.water.density_kg_m3 * config_.water.gravity_m_s2;
  const double l = size.x, b = size.y;
  omega_ = {std::sqrt(rg * l * b / mass_body_.z),
            std::sqrt(rg * l * b * b * b / 12.0 / inertia_eff_[0][0]),
            std::sqrt(rg * b * l * l * l / 12.0 / inertia_eff_[1][1])};
  state_.orientation = glm::normalize(state_.orientation);
}

HullPose Vessel::pose() const {
  HullPose pose;
  pose.orientation = state_.orientation;
  pose.cog = state_.position;
  pose.origin = state_.position - state_.orientation * config_.cog_body;
  pose.velocity = state_.velocity;
  pose.angular_velocity = state_.orientation * state_.angular_velocity;
  return pose;
}

Wrench Vessel::total_wrench(const WaterSurface& water) {
  const HullPose p = pose();
  forces_ = hull_forces(config_.hull, p, water, config_.water, config_.drag, config_.damping);
  Wrench total = forces_.hydrostatic;
  total += forces_.drag;
  total.force.z -= config_.mass_kg * config_.water.gravity_m_s2;
  const Thruster& t = config_.thruster;
  if (t.throttle != 0.0 && t.max_thrust_n > 0.0) {
    const glm::dvec3 at = p.origin + p.orientation * t.position_body;
    if (water.at(at.x, at.y).height_m > at.z) {  // a propeller in the air pushes nothing
      const glm::dvec3 direction(std::cos(t.trim_rad) * std::cos(t.rudder_rad),
                                 std::cos(t.trim_rad) * std::sin(t.rudder_rad), std::sin(t.trim_rad));
      const glm::dvec3 force = p.orientation * direction * (t.max_thrust_n * std::clamp(t.throttle, -1.0, 1.0));
      total.force += force;
      total.torque += glm::cross(at - p.cog, force);
    }
  }
  return total;
}

Vessel::Acceleration Vessel::accelerate(const WaterSurface& water) {
  const Wrench w = total_wrench(water);
  const glm::dmat3 r = glm::mat3_cast(state_.orientation);
  const glm::dmat3 rt = glm::transpose(r);
  const glm::dvec3& omega = state_.angular_velocity;
  Acceleration a;
  a.linear = r * ((rt * w.force) / mass_body_);
  a.angular = inertia_inv_ * (rt * w.torque - glm::cross(omega, inertia_eff_ * omega));
  a.drag_linear = r * ((rt * forces_.drag.force) / mass_body_);
  a.drag_angular = inertia_inv_ * (rt * forces_.drag.torque);
  const double speed = std::max(glm::length(state_.velocity), 1e-3);
  const double spin = std::max(glm::length(omega), 1e-3);
  a.drag_rate = std::max(2.0 * glm::length(a.drag_linear) / speed,
                         2.0 * glm::length(a.drag_angular) / spin);
  return a;
}

// A half-step velocity change; the drag's part is limited to the velocity it opposes.
void Vessel::kick(double h, const Acceleration& a) {
  const auto limited = [](const glm::dvec3& change, const glm::dvec3& velocity) {
    const double size = glm::length(change), limit = glm::length(velocity);
    return size > limit ? change * (limit / size) : change;
  };
  state_.velocity += h * (a.linear - a.drag_linear);
  state_.velocity += limited(h * a.drag_linear, state_.velocity);
  state_.angular_velocity += h * (a.angular - a.drag_angular);
  state_.angular_velocity += limited(h * a.drag_angular, state_.angular_velocity);
}

void Vessel::step(double dt_s, const WaterSurface& water) {
  if (!(dt_s > 0.0)) return;
  if (config_.water_grid_m > 0.0) {
    // A grid with more nodes than the hull has vertices (a large step, a fast boat) saves
    // nothing: then the vertices ask the water themselves.
    const glm::dvec4 box = reach(dt_s);
    const double nodes = (std::floor((box.z - box.x) / config_.water_grid_m) + 2.0) *
                         (std::floor((box.w - box.y) / config_.water_grid_m) + 2.0);
    if (nodes < static_cast<double>(config_.hull.vertices.size())) {
      advance(dt_s, GriddedWater(water, box.x, box.y, box.z, box.w, config_.water_grid_m));
      return;
    }
  }
  advance(dt_s, water);
}

// The corners of the hull's body-frame bounding box placed by the pose, grown by the distance
// any hull point can travel in dt at the present velocities (twice, for the accelerations
// within the step) and a grid cell.
glm::dvec4 Vessel::reach(double dt_s) const {
  const HullPose p = pose();
  const glm::dvec3 &lo = body_lo_, &hi = body_hi_;
  glm::dvec2 box_lo(std::numeric_limits<double>::max()), box_hi(-std::numeric_limits<double>::max());
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
    const glm::dvec3 at = p.origin + p.orientation * corner;
    box_lo = glm::min(box_lo, glm::dvec2(at));
    box_hi = glm::max(box_hi, glm::dvec2(at));
  }
  const double radius = 0.5 * glm::length(hi - lo) + glm::length(config_.cog_body);
  const double travel =
      2.0 * dt_s * (glm::length(state_.velocity) + glm::length(state_.angular_velocity) * radius);
  const double margin = travel + config_.water_grid_m;
  return {box_lo.x - margin, box_lo.y - margin, box_hi.x + margin, box_hi.y + margin};
}

void Vessel::advance(double dt_s, const WaterSurface& water) {
  const double h_stiff = 0.2 / std::max({omega_.x, omega_.y, omega_.z});
  Acceleration a = accelerate(water);  // afresh: the water and the thruster may have changed
  int steps = 0;
  for (double t = 0.0; t < dt_s * (1.0 - 1e-12) && steps < kMaxSubsteps; ++steps) {
    double h = std::min(h_stiff, dt_s - t);
    if (a.drag_rate > 0.0) h = std::min(h, 0.5 / a.drag_rate);
    if (steps + 1 == kMaxSubsteps) h = dt_s - t;
    kick(0.5 * h, a);
    state_.position += h * state_.velocity;
    const glm::dvec3 turn = h * state_.angular_velocity;
    const double angle = glm::length(turn);
    if (angle > 0.0) {
      state_.orientation = glm::normalize(state_.orientation * glm::angleAxis(angle, turn / angle));
    }
    a = accelerate(water);
    kick(0.5 * h, a);
    t += h;
  }
  last_substeps_ = steps;
}

double Vessel::calm_water_energy(double level_m) const {
  const CalmWater calm(level_m);
  const HullForces f = hull_forces(config_.hull, pose(), calm, config_.water, config_.drag, false);
  const glm::dmat3 r = glm::mat3_cast(state_.orientation);
  const glm::dvec3 v_body = glm::transpose(r) * state_.velocity;
  const glm::dvec3& w = state_.angular_velocity;
  const double kinetic = 0.5 * glm::dot(v_body, mass_body_ * v_body) + 0.5 * glm::dot(w, inertia_eff_ * w);
  const double rg = config_.water.density_kg_m3 * config_.water.gravity_m_s2;
  return kinetic + config_.mass_kg * config_.water.gravity_m_s2 * (state_.position.z - level_m) -
         rg * f.displaced_z_moment_m4;
}

}  // namespace littoral::vessel
