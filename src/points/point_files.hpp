#pragma once
// A ladar frame's points as files (docs/outputs.md, "Point clouds"):
//  - LAS 1.4 (ASPRS LAS Specification 1.4 R15), point data record format 6: a 375-byte header
//    (global encoding: adjusted standard GPS time, CRS as WKT; legacy point counts zero as the
//    format requires), the VLRs "LASF_Projection" 2112 (OGC WKT2 of the CRS), "LASF_Spec" 4
//    (extra bytes: range, ideal range, intensity in W/m^2, incidence, material, boat, row,
//    column), "littoral" 1 (the material-to-class table, CSV) and "littoral" 2 (the intensity
//    scale, the CRS's name, the time's epoch, as JSON); scale 0.1 mm (1e-9 degree for a
//    geographic CRS) and offsets at the points' centre, so quantisation stays within 0.05 mm an axis;
//  - PLY, binary little endian, the same fields as properties (CRS and scale in comments).
// Deterministic: the same points give the same bytes (the file's creation day is the frame's
// GPS day). Plain C++.

#include "points/ladar_points.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace littoral::points {

struct PointFileInfo {
  std::string crs_wkt;
  std::string crs_name;
  std::string epoch;             // how GPS time relates to scene time, in words
  std::uint16_t source_id = 0;   // file and point source id: the frame number mod 65536
  std::string sensor;
  int frame = 0;
  double gps_time_s = 0.0;       // the frame's (its creation day)
  bool geographic = false;       // x, y in degrees
};

// Intensity counts: the frame's largest measured intensity is 65535, zero or negative is 0.
double intensity_scale(std::span<const LadarPoint> points);

// A point file: its head (header and VLRs) and its fixed-size records, made on demand so that
// the file is written in blocks that stay in cache rather than assembled whole in memory. The
// layouts refer to the points they were made from, which must outlive them.
struct PointFileLayout {
  std::vector<std::uint8_t> head;
  std::size_t record_size = 0, count = 0;
  std::function<void(std::size_t first, std::size_t end, std::uint8_t* out)> records;  // [first, end)
};

PointFileLayout las_layout(std::span<const LadarPoint> points, const PointFileInfo& info);
PointFileLayout ply_layout(std::span<const LadarPoint> points, const PointFileInfo& info);

// The whole file in memory, and the file written; write_points_file throws RuntimeFailure
// naming the file.
std::vector<std::uint8_t> file_bytes(const PointFileLayout& layout);
void write_points_file(const std::filesystem::path& path, const PointFileLayout& layout);

inline std::vector<std::uint8_t> las_bytes(std::span<const LadarPoint> points, const PointFileInfo& info) {
  return file_bytes(las_layout(points, info));
}
inline std::vector<std::uint8_t> ply_bytes(std::span<const LadarPoint> points, const PointFileInfo& info) {
  return file_bytes(ply_layout(points, info));
}

}  // namespace littoral::points
