#include "points/point_files.hpp"

#include "core/check.hpp"
#include "core/version.hpp"
#include "points/classification.hpp"
#include "points/gps_time.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace littoral::points {
namespace {

constexpr std::size_t kHeaderSize = 375;
constexpr std::size_t kFormat6Size = 30;
constexpr std::size_t kExtraBytesDescriptorSize = 192;

// Little-endian writing into a byte buffer.
class Bytes {
 public:
  explicit Bytes(std::vector<std::uint8_t>& out) : out_(out) {}
  template <typename T>
  void put(T value) {
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));  // the machines littoral builds for are little endian
    out_.insert(out_.end(), raw, raw + sizeof(T));
  }
  void text(const std::string& s, std::size_t size) {  // NUL-padded, truncated to size
    for (std::size_t i = 0; i < size; ++i) out_.push_back(i < s.size() ? static_cast<std::uint8_t>(s[i]) : 0);
  }
  void zeros(std::size_t n) { out_.insert(out_.end(), n, 0); }
  template <typename T>
  void put_at(std::size_t offset, T value) { std::memcpy(out_.data() + offset, &value, sizeof(T)); }

 private:
  std::vector<std::uint8_t>& out_;
};

struct ExtraField {
  const char* name;
  std::uint8_t type;  // LAS 1.4 table 25: 1 uchar, 3 ushort, 4 short, 9 float
  double no_data;
  const char* description;
};

constexpr ExtraField kExtra[] = {
    {"range", 9, 0.0, "measured range, m"},
    {"ideal_range", 9, std::numeric_limits<double>::quiet_NaN(), "noise-free range, m"},
    {"intensity_w_m2", 9, 0.0, "measured irradiance, W/m^2"},
    {"incidence", 9, std::numeric_limits<double>::quiet_NaN(), "ray to normal angle, deg"},
    {"material", 1, 255.0, "littoral material code"},
    {"boat", 4, -1.0, "scene boat index, -1: none"},
    {"row", 3, 0.0, "detector row from the top"},
    {"column", 3, 0.0, "detector column from the left"},
};
constexpr std::size_t kExtraBytes = 4 * 4 + 1 + 2 + 2 + 2;

void vlr_header(Bytes& b, const char* user, std::uint16_t record, std::size_t length, const char* description) {
  LITTORAL_CHECK(length <= 65535, "a VLR under 64 KiB");
  b.put<std::uint16_t>(0);
  b.text(user, 16);
  b.put<std::uint16_t>(record);
  b.put<std::uint16_t>(static_cast<std::uint16_t>(length));
  b.text(description, 32);
}

void extra_bytes_vlr(Bytes& b) {
  vlr_header(b, "LASF_Spec", 4, std::size(kExtra) * kExtraBytesDescriptorSize, "extra bytes");
  for (const ExtraField& f : kExtra) {
    b.zeros(2);
    b.put<std::uint8_t>(f.type);
    const bool has_no_data = !std::isnan(f.no_data);
    b.put<std::uint8_t>(has_no_data ? 1 : 0);  // options bit 0: no_data is valid
    b.text(f.name, 32);
    b.zeros(4);
    // no_data in the field's type family: integers as int64/uint64, floats as double.
    if (f.type == 9) b.put<double>(has_no_data ? f.no_data : 0.0);
    else if (f.type == 4) b.put<std::int64_t>(static_cast<std::int64_t>(f.no_data));
    else b.put<std::uint64_t>(static_cast<std::uint64_t>(f.no_data));
    b.zeros(16 + 8 + 16 + 8 + 16);  // deprecated, min, deprecated, max, deprecated
    b.put<double>(0.0);             // scale (unused: options bit 3 clear)
    b.zeros(16);
    b.put<double>(0.0);  // offset
    b.zeros(16);
    b.text(f.description, 32);
  }
}

struct Quantisation {
  glm::dvec3 scale{1e-4}, offset{0.0};
  glm::dvec3 steps_per_unit() const { return 1.0 / scale; }
  glm::dvec3 min{0.0}, max{0.0};
};

Quantisation quantisation(std::span<const LadarPoint> points, bool geographic) {
  Quantisation q;
  if (points.empty()) return q;
  q.min = q.max = points.front().position;
  for (const LadarPoint& p : points) {
    q.min = glm::min(q.min, p.position);
    q.max = glm::max(q.max, p.position);
  }
  for (int axis = 0; axis < 3; ++axis) {
    double step = geographic && axis < 2 ? 1e-9 : 1e-4;
    const double unit = geographic && axis < 2 ? 1e-3 : 1.0;  // offsets on round values
    q.offset[axis] = std::round(0.5 * (q.min[axis] + q.max[axis]) / unit) * unit;
    const double reach = std::max(q.max[axis] - q.offset[axis], q.offset[axis] - q.min[axis]);
    while (reach / step > 2.0e9) step *= 10.0;  // a frame wider than 200 km: coarser steps
    q.scale[axis] = step;
  }
  return q;
}

// The nearest integer, halves away from zero (std::lround's rule without its library call; that
// call and a division per coordinate took half of the records' time).
template <typename Int>
Int rounded(double value) {
  return static_cast<Int>(value < 0.0 ? value - 0.5 : value + 0.5);
}

// One point's record, format 6 (table 15), then the extra bytes in descriptor order, each field
// copied to its offset in the record.
void point_record(const LadarPoint& p, const glm::dvec3& offset, const glm::dvec3& steps_per_unit,
                  double counts_per_w, std::uint16_t source_id, std::uint8_t* record) {
  const auto put = [&](std::size_t at, auto value) { std::memcpy(record + at, &value, sizeof value); };
  const glm::dvec3 steps = (p.position - offset) * steps_per_unit;
  put(0, rounded<std::int32_t>(steps.x));
  put(4, rounded<std::int32_t>(steps.y));
  put(8, rounded<std::int32_t>(steps.z));
  put(12, rounded<std::uint16_t>(std::clamp(p.intensity_w_m2 * counts_per_w, 0.0, 65535.0)));
  put(14, static_cast<std::uint8_t>(p.return_number | (p.number_of_returns << 4)));
  put(15, std::uint8_t{0});  // classification flags, scanner channel, scan direction, edge
  put(16, p.classification);
  put(17, std::uint8_t{0});  // user data
  put(18, rounded<std::int16_t>(p.scan_angle_deg / 0.006));
  put(20, source_id);
  put(22, p.gps_time_s);
  put(30, p.range_m);
  put(34, p.ideal_range_m);
  put(38, p.intensity_w_m2);
  put(42, p.incidence_deg);
  put(46, p.material);
  put(47, p.boat);
  put(49, p.row);
  put(51, p.column);
}

}  // namespace

double intensity_scale(std::span<const LadarPoint> points) {
  float peak = 0.0f;
  for (const LadarPoint& p : points) peak = std::max(peak, p.intensity_w_m2);
  return peak > 0.0f ? static_cast<double>(peak) / 65535.0 : 1.0;
}

PointFileLayout las_layout(std::span<const LadarPoint> points, const PointFileInfo& info) {
  const Quantisation q = quantisation(points, info.geographic);
  const double w_per_count = intensity_scale(points);
  const double counts_per_w = 1.0 / w_per_count;
  const std::string wkt = info.crs_wkt + '\0';
  const std::string table = classification_table();
  const std::string about =
      nlohmann::json{{"intensity_w_m2_per_count", w_per_count},
                     {"crs", info.crs_name},
                     {"gps_time", info.epoch},
                     {"sensor", info.sensor},
                     {"frame", info.frame}}
          .dump();
  std::vector<std::uint8_t> out;
  out.reserve(kHeaderSize + 4096);
  Bytes b(out);
  // Header (LAS 1.4 R15, table 3).
  b.text("LASF", 4);
  b.put<std::uint16_t>(info.source_id);
  b.put<std::uint16_t>(1u | 16u);  // bit 0: adjusted standard GPS time; bit 4: CRS as WKT
  b.zeros(16);                     // project GUID
  b.put<std::uint8_t>(1);
  b.put<std::uint8_t>(4);
  b.text("littoral simulation", 32);
  b.text(std::string("littoral ") + kVersion, 32);
  const CalendarDay day = utc_day_of_adjusted_gps(info.gps_time_s);
  b.put<std::uint16_t>(static_cast<std::uint16_t>(day.day_of_year));
  b.put<std::uint16_t>(static_cast<std::uint16_t>(day.year));
  b.put<std::uint16_t>(kHeaderSize);
  const std::size_t offset_field = out.size();
  b.put<std::uint32_t>(0);  // offset to point data, below
  b.put<std::uint32_t>(4);  // VLRs
  b.put<std::uint8_t>(6);
  b.put<std::uint16_t>(static_cast<std::uint16_t>(kFormat6Size + kExtraBytes));
  b.put<std::uint32_t>(0);  // legacy point count: 0 for formats 6 to 10
  b.zeros(5 * 4);           // legacy points by return
  for (int axis = 0; axis < 3; ++axis) b.put<double>(q.scale[axis]);
  for (int axis = 0; axis < 3; ++axis) b.put<double>(q.offset[axis]);
  for (int axis = 0; axis < 3; ++axis) {
    b.put<double>(q.max[axis]);
    b.put<double>(q.min[axis]);
  }
  b.put<std::uint64_t>(0);  // waveform data
  b.put<std::uint64_t>(0);  // first EVLR
  b.put<std::uint32_t>(0);  // EVLRs
  b.put<std::uint64_t>(points.size());
  std::array<std::uint64_t, 15> by_return{};
  for (const LadarPoint& p : points) ++by_return[static_cast<std::size_t>(p.return_number - 1)];
  for (const std::uint64_t count : by_return) b.put<std::uint64_t>(count);
  LITTORAL_CHECK(out.size() == kHeaderSize, "the LAS 1.4 header's size");
  // VLRs.
  vlr_header(b, "LASF_Projection", 2112, wkt.size(), "OGC WKT2 coordinate system");
  b.text(wkt, wkt.size());
  extra_bytes_vlr(b);
  vlr_header(b, "littoral", 1, table.size(), "material to ASPRS class, CSV");
  b.text(table, table.size());
  vlr_header(b, "littoral", 2, about.size(), "intensity scale, CRS, time, JSON");
  b.text(about, about.size());
  b.put_at<std::uint32_t>(offset_field, static_cast<std::uint32_t>(out.size()));
  PointFileLayout layout;
  layout.head = std::move(out);
  layout.record_size = kFormat6Size + kExtraBytes;
  layout.count = points.size();
  layout.records = [points, offset = q.offset, steps = q.steps_per_unit(), counts_per_w,
                    source_id = info.source_id](std::size_t first, std::size_t end, std::uint8_t* record) {
    for (std::size_t i = first; i < end; ++i, record += kFormat6Size + kExtraBytes) {
      point_record(points[i], offset, steps, counts_per_w, source_id, record);
    }
  };
  return layout;
}

}  // namespace littoral::points
