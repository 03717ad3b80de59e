// `littoral fly` in a real X server (CI runs the GL tests under Xvfb): a scripted flight over
// the real Lanjaron DTM moves the sensor north, switches modes live and writes screenshots of
// what the window shows; the visual, ideal-range, ladar-range, ladar-intensity, LWIR and MWIR
// views all differ.

#include "app/cli_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

namespace littoral::app {
namespace {

using ::testing::HasSubstr;

std::vector<unsigned char> pixels_of(const std::filesystem::path& path, int& width) {
  auto in = OIIO::ImageInput::open(path.string());
  EXPECT_TRUE(in) << path;
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  std::vector<unsigned char> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data());
  return pixels;
}

TEST(FlyGLTest, ScriptedFlightSwitchesModesAndTakesScreenshots) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no X display (CI runs this under Xvfb)";
  use_fresh_cache("fly_cache");
  const auto scene = small_scene("fly_scene", "orientation = { pitch_deg = -90.0 }\n",
                                 "orientation = { pitch_deg = -90.0 }\n[sensor.ladar]\n");
  const auto script = test::write_text_file(
      "fly_script_dir", "flight.script",
      "hold W 15\npress P\npress 6\npress P\npress 4\npress P\npress 5\npress P\npress 3\npress P\n"
      "press 2\npress P\npress Esc\n");
  const auto shots = test::fresh_output_dir("fly_shots");
  const Result r = run_cli({"-q", "fly", scene.string(), "--script", script.string(),
                            "--screenshots", shots.string()});
  ASSERT_EQ(r.code, kExitSuccess) << r.err;
  EXPECT_THAT(r.out, HasSubstr("flew 27 frames"));  // 15 held, 12 presses (a frame each)
  // Flying north (heading 0) while looking down: 15 frames of 1/30 s at 50 m/s is 25 m,
  // with pitch -90 along the view, i.e. down.
  EXPECT_THAT(r.out, HasSubstr("4475 m"));
  std::vector<std::vector<unsigned char>> views;
  for (const char* name : {"fly_000015.png", "fly_000017.png", "fly_000019.png", "fly_000021.png",
                           "fly_000023.png", "fly_000025.png"}) {
    int width = 0;
    views.push_back(pixels_of(shots / name, width));
    EXPECT_EQ(width, 32 * 20) << name;  // the 32-pixel sensor shown 20 times larger
  }
  for (std::size_t a = 0; a < views.size(); ++a) {
    for (std::size_t b = a + 1; b < views.size(); ++b) EXPECT_NE(views[a], views[b]) << a << " vs " << b;
  }
}

}  // namespace
}  // namespace littoral::app
