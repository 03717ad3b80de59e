#pragma once
// The names of a frame's files: "<sensor>_<frame, 6 digits><suffix>", e.g. "nadir_000000_range.png".

#include <string>

namespace littoral::output {

std::string frame_file_name(const std::string& sensor, int frame, const std::string& suffix);

inline constexpr const char* kExrSuffix = ".exr";
inline constexpr const char* kRangePngSuffix = "_range.png";
inline constexpr const char* kVisualPngSuffix = "_visual.png";
inline constexpr const char* kSidecarSuffix = ".json";
inline constexpr const char* kMwirPngSuffix = "_mwir.png";
inline constexpr const char* kLwirPngSuffix = "_lwir.png";
inline constexpr const char* kLadarRangePngSuffix = "_ladar_range.png";
inline constexpr const char* kLadarIntensityPngSuffix = "_ladar_intensity.png";
inline constexpr const char* kPointsLasSuffix = "_points.las";
inline constexpr const char* kPointsPlySuffix = "_points.ply";
inline constexpr const char* kHeightTiffSuffix = "_height.tif";

}  // namespace littoral::output
