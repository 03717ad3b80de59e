#include "app/polar.hpp"

#include "core/closest_match.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace littoral::app {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr const char* kPolarSensor = "polar";
// The default distance in boat lengths: far enough that the perspective's departure from the
// far-field intensity is under 0.5 % (a 12 m box at 8 lengths reads 2.5 % low at 45 deg).
constexpr double kLengths = 50.0;

std::size_t boat_index(const Scene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.boats.size(); ++i) {
    if (scene.boats[i].name == name) return i;
  }
  std::string names;
  for (const BoatConfig& b : scene.boats) names += (names.empty() ? "" : ", ") + b.name;
  throw InputError("--boat " + name + ": the scene " + scene.source_file.string() + " has no such boat" +
                   (names.empty() ? " (it has none)" : " (its boats: " + names + ")"));
}

}  // namespace

Scene polar_scene(Scene scene, const PolarOptions& options) {
  const BoatConfig& boat = scene.boats.at(boat_index(scene, options.boat));
  if (options.band != ImageKind::kVisual && options.band != ImageKind::kMwir && options.band != ImageKind::kLwir) {
    throw InputError("--band: visual, mwir or lwir");
  }
  SensorConfig camera;
  camera.name = kPolarSensor;
  camera.width_px = camera.height_px = options.size_px;
  const double distance = options.distance_m.value_or(kLengths * boat.length_m);
  // The boat's length over two thirds of the image.
  camera.fov_x_deg = 2.0 * std::atan(0.75 * boat.length_m / distance) / kDegree;
  camera.near_m = std::max(0.1, 0.05 * distance);
  camera.max_range_m = 100.0 * distance;
  scene.sensors = {camera};
  scene.output.images = {ImageKind::kRange, options.band};
  scene.output.exr = scene.output.png = scene.output.sidecar = false;
  scene.points = {};
  scene.infrared.extinction_mwir_per_km = scene.infrared.extinction_lwir_per_km = 0.0;
  scene.infrared.atmosphere_table_mwir.reset();
  scene.infrared.atmosphere_table_lwir.reset();
  scene.frames = {};
  return scene;
}

Scene without_boat(Scene scene, const std::string& boat) {
  scene.boats.erase(scene.boats.begin() + static_cast<std::ptrdiff_t>(boat_index(scene, boat)));
  return scene;
}

std::vector<output::PolarSample> polar_samples(Session& with, Session& without, const PolarOptions& options) {
  const Scene& scene = with.scene();
  const std::size_t index = boat_index(scene, options.boat);
  const double t = options.time_s.value_or(scene.time_s);
  with.world().advance_to(t);
  const vessel::VesselState& state = with.world().fleet()->vessel(index).state();
  const glm::dvec3 bow = state.orientation * glm::dvec3(1.0, 0.0, 0.0);
  const double heading_deg = 90.0 - std::atan2(bow.y, bow.x) / kDegree;  // clockwise from north
  const std::set<int> codes(with.world().appearance().boats.at(index).part_codes.begin(),
                            with.world().appearance().boats.at(index).part_codes.end());
  const double distance = options.distance_m.value_or(kLengths * scene.boats[index].length_m);
  // The camera looks at the middle of the hull above the still water (at the waterline a low
  // camera would sit in the waves).
  const double sea = with.world().sea_level_m(state.position.x, state.position.y);
  double top = sea;
  for (const glm::dvec3& v : with.world().fleet()->hull_vertices(index)) top = std::max(top, v.z);
  const glm::dvec3 aim{state.position.x, state.position.y, 0.5 * (sea + top)};
  SensorConfig camera = scene.sensors.front();
  with.renderer().keep_surface(true);
  std::vector<output::PolarSample> samples;
  for (const double elevation : options.elevations_deg) {
    for (int k = 0; k < options.azimuths; ++k) {
      const double azimuth = 360.0 * k / options.azimuths;
      const double bearing = (heading_deg + azimuth) * kDegree;  // from the boat to the camera
      const double e = elevation * kDegree;
      camera.position = LocalPosition{aim.x + distance * std::cos(e) * std::sin(bearing),
                                      aim.y + distance * std::cos(e) * std::cos(bearing),
                                      aim.z + distance * std::sin(e)};
      camera.attitude = {std::fmod(heading_deg + azimuth + 180.0 + 720.0, 360.0), -elevation, 0.0};
      const render::SensorFrame a = with.renderer().render(camera, 0, t);
      const render::SensorFrame b = without.renderer().render(camera, 0, t);
      const auto band_of = [&](const output::FrameImages& images) -> const std::vector<float>& {
        if (options.band == ImageKind::kMwir) return images.mwir;
        if (options.band == ImageKind::kLwir) return images.lwir;
        return images.visual_rgb;
      };
      std::vector<float> radiance = band_of(a.images), background = band_of(b.images);
      if (options.band == ImageKind::kVisual) {  // the green channel: the visual's luminance-like band
        std::vector<float> g(a.images.pixel_count()), h(a.images.pixel_count());
        for (std::size_t p = 0; p < g.size(); ++p) g[p] = radiance[3 * p + 1], h[p] = background[3 * p + 1];
        radiance = std::move(g);
        background = std::move(h);
      }
      std::vector<std::uint8_t> target(a.images.pixel_count(), 0);
      for (std::size_t p = 0; p < target.size(); ++p) {
        target[p] = codes.count(static_cast<int>(std::lround(a.images.surface[4 * p + 3]))) ? 1 : 0;
      }
      samples.push_back({azimuth, elevation,
                         output::radiant_intensity(radiance, background, a.images.range_m, target,
                                                   geo::intrinsics_of(camera), a.images.veil_range_m,
                                                   {0.5 * distance, 1.5 * distance})});
    }
  }
  return samples;
}

}  // namespace littoral::app
