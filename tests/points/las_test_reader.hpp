#pragma once
// A LAS 1.4 reader for the tests, written from the ASPRS LAS 1.4 R15 tables (header table 3,
// VLR header table 5, point data record format 6 table 15, extra bytes table 24) and sharing
// nothing with the writer: the header's fields at their offsets, the VLRs, the points.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace littoral::points::test {

template <typename T>
T at(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
  T value{};
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

inline std::string text_at(const std::vector<std::uint8_t>& bytes, std::size_t offset, std::size_t size) {
  std::string s(reinterpret_cast<const char*>(bytes.data() + offset), size);
  return s.substr(0, s.find('\0'));
}

struct LasVlr {
  std::string user_id;
  std::uint16_t record_id = 0;
  std::vector<std::uint8_t> data;
};

struct LasPoint {
  double x = 0, y = 0, z = 0;
  std::uint16_t intensity = 0;
  int return_number = 0, number_of_returns = 0;
  std::uint8_t classification = 0;
  std::int16_t scan_angle = 0;
  std::uint16_t source_id = 0;
  double gps_time = 0;
  std::vector<std::uint8_t> extra;
};

struct LasFile {
  std::vector<std::uint8_t> bytes;
  std::vector<LasVlr> vlrs;
  std::vector<LasPoint> points;

  std::uint16_t header_size() const { return at<std::uint16_t>(bytes, 94); }
  std::uint32_t point_offset() const { return at<std::uint32_t>(bytes, 96); }
  std::uint32_t vlr_count() const { return at<std::uint32_t>(bytes, 100); }
  std::uint8_t format() const { return at<std::uint8_t>(bytes, 104); }
  std::uint16_t record_length() const { return at<std::uint16_t>(bytes, 105); }
  double scale(int axis) const { return at<double>(bytes, 131 + 8 * static_cast<std::size_t>(axis)); }
  double offset(int axis) const { return at<double>(bytes, 155 + 8 * static_cast<std::size_t>(axis)); }
  double max(int axis) const { return at<double>(bytes, 179 + 16 * static_cast<std::size_t>(axis)); }
  double min(int axis) const { return at<double>(bytes, 187 + 16 * static_cast<std::size_t>(axis)); }
  std::uint64_t point_count() const { return at<std::uint64_t>(bytes, 247); }
  std::uint64_t by_return(int r) const { return at<std::uint64_t>(bytes, 255 + 8 * static_cast<std::size_t>(r - 1)); }
  const LasVlr* vlr(const std::string& user, std::uint16_t record) const {
    for (const LasVlr& v : vlrs) {
      if (v.user_id == user && v.record_id == record) return &v;
    }
    return nullptr;
  }
};

inline LasFile parse_las(std::vector<std::uint8_t> bytes) {
  LasFile las;
  las.bytes = std::move(bytes);
  const auto& b = las.bytes;
  std::size_t offset = las.header_size();
  for (std::uint32_t k = 0; k < las.vlr_count(); ++k) {
    LasVlr v;
    v.user_id = text_at(b, offset + 2, 16);
    v.record_id = at<std::uint16_t>(b, offset + 18);
    const std::uint16_t length = at<std::uint16_t>(b, offset + 20);
    v.data.assign(b.begin() + static_cast<std::ptrdiff_t>(offset + 54),
                  b.begin() + static_cast<std::ptrdiff_t>(offset + 54 + length));
    offset += 54 + length;
    las.vlrs.push_back(std::move(v));
  }
  const std::size_t length = las.record_length();
  for (std::size_t p = las.point_offset(); p + length <= b.size(); p += length) {
    LasPoint point;
    point.x = at<std::int32_t>(b, p) * las.scale(0) + las.offset(0);
    point.y = at<std::int32_t>(b, p + 4) * las.scale(1) + las.offset(1);
    point.z = at<std::int32_t>(b, p + 8) * las.scale(2) + las.offset(2);
    point.intensity = at<std::uint16_t>(b, p + 12);
    point.return_number = at<std::uint8_t>(b, p + 14) & 15;
    point.number_of_returns = at<std::uint8_t>(b, p + 14) >> 4;
    point.classification = at<std::uint8_t>(b, p + 16);
    point.scan_angle = at<std::int16_t>(b, p + 18);
    point.source_id = at<std::uint16_t>(b, p + 20);
    point.gps_time = at<double>(b, p + 22);
    point.extra.assign(b.begin() + static_cast<std::ptrdiff_t>(p + 30), b.begin() + static_cast<std::ptrdiff_t>(p + length));
    las.points.push_back(std::move(point));
  }
  return las;
}

inline std::vector<std::uint8_t> file_bytes(const std::filesystem::path& path) {
  std::vector<std::uint8_t> bytes(std::filesystem::file_size(path));
  std::ifstream file(path, std::ios::binary);
  file.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

}  // namespace littoral::points::test
