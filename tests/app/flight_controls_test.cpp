// The flythrough's controls and script without a window: motion along the view and level under
// the altitude hold, strafing, look by drag, speed limits, mode and action keys; the script's
// commands and its refusals.

#include "app/flight_controls.hpp"
#include "app/fly_script.hpp"

#include "core/error.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace littoral::app {
namespace {

using ::testing::HasSubstr;

TEST(FlightControlsTest, FlyForwardAlongTheViewOrLevelWithAltitudeHold) {
  FlightControls controls({0.0, 0.0, 1000.0}, {90.0, -30.0, 0.0}, 100.0);  // east, nose down
  FlightInput forward;
  forward.forward = true;
  controls.advance(forward, 0.5);  // 50 m along the view
  EXPECT_NEAR(controls.position().x_m, 50.0 * std::cos(30.0 * std::numbers::pi / 180.0), 1e-9);
  EXPECT_NEAR(controls.position().y_m, 0.0, 1e-9);
  EXPECT_NEAR(controls.position().z_m, 1000.0 - 25.0, 1e-9);
  EXPECT_EQ(controls.press('H'), FlyAction::kAltitudeHold);
  controls.advance(forward, 0.5);
  EXPECT_NEAR(controls.position().z_m, 975.0, 1e-9);  // level flight
  EXPECT_NEAR(controls.position().x_m, 50.0 * std::cos(30.0 * std::numbers::pi / 180.0) + 50.0, 1e-9);
  FlightInput strafe_up;
  strafe_up.left = strafe_up.up = true;
  controls.advance(strafe_up, 0.1);  // left of east is north; up moves the held altitude
  EXPECT_NEAR(controls.position().y_m, 10.0, 1e-9);
  EXPECT_NEAR(controls.position().z_m, 985.0, 1e-9);
}

TEST(FlightControlsTest, DragLooksAndKeysChangeSpeedModeAndActions) {
  FlightControls controls({0.0, 0.0, 500.0}, {350.0, 0.0, 0.0}, 50.0);
  FlightInput look;
  look.drag_px = {200.0, 1000.0};  // 20 degrees right, pitch clamped at -90
  controls.advance(look, 0.0);
  EXPECT_NEAR(controls.attitude().heading_deg, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(controls.attitude().pitch_deg, -90.0);
  for (int i = 0; i < 20; ++i) controls.press('=');
  EXPECT_DOUBLE_EQ(controls.speed_m_s(), 2000.0);
  for (int i = 0; i < 20; ++i) controls.press('-');
  EXPECT_DOUBLE_EQ(controls.speed_m_s(), 1.0);
  EXPECT_EQ(controls.press('4'), FlyAction::kMode);
  EXPECT_EQ(controls.mode(), FlyMode::kLadarRange);
  EXPECT_EQ(controls.press('3'), FlyAction::kMode);
  EXPECT_EQ(to_string(controls.mode()), "LWIR");
  EXPECT_EQ(controls.press('P'), FlyAction::kScreenshot);
  EXPECT_EQ(controls.press(27), FlyAction::kQuit);
  EXPECT_EQ(controls.press('Z'), FlyAction::kNone);
}

TEST(FlyScriptTest, CommandsBecomeFramesOfInput) {
  const auto path = test::write_text_file("fly_script", "ok.script",
                                          "# a comment\nhold wd 3\npress 4\ndrag 5 -2\nframes 2\npress Esc\n");
  FlyScript script = FlyScript::read(path);
  std::vector<ScriptFrame> frames;
  for (ScriptFrame f; script.next(f);) frames.push_back(f);
  ASSERT_EQ(frames.size(), 8u);
  EXPECT_EQ(frames[0].held, "WD");
  EXPECT_EQ(frames[2].held, "WD");
  EXPECT_EQ(frames[3].presses, std::vector<int>{'4'});
  EXPECT_EQ(frames[4].drag_px.y, -2.0);
  EXPECT_TRUE(frames[5].held.empty() && frames[5].presses.empty());
  EXPECT_EQ(frames[7].presses, std::vector<int>{27});
}

TEST(FlyScriptTest, HeldFramesCanTurnAndSpeedAppliesToTheNextFrame) {
  const auto path = test::write_text_file("fly_script", "turn.script",
                                          "frames 1\nspeed 300\nhold W 3 2 -0.5\nspeed 50\npress P\n");
  FlyScript script = FlyScript::read(path);
  std::vector<ScriptFrame> frames;
  for (ScriptFrame f; script.next(f);) frames.push_back(f);
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_EQ(frames[0].speed_m_s, 0.0);
  EXPECT_EQ(frames[1].speed_m_s, 300.0);
  EXPECT_EQ(frames[2].speed_m_s, 0.0);
  for (int k = 1; k <= 3; ++k) {
    EXPECT_EQ(frames[static_cast<std::size_t>(k)].held, "W");
    EXPECT_EQ(frames[static_cast<std::size_t>(k)].drag_px, glm::dvec2(2.0, -0.5));
  }
  EXPECT_EQ(frames[4].speed_m_s, 50.0);
  FlightControls controls({0.0, 0.0, 100.0}, {0.0, 0.0, 0.0});
  controls.set_speed(5000.0);
  EXPECT_EQ(controls.speed_m_s(), 2000.0);
}

TEST(FlyScriptTest, RefusesWhatItCannotRun) {
  for (const char* text : {"hold W\n", "press\n", "jump 3\n", "frames 0\n", "press W now\n",
                           "hold W 3 2\n", "hold W 3 x y\n", "hold W 3 1 1 1\n", "speed 0\n",
                           "speed 3000\n", "speed fast\n"}) {
    const auto path = test::write_text_file("fly_script", "bad.script", std::string("frames 1\n") + text);
    try {
      FlyScript::read(path);
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad.script:2:"));
      EXPECT_THAT(e.what(), HasSubstr("expected"));
    }
  }
}

}  // namespace
}  // namespace littoral::app
