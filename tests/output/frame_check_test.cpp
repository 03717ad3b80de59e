// A frame is complete for --resume when every expected file is in place and the sidecars list
// the others with the sizes they have: each way of being incomplete is found and named.

#include "output/file_names.hpp"
#include "output/frame_check.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace littoral::output {
namespace {

using ::testing::HasSubstr;

class FrameCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory a test: CTest runs them side by side.
    directory_ = test::fresh_output_dir(std::string("frame_check_") +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    write("cam_000002.exr", "exr bytes");
    write("cam_000002_range.png", "png");
    write_sidecar({{"frame", 2},
                   {"files", {{{"name", "cam_000002.exr"}, {"bytes", 9}}, {{"name", "cam_000002_range.png"}, {"bytes", 3}}}}});
  }
  void write(const std::string& name, const std::string& bytes) { std::ofstream(directory_ / name) << bytes; }
  void write_sidecar(const nlohmann::json& sidecar) { write("cam_000002.json", sidecar.dump()); }
  FrameStatus check(int frame = 2) const { return check_frame(directory_, sensors_, frame); }

  std::filesystem::path directory_;
  std::vector<SensorFiles> sensors_{{"cam", {kExrSuffix, kRangePngSuffix, kSidecarSuffix}}};
};

TEST_F(FrameCheckTest, AFrameAsWrittenIsComplete) {
  const FrameStatus status = check();
  EXPECT_TRUE(status.complete) << status.reason;
}

TEST_F(FrameCheckTest, AMissingFileIsNamed) {
  std::filesystem::remove(directory_ / "cam_000002_range.png");
  EXPECT_FALSE(check().complete);
  EXPECT_EQ(check().reason, "cam_000002_range.png is missing");
  EXPECT_EQ(check(3).reason, "cam_000003.exr is missing") << "another frame";
}

TEST_F(FrameCheckTest, AFileOfAnotherSizeIsNamedWithBothSizes) {
  write("cam_000002.exr", "exr");
  EXPECT_FALSE(check().complete);
  EXPECT_EQ(check().reason, "cam_000002.exr has 3 bytes, cam_000002.json records 9");
}

TEST_F(FrameCheckTest, ABrokenOrForeignSidecarIsNamed) {
  write("cam_000002.json", "{\"frame\": 2, \"fil");
  EXPECT_THAT(check().reason, HasSubstr("cam_000002.json is not a sidecar as littoral writes them"));
  write_sidecar({{"frame", "2"}, {"files", nlohmann::json::array()}});
  EXPECT_EQ(check().reason, "cam_000002.json is not frame 2's sidecar with its list of files");
  write_sidecar({{"frame", 2}, {"files", {1, 2}}});  // entries of the wrong type
  EXPECT_THAT(check().reason, HasSubstr("cam_000002.json is not a sidecar as littoral writes them"));
  write_sidecar({{"frame", 2},
                 {"files", {{{"name", "cam_000002.exr"}, {"bytes", 9}}, {{"name", "cam_000002.exr"}, {"bytes", 9}}}}});
  EXPECT_EQ(check().reason, "cam_000002.json does not list every file this scene writes") << "one listed twice";
  write_sidecar({{"frame", 7}, {"files", nlohmann::json::array()}});
  EXPECT_EQ(check().reason, "cam_000002.json is not frame 2's sidecar with its list of files");
  write_sidecar({{"frame", 2}});  // written before sidecars listed their files
  EXPECT_FALSE(check().complete);
}

TEST_F(FrameCheckTest, TheSidecarMustListWhatTheSceneWritesNowAndNoMore) {
  sensors_[0].suffixes = {kExrSuffix, kSidecarSuffix};  // previews since turned off
  EXPECT_EQ(check().reason, "cam_000002.json lists cam_000002_range.png, which this scene does not write");
  sensors_[0].suffixes = {kExrSuffix, kRangePngSuffix, kVisualPngSuffix, kSidecarSuffix};
  write("cam_000002_visual.png", "png");  // a visual preview since turned on
  EXPECT_EQ(check().reason, "cam_000002.json does not list every file this scene writes");
}

TEST_F(FrameCheckTest, WithoutSidecarsPresenceIsChecked) {
  sensors_[0].suffixes = {kExrSuffix, kRangePngSuffix};
  write("cam_000002.exr", "e");
  EXPECT_TRUE(check().complete);
  EXPECT_EQ(check(1).reason, "cam_000001.exr is missing");
}

TEST_F(FrameCheckTest, EverySensorOfTheFrameIsChecked) {
  sensors_.push_back({"ladar", {kExrSuffix}});
  EXPECT_EQ(check().reason, "ladar_000002.exr is missing");
}

}  // namespace
}  // namespace littoral::output
