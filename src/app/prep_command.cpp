#include "app/commands.hpp"

#include "core/error.hpp"
#include "scene/scene_reader.hpp"

#include <charconv>
#include <cstdio>

namespace littoral::app {
namespace {

GeodeticPosition parse_anchor(const std::string& text) {
  const auto comma = text.find(',');
  double lat = 0.0, lon = 0.0;
  auto parse = [](std::string_view part, double& value) {
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    return error == std::errc() && end == part.data() + part.size();
  };
  if (comma == std::string::npos || !parse(std::string_view(text).substr(0, comma), lat) ||
      !parse(std::string_view(text).substr(comma + 1), lon)) {
    throw InputError("--anchor '" + text + "' is not LAT,LON in decimal degrees (e.g. 36.958,-3.459)");
  }
  return {lat, lon, 0.0};
}

}  // namespace

void prep_command(PrepRequest request, std::ostream& out) {
  if (request.anchor.empty() == request.scene.empty()) {
    throw InputError("prep needs exactly one of --anchor LAT,LON and --scene SCENE");
  }
  request.options.anchor = request.scene.empty() ? parse_anchor(request.anchor)
                                                 : read_scene(request.scene).anchor;
  prep::Progress progress(!request.quiet);
  const prep::PrepReport report = prep::run_prep(request.options, progress);
  char line[256];
  std::snprintf(line, sizeof line, "package %s: %d x %d cells at %.3f m, %zu levels\n",
                request.options.out.string().c_str(), report.width_px, report.height_px,
                report.resolution_m, report.manifest["levels"].size());
  out << line << "  no data: " << report.holes_filled << " small holes filled ("
      << report.hole_px_filled << " px), " << report.holes_left << " large holes left ("
      << report.hole_px_left << " px), " << report.open_sea_px << " px open sea\n"
      << "  water: " << report.water_px << " px";
  if (request.options.bathymetry) out << ", bathymetry blended over " << report.blended_px << " px";
  out << '\n';
}

}  // namespace littoral::app
