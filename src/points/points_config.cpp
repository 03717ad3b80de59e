#include "points/points_config.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace littoral::points {

std::optional<CrsConfig> parse_crs(const std::string& text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "utm") return CrsConfig{CrsKind::kUtm, 0};
  if (lower == "ecef") return CrsConfig{CrsKind::kEcef, 4978};
  if (lower == "enu") return CrsConfig{CrsKind::kEnu, 0};
  if (lower == "local") return CrsConfig{CrsKind::kLocal, 0};
  if (lower.rfind("epsg:", 0) != 0 || lower.size() == 5) return std::nullopt;
  int code = 0;
  const char* end = lower.data() + lower.size();
  const auto [ptr, error] = std::from_chars(lower.data() + 5, end, code);
  if (error != std::errc() || ptr != end || code <= 0) return std::nullopt;
  if (code == 4978) return CrsConfig{CrsKind::kEcef, 4978};
  return CrsConfig{CrsKind::kEpsg, code};
}

std::string to_string(const CrsConfig& crs) {
  switch (crs.kind) {
    case CrsKind::kUtm: return "utm";
    case CrsKind::kEcef: return "ecef";
    case CrsKind::kEnu: return "enu";
    case CrsKind::kLocal: return "local";
    case CrsKind::kEpsg: break;
  }
  return "EPSG:" + std::to_string(crs.epsg);
}

}  // namespace littoral::points
