#pragma once
// What the command-line tests share: running the CLI in process, a small scene on the real
// Lanjaron DTM, reading sidecars, a terrain-package cache per test.

#include "app/cli.hpp"
#include "support/test_paths.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace littoral::app {

struct Result {
  int code;
  std::string out;
  std::string err;
};

inline Result run_cli(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"littoral"};
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  std::ostringstream out, err;
  const int code = run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

// A small version of the demo: same DEM, coarse mesh, small images.
inline std::filesystem::path small_scene(const std::string& directory, const std::string& edit_from = "",
                                  const std::string& edit_to = "") {
  std::string text =
      "[scene]\nname = \"small\"\nanchor = { lat_deg = 36.958, lon_deg = -3.459, height_m = 0.0 }\n"
      "[terrain]\ndem = \"" +
      (test::data_dir() / "lanjaron/cnig_mdt_lanjaron_25m.tif").string() +
      "\"\nresolution_m = 100.0\n"
      "[[sensor]]\nname = \"nadir\"\nwidth_px = 32\nheight_px = 24\nfov_x_deg = 40.0\n"
      "position = { lat_deg = 36.958, lon_deg = -3.459, height_m = 4500.0 }\n"
      "orientation = { pitch_deg = -90.0 }\n";
  if (!edit_from.empty()) text.replace(text.find(edit_from), edit_from.size(), edit_to);
  return test::write_text_file(directory, "scene.toml", text);
}

inline nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

// One channel of a frame's EXR by name, and the image's width.
inline std::vector<float> exr_channel(const std::filesystem::path& path, const std::string& name, int& width) {
  auto in = OIIO::ImageInput::open(path.string());
  EXPECT_TRUE(in) << path;
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  const int channel = spec.channelindex(name);
  EXPECT_GE(channel, 0) << name;
  std::vector<float> values(static_cast<std::size_t>(spec.width) * spec.height);
  in->read_image(0, 0, channel, channel + 1, OIIO::TypeDesc::FLOAT, values.data());
  return values;
}

// Each test that renders through the clipmap gets a cache of its own.
inline std::filesystem::path use_fresh_cache(const std::string& name) {
  const std::filesystem::path cache = test::fresh_output_dir(name);
  setenv("LITTORAL_CACHE_DIR", cache.c_str(), 1);
  return cache;
}

}  // namespace littoral::app
