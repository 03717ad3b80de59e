#include "output/frame_check.hpp"

#include "output/file_names.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <set>
#include <system_error>

namespace littoral::output {
namespace {

FrameStatus incomplete(std::string reason) { return {false, std::move(reason)}; }

// The sidecar's list of the sensor's other files against what the scene writes, and their sizes.
FrameStatus check_listed(const std::filesystem::path& directory, const nlohmann::json& sidecar,
                         const std::string& name, const std::set<std::string>& expected, int frame) {
  const auto is_frame = [&] { return sidecar["frame"].is_number_integer() && sidecar["frame"].get<int>() == frame; };
  if (!sidecar.is_object() || !sidecar.contains("frame") || !is_frame() || !sidecar.contains("files") ||
      !sidecar["files"].is_array()) {
    return incomplete(name + " is not frame " + std::to_string(frame) + "'s sidecar with its list of files");
  }
  std::set<std::string> listed;
  for (const nlohmann::json& entry : sidecar["files"]) {
    const std::string file = entry.value("name", std::string());
    if (!expected.count(file)) return incomplete(name + " lists " + file + ", which this scene does not write");
    std::error_code error;
    const std::uintmax_t bytes = std::filesystem::file_size(directory / file, error);
    const std::uintmax_t recorded = entry.value("bytes", std::uintmax_t{0});
    if (error || bytes != recorded) {
      return incomplete(file + " has " + (error ? std::string("no") : std::to_string(bytes)) + " bytes, " + name +
                        " records " + std::to_string(recorded));
    }
    listed.insert(file);
  }
  if (listed.size() + 1 != expected.size()) return incomplete(name + " does not list every file this scene writes");
  return {true, ""};
}

FrameStatus check_sidecar(const std::filesystem::path& directory, const std::filesystem::path& sidecar_path,
                          const std::set<std::string>& expected, int frame) {
  const std::string name = sidecar_path.filename().string();
  try {
    std::ifstream file(sidecar_path);
    return check_listed(directory, nlohmann::json::parse(file), name, expected, frame);
  } catch (const nlohmann::json::exception& error) {  // not JSON, or entries of the wrong types
    return incomplete(name + " is not a sidecar as littoral writes them: " + error.what());
  }
}

}  // namespace

FrameStatus check_frame(const std::filesystem::path& directory, const std::vector<SensorFiles>& sensors, int frame) {
  for (const SensorFiles& sensor : sensors) {
    std::set<std::string> expected;
    for (const std::string& suffix : sensor.suffixes) {
      const std::string name = frame_file_name(sensor.sensor, frame, suffix);
      std::error_code error;
      if (!std::filesystem::is_regular_file(directory / name, error)) return incomplete(name + " is missing");
      expected.insert(name);
    }
    const bool sidecar = std::find(sensor.suffixes.begin(), sensor.suffixes.end(), kSidecarSuffix) != sensor.suffixes.end();
    if (!sidecar) continue;
    const auto sidecar_path = directory / frame_file_name(sensor.sensor, frame, kSidecarSuffix);
    if (FrameStatus status = check_sidecar(directory, sidecar_path, expected, frame); !status.complete) return status;
  }
  return {true, ""};
}

}  // namespace littoral::output
