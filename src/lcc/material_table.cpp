#include "lcc/material_table.hpp"

#include "core/check.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "radiometry/planck.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace littoral::lcc {

extern const std::string_view kBuiltinMaterials;  // builtin_materials.cpp (generated)

namespace {

struct Column {
  const char* name;
  double lo, hi;
  bool lo_open;
  double MaterialProperties::*field;
};

const Column kColumns[] = {
    {"roughness", 0.0, 1.0, false, &MaterialProperties::roughness},
    {"temperature_k", 150.0, 400.0, true, &MaterialProperties::temperature_k},
    {"sun_heating_k", 0.0, 60.0, false, &MaterialProperties::sun_heating_k},
    {"emissivity_mwir", 0.0, 1.0, true, &MaterialProperties::emissivity_mwir},
    {"emissivity_lwir", 0.0, 1.0, true, &MaterialProperties::emissivity_lwir},
    {"reflectance_1064", 0.0, 1.0, false, &MaterialProperties::reflectance_1064},
    {"reflectance_1550", 0.0, 1.0, false, &MaterialProperties::reflectance_1550},
    {"specular", 0.0, 1.0, false, &MaterialProperties::specular},
    {"shininess", 1.0, 10000.0, false, &MaterialProperties::shininess},
};
// Optional: a table without them (tables written before regions existed) keeps the defaults.
const Column kOptionalColumns[] = {
    {"texture_contrast", 0.0, 1.0, false, &MaterialProperties::texture_contrast},
    {"temperature_contrast_k", 0.0, 30.0, false, &MaterialProperties::temperature_contrast_k},
    {"texture_feature_m", 0.0, 1000.0, true, &MaterialProperties::texture_feature_m},
};
const char* const kAlbedo[] = {"albedo_r", "albedo_g", "albedo_b"};

[[noreturn]] void fail_at(const std::string& source, int line, const std::string& message) {
  throw DataError(source, "line " + std::to_string(line) + ": " + message);
}

}  // namespace

double MaterialProperties::temperature(double sun_elevation_deg) const {
  const double s = std::sin(sun_elevation_deg * std::numbers::pi / 180.0);
  return temperature_k + sun_heating_k * std::max(0.0, s);
}

double MaterialProperties::emissivity(const radiometry::SpectralBand& band) const {
  LITTORAL_CHECK(band.kind == radiometry::BandKind::kMwir || band.kind == radiometry::BandKind::kLwir,
                 "an IR band");
  return band.kind == radiometry::BandKind::kMwir ? emissivity_mwir : emissivity_lwir;
}

double MaterialProperties::laser_reflectance(double wavelength_m) const {
  // Piecewise linear in wavelength through the two laser lines and, by Kirchhoff, the thermal
  // bands' 1 - emissivity at 4 and 10 um (a 3.8 or 10.6 um line reflects as the ground emits).
  constexpr std::array<double, 4> kNodes{1.064e-6, 1.55e-6, 4.0e-6, 10.0e-6};
  const std::array<double, 4> values{reflectance_1064, reflectance_1550, 1.0 - emissivity_mwir,
                                     1.0 - emissivity_lwir};
  const double w = std::clamp(wavelength_m, kNodes.front(), kNodes.back());
  std::size_t k = 0;
  while (k + 2 < kNodes.size() && w > kNodes[k + 1]) ++k;
  const double f = (w - kNodes[k]) / (kNodes[k + 1] - kNodes[k]);
  return values[k] + f * (values[k + 1] - values[k]);
}

MaterialTable MaterialTable::parse(std::string_view csv, const std::string& source) {
  std::istringstream text{std::string(csv)};
  std::string line;
  auto fail = [&](int number, const std::string& message) { fail_at(source, number, message); };
  if (!std::getline(text, line)) fail(1, "empty; expected a header");
  const std::vector<std::string> header = csv_cells(line);
  auto index_of = [&](const std::string& name) {
    const auto found = std::find(header.begin(), header.end(), name);
    if (found == header.end()) fail(1, "no column '" + name + "'");
    return static_cast<std::size_t>(found - header.begin());
  };
  const std::size_t name_column = index_of("name");
  std::vector<bool> seen(materials().size(), false);
  std::vector<MaterialProperties> rows(materials().size());
  for (int number = 2; std::getline(text, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = csv_cells(line);
    const std::string name = name_column < cells.size() ? cells[name_column] : "";
    const auto material = material_from_name(name);
    if (!material) fail(number, "'" + name + "' is not a material class");
    const auto slot = static_cast<std::size_t>(*material) - 1;
    if (seen[slot]) fail(number, "material '" + name + "' appears twice");
    seen[slot] = true;
    MaterialProperties& row = rows[slot];
    row.material = *material;
    auto number_at = [&](const char* column, double lo, double hi, bool lo_open) {
      const std::size_t c = index_of(column);
      const std::string cell = c < cells.size() ? cells[c] : "";
      double value = 0.0;
      const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
      const bool in_range = (lo_open ? value > lo : value >= lo) && value <= hi;
      if (error != std::errc() || end != cell.data() + cell.size() || !std::isfinite(value) ||
          !in_range) {
        fail(number, std::string("column ") + column + " = '" + cell + "': expected a number in " +
                         (lo_open ? "(" : "[") + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      }
      return value;
    };
    for (std::size_t k = 0; k < 3; ++k) row.albedo[k] = number_at(kAlbedo[k], 0.0, 1.0, false);
    for (const Column& column : kColumns) {
      row.*column.field = number_at(column.name, column.lo, column.hi, column.lo_open);
    }
    for (const Column& column : kOptionalColumns) {
      if (std::find(header.begin(), header.end(), column.name) == header.end()) continue;
      row.*column.field = number_at(column.name, column.lo, column.hi, column.lo_open);
    }
  }
  for (std::size_t k = 0; k < seen.size(); ++k) {
    if (!seen[k]) {
      throw DataError(source, "no row for material '" +
                                  std::string(materials()[k].name) +
                                  "': every material class needs one");
    }
  }
  MaterialTable table;
  table.rows_ = std::move(rows);
  return table;
}

MaterialTable MaterialTable::builtin() { return parse(kBuiltinMaterials, "built-in materials.csv"); }

MaterialTable MaterialTable::read_csv(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw DataError(path, "cannot open the material table");
  std::stringstream text;
  text << file.rdbuf();
  return parse(text.str(), path.string());
}

const MaterialProperties& MaterialTable::operator[](Material material) const {
  return rows_.at(static_cast<std::size_t>(material) - 1);
}

int MaterialTable::add_extra(MaterialProperties row) {
  const int code = kFirstExtraMaterial + static_cast<int>(extra_count());
  if (code > kLastExtraMaterial) {
    throw InputError("a scene may define at most " +
                      std::to_string(kLastExtraMaterial - kFirstExtraMaterial + 1) +
                      " materials beyond the land cover (boats' parts); this one has more");
  }
  row.material = static_cast<Material>(code);
  rows_.push_back(row);
  return code;
}

const MaterialProperties* MaterialTable::find(int code) const {
  const auto classes = static_cast<int>(materials().size());
  std::size_t slot = 0;
  if (code >= 1 && code <= classes) {
    slot = static_cast<std::size_t>(code - 1);
  } else if (code >= kFirstExtraMaterial && code < kFirstExtraMaterial + static_cast<int>(extra_count())) {
    slot = static_cast<std::size_t>(classes + code - kFirstExtraMaterial);
  } else {
    return nullptr;
  }
  return &rows_[slot];
}

BandAttributes band_attributes(const MaterialTable& table, const radiometry::SpectralBand& band,
                               double sun_elevation_deg) {
  BandAttributes out{band, {}, {}};
  for (const MaterialProperties& m : table.all()) {
    switch (band.kind) {
      case radiometry::BandKind::kMwir:
      case radiometry::BandKind::kLwir: {
        const double e = m.emissivity(band);
        out.emitted_radiance.push_back(
            e * radiometry::band_radiance(band.lo_m, band.hi_m, m.temperature(sun_elevation_deg)));
        out.reflectance.push_back(1.0 - e);
        break;
      }
      case radiometry::BandKind::kLaser:
        out.emitted_radiance.push_back(0.0);  // thermal emission at ~1 um is negligible
        out.reflectance.push_back(m.laser_reflectance(band.centre_m()));
        break;
      case radiometry::BandKind::kVisual:
        out.emitted_radiance.push_back(0.0);
        out.reflectance.push_back((m.albedo[0] + m.albedo[1] + m.albedo[2]) / 3.0);
        break;
    }
  }
  return out;
}

}  // namespace littoral::lcc
