// Radiant-intensity polar plots (app/polar.hpp, output/radiant_intensity.hpp): a box of uniform
// temperature and unit emissivity (on calm water with no sea drawn, so all its height H shows),
// without atmosphere, has the LWIR intensity B(T) x its projected area,
//   A(a, e) = (L |sin a| + B |cos a|) H cos e + L B sin e,
// at every azimuth a from the bow and elevation e (within 1 %); a hot spot on its port side shows
// from port (+19 %) and hardly elsewhere. The CSV and the gnuplot script name every sample.

#include "app/polar.hpp"
#include "data-prep/prep_fixtures.hpp"
#include "gl/context.hpp"
#include "radiometry/band.hpp"
#include "radiometry/planck.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace littoral::app {
namespace {

constexpr double kL = 12.0, kB = 4.0, kDraft = 1.0, kFreeboard = 3.0, kT = 300.0;

class PolarGLTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { package_ = new std::string(prep::test::prepare_kilauea_coast("polar_package")); }
  static void TearDownTestSuite() { delete package_; }
  void SetUp() override { context_ = gl::create_headless_context(); }

  static Scene scene(bool hot_spot) {
    Scene s;
    s.name = "polar";
    s.seed = 2;
    s.anchor = prep::test::kilauea_anchor();
    s.terrain.package = *package_;
    BoatConfig box;
    box.name = "box";
    box.hull = HullShape::kBox;
    box.length_m = kL;
    box.beam_m = kB;
    box.draft_m = kDraft;
    box.freeboard_m = kFreeboard;
    box.position = LocalPosition{9500.0, -5200.0, 0.0};
    box.heading_deg = 30.0;
    for (const char* part : {"hull", "deck"}) {
      BoatPartConfig p;
      p.part = part;
      p.temperature_k = kT;
      p.sun_heating_k = 0.0;
      p.emissivity_lwir = 1.0;
      box.parts.push_back(p);
    }
    if (hot_spot) box.hot_spots.push_back({0.0, 0.5 * kB, 1.5, 1.0, 450.0});
    s.boats = {box};
    s.wakes.enabled = false;
    // No sensors: polar_scene() gives the scene its polar camera.
    return s;
  }

  static std::vector<output::PolarSample> samples(bool hot_spot, const PolarOptions& options) {
    const Scene s = polar_scene(scene(hot_spot), options);
    Session with(s, {}, true), without(without_boat(s, "box"), {}, true);
    return polar_samples(with, without, options);
  }

  static std::string* package_;
  std::unique_ptr<gl::Context> context_;
};
std::string* PolarGLTest::package_ = nullptr;

double box_area(double azimuth_deg, double elevation_deg) {
  const double a = azimuth_deg * std::numbers::pi / 180.0, e = elevation_deg * std::numbers::pi / 180.0;
  return (kL * std::abs(std::sin(a)) + kB * std::abs(std::cos(a))) * (kFreeboard + kDraft) * std::cos(e) + kL * kB * std::sin(e);
}

TEST_F(PolarGLTest, AUniformBoxRadiatesItsRadianceTimesItsProjectedArea) {
  PolarOptions options;
  options.boat = "box";
  options.elevations_deg = {0.0, 30.0, 60.0, 90.0};
  options.azimuths = 8;
  options.size_px = 384;
  const std::vector<output::PolarSample> polar = samples(false, options);
  ASSERT_EQ(polar.size(), 32u);
  const radiometry::SpectralBand band = radiometry::lwir_band();
  const double radiance = radiometry::band_radiance(band.lo_m, band.hi_m, kT);
  double worst = 0.0;
  for (const output::PolarSample& s : polar) {
    const double expected = radiance * box_area(s.azimuth_deg, s.elevation_deg);
    const double error = s.value.intensity_w_sr / expected - 1.0;
    std::printf("az %5.1f el %4.1f: I %8.2f W/sr, expected %8.2f (%+.2f %%), area %6.2f m^2 over %zu px, contrast %8.2f\n",
                s.azimuth_deg, s.elevation_deg, s.value.intensity_w_sr, expected, 100.0 * error,
                s.value.projected_area_m2, s.value.pixels, s.value.contrast_w_sr);
    worst = std::max(worst, std::abs(error));
    EXPECT_GT(s.value.pixels, 2000u);
    EXPECT_GT(s.value.contrast_w_sr, 0.0);  // 300 K at emissivity 1 over the sea's 290 K
  }
  std::printf("worst %.2f %%\n", 100.0 * worst);
  EXPECT_LT(worst, 0.01);
  const std::string csv = output::polar_csv(polar, "box", "W/sr");
  EXPECT_NE(csv.find("azimuth_deg,elevation_deg,intensity_w_sr"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2 + 32);
  const std::string gp = output::polar_gnuplot("p.csv", "p.png", "p_3d.png", "box", "W/sr", options.elevations_deg);
  EXPECT_NE(gp.find("elevation 60 deg"), std::string::npos);
  EXPECT_NE(gp.find("splot 'p.csv'"), std::string::npos);
}

TEST_F(PolarGLTest, AHotSpotOnThePortSideShowsFromPortOnly) {
  PolarOptions options;
  options.boat = "box";
  options.elevations_deg = {10.0};
  options.azimuths = 4;  // bow, starboard, stern, port
  options.size_px = 256;
  const std::vector<output::PolarSample> plain = samples(false, options), hot = samples(true, options);
  ASSERT_EQ(hot.size(), 4u);
  const double starboard = hot[1].value.intensity_w_sr / plain[1].value.intensity_w_sr;
  const double port = hot[3].value.intensity_w_sr / plain[3].value.intensity_w_sr;
  std::printf("hot spot: port x%.3f, starboard x%.5f, bow x%.3f, stern x%.5f\n", port, starboard,
              hot[0].value.intensity_w_sr / plain[0].value.intensity_w_sr,
              hot[2].value.intensity_w_sr / plain[2].value.intensity_w_sr);
  // From port the spot's side; from elsewhere only the deck's warm port edge (the spot, 1.5 m
  // below it, heats it to 1/e^2.25 of its excess).
  EXPECT_GT(port, 1.1);
  EXPECT_LT(starboard, 1.005);
  EXPECT_LT(hot[0].value.intensity_w_sr / plain[0].value.intensity_w_sr, 1.01);
}

}  // namespace
}  // namespace littoral::app
