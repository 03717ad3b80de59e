#pragma once
// Whether a frame's files are all in place and complete, as `littoral render --resume` checks
// before it skips a frame (docs/batch.md, "Resuming"). Each sensor's sidecar, renamed into place
// after the sensor's other files (atomic_files.hpp), lists them with their sizes: a frame is
// complete when every sensor's expected file is present and, where the scene writes sidecars,
// the sidecar parses, is the frame's, lists exactly the other expected files and each has the
// size it records. Without sidecars, presence is all that can be checked.

#include <filesystem>
#include <string>
#include <vector>

namespace littoral::output {

// What one sensor writes for a frame: the suffixes of its files (file_names.hpp), the sidecar's
// (kSidecarSuffix) among them when the scene writes sidecars.
struct SensorFiles {
  std::string sensor;
  std::vector<std::string> suffixes;
};

struct FrameStatus {
  bool complete = false;
  std::string reason;  // why not, naming the file: "ladar_000004.exr is missing"
};

FrameStatus check_frame(const std::filesystem::path& directory, const std::vector<SensorFiles>& sensors, int frame);

}  // namespace littoral::output
