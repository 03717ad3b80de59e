#include "radiometry/atmosphere.hpp"

#include "core/check.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace littoral::radiometry {
namespace {

constexpr std::array<const char*, 5> kColumns = {"sensor_altitude_m", "target_altitude_m",
                                                 "slant_range_m", "transmission", "path_radiance"};

// Index of v on a sorted axis and the weight of the next point (clamped at the edges).
std::pair<std::size_t, double> locate(const std::vector<double>& axis, double v) {
  if (v <= axis.front()) return {0, 0.0};
  if (v >= axis.back()) return {axis.size() - 2, 1.0};
  const auto upper = std::upper_bound(axis.begin(), axis.end(), v);
  const auto i = static_cast<std::size_t>(upper - axis.begin()) - 1;
  return {i, (v - axis[i]) / (axis[i + 1] - axis[i])};
}

}  // namespace

double koschmieder_extinction(double visibility_m) {
  LITTORAL_CHECK(visibility_m > 0.0, "visibility > 0");
  return 3.912 / visibility_m;
}

namespace {

// e^{-z/H}: the air's density at z relative to sea level's (1 with no scale height).
double relative_density(const BeerLambert& model, double altitude_m) {
  return std::isfinite(model.scale_height_m) ? std::exp(-altitude_m / model.scale_height_m) : 1.0;
}

// The optical depth from z1 to z2 along `slant_range_m`, given the relative density at the
// lower of the two.
double optical_depth(const BeerLambert& model, double z1, double z2, double slant_range_m,
                     double density_lo) {
  LITTORAL_CHECK(slant_range_m >= 0.0 && model.extinction_per_m >= 0.0, "range and extinction >= 0");
  const double h = model.scale_height_m;
  if (!std::isfinite(h)) return model.extinction_per_m * slant_range_m;
  if (std::abs(z2 - z1) < 1e-6 * h) {
    return model.extinction_per_m * slant_range_m * std::exp(-0.5 * (z1 + z2) / h);
  }
  // Mean of e^{-z/H} along the path, (e^{-z1/H} - e^{-z2/H}) H / (z2 - z1), written with
  // expm1 so that nearly equal altitudes keep their precision.
  const double dz = std::abs(z2 - z1);
  return model.extinction_per_m * slant_range_m * density_lo * (-std::expm1(-dz / h)) * h / dz;
}

PathOptics optics_of(const BeerLambert& model, double depth) {
  const double tau = std::exp(-depth);
  return {tau, (1.0 - tau) * model.air_radiance};
}

}  // namespace

PathOptics beer_lambert(const BeerLambert& model, double sensor_altitude_m,
                        double target_altitude_m, double slant_range_m) {
  const double lo = std::min(sensor_altitude_m, target_altitude_m);
  return optics_of(model, optical_depth(model, sensor_altitude_m, target_altitude_m, slant_range_m,
                                        relative_density(model, lo)));
}

AtmosphereTable AtmosphereTable::read_csv(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw DataError(path, "cannot open the atmosphere table");
  std::string line;
  int line_number = 1;
  if (!std::getline(file, line)) throw DataError(path, "empty file; expected a CSV header");
  const std::vector<std::string> header = csv_cells(line);
  std::array<std::size_t, 5> column{};
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    const auto found = std::find(header.begin(), header.end(), kColumns[c]);
    if (found == header.end()) {
      throw DataError(path, "line 1: no column '" + std::string(kColumns[c]) +
                                "'; expected sensor_altitude_m, target_altitude_m, slant_range_m, "
                                "transmission, path_radiance");
    }
    column[c] = static_cast<std::size_t>(found - header.begin());
  }
  std::map<std::array<double, 3>, PathOptics> rows;
  while (std::getline(file, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = csv_cells(line);
    std::array<double, 5> v{};
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      const std::string cell = column[c] < cells.size() ? cells[column[c]] : std::string();
      const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), v[c]);
      if (error != std::errc() || end != cell.data() + cell.size() || !std::isfinite(v[c])) {
        throw DataError(path, "line " + std::to_string(line_number) + ", column " + kColumns[c] +
                                  ": '" + cell + "' is not a finite number");
      }
    }
    if (v[3] < 0.0 || v[3] > 1.0) {
      throw DataError(path, "line " + std::to_string(line_number) +
                                ", column transmission: " + std::to_string(v[3]) +
                                " is outside [0, 1]");
    }
    if (v[4] < 0.0) {
      throw DataError(path, "line " + std::to_string(line_number) +
                                ", column path_radiance: negative value " + std::to_string(v[4]));
    }
    if (!rows.emplace(std::array<double, 3>{v[0], v[1], v[2]}, PathOptics{v[3], v[4]}).second) {
      throw DataError(path, "line " + std::to_string(line_number) +
                                ": this (sensor altitude, target altitude, slant range) is repeated");
    }
  }
  AtmosphereTable table;
  for (const auto& [key, value] : rows) {
    for (std::size_t a = 0; a < 3; ++a) table.axes_[a].push_back(key[a]);
  }
  for (auto& axis : table.axes_) {
    std::sort(axis.begin(), axis.end());
    axis.erase(std::unique(axis.begin(), axis.end()), axis.end());
    if (axis.size() < 2) throw DataError(path, "an axis has fewer than two values; a grid needs two");
  }
  if (rows.size() != table.axes_[0].size() * table.axes_[1].size() * table.axes_[2].size()) {
    throw DataError(path, std::to_string(rows.size()) + " rows do not fill the " +
                              std::to_string(table.axes_[0].size()) + " x " +
                              std::to_string(table.axes_[1].size()) + " x " +
                              std::to_string(table.axes_[2].size()) +
                              " grid of the axes' values: every combination must be present");
  }
  for (const auto& [key, value] : rows) table.values_.push_back(value);  // std::map: sorted order
  return table;
}

PathOptics AtmosphereTable::at(double sensor_altitude_m, double target_altitude_m,
                               double slant_range_m) const {
  const auto [i, fi] = locate(axes_[0], sensor_altitude_m);
  const auto [j, fj] = locate(axes_[1], target_altitude_m);
  const auto [k, fk] = locate(axes_[2], slant_range_m);
  const std::size_t nj = axes_[1].size(), nk = axes_[2].size();
  PathOptics out{0.0, 0.0};
  for (int c = 0; c < 8; ++c) {
    const std::size_t a = i + (c & 1), b = j + ((c >> 1) & 1), r = k + ((c >> 2) & 1);
    const double w = ((c & 1) ? fi : 1.0 - fi) * (((c >> 1) & 1) ? fj : 1.0 - fj) *
                     (((c >> 2) & 1) ? fk : 1.0 - fk);
    const PathOptics& v = values_[(a * nj + b) * nk + r];
    out.transmission += w * v.transmission;
    out.path_radiance += w * v.path_radiance;
  }
  return out;
}

PathOptics SlantPath::path(double sensor_altitude_m, double target_altitude_m,
                           double slant_range_m) const {
  if (table_) return table_->at(sensor_altitude_m, target_altitude_m, slant_range_m);
  return beer_lambert(model_, sensor_altitude_m, target_altitude_m, slant_range_m);
}

SunPath SlantPath::sun_path(double sun_elevation_rad) const {
  if (sun_elevation_rad <= 0.0) return {};
  // Ten scale heights (or 100 km) up: the rest of the column is below e^-10 of it.
  const double depth = table_ ? 1.0e5 : std::min(10.0 * model_.scale_height_m, 1.0e5);
  const double slant = depth / std::sin(sun_elevation_rad);
  const double h = model_.scale_height_m;
  const double mean_density = std::isfinite(h) ? -std::expm1(-depth / h) * h / depth : 1.0;
  return {true, depth, slant, slant * mean_density};
}

double SlantPath::sun_transmission(double altitude_m, const SunPath& sun) const {
  if (!sun.above_horizon) return 0.0;
  if (table_) return table_->at(altitude_m + sun.depth_m, altitude_m, sun.slant_m).transmission;
  return std::exp(-model_.extinction_per_m * relative_density(model_, altitude_m) *
                  sun.relative_slant_m);
}

LitPath SlantPath::lit_path(double sensor_altitude_m, double target_altitude_m,
                            double slant_range_m, const SunPath& sun) const {
  if (table_ || !sun.above_horizon) {
    return {path(sensor_altitude_m, target_altitude_m, slant_range_m),
            sun_transmission(target_altitude_m, sun)};
  }
  const double density_target = relative_density(model_, target_altitude_m);
  const double density_lo = target_altitude_m <= sensor_altitude_m
                                ? density_target
                                : relative_density(model_, sensor_altitude_m);
  return {optics_of(model_, optical_depth(model_, sensor_altitude_m, target_altitude_m,
                                          slant_range_m, density_lo)),
          std::exp(-model_.extinction_per_m * density_target * sun.relative_slant_m)};
}

}  // namespace littoral::radiometry
