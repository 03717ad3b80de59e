#pragma once
// Material properties per sensor mode (docs/design.md, "Land cover: LCC-indexed splatting"): for every material class of
// lcc/material_class.hpp its visual albedo and roughness, an apparent-temperature model,
// emissivity per IR band, reflectance at the laser line and Blinn-Phong parameters, read from a
// CSV table (data/materials/materials.csv is built in; its README documents every column and
// where the values come from), and the in-band radiance each class emits, converted with the
// Planck integral once per band switch (band_attributes()), never per frame. Plain C++.

#include "lcc/material_class.hpp"
#include "radiometry/band.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace littoral::lcc {

struct MaterialProperties {
  Material material{};
  std::array<double, 3> albedo{};   // visual, linear
  double roughness = 0.0;
  double temperature_k = 0.0;       // sun at or below the horizon
  double sun_heating_k = 0.0;       // times sin(sun elevation) when the sun is up
  double emissivity_mwir = 0.0;
  double emissivity_lwir = 0.0;
  double reflectance_1064 = 0.0;
  double reflectance_1550 = 0.0;
  double specular = 0.0;
  double shininess = 1.0;
  // The class's tileable region (lcc/region_texture.hpp): relative amplitude of its albedo and
  // laser-reflectance variation, amplitude of its temperature variation (K) and the size of its
  // features (tree crowns, fields, roofs). Optional columns; these defaults where absent.
  double texture_contrast = 0.2;
  double temperature_contrast_k = 1.0;
  double texture_feature_m = 8.0;

  double temperature(double sun_elevation_deg) const;
  double emissivity(const radiometry::SpectralBand& band) const;  // MWIR or LWIR band
  // Diffuse reflectance at a laser line: the 1.064 and 1.55 um columns, and beyond them towards
  // 1 - emissivity of the MWIR (at 4 um) and LWIR (at 10 um) bands.
  double laser_reflectance(double wavelength_m) const;
};

// Codes of the materials a table holds beyond the land-cover classes (boats' parts):
// from here to 254 (255 is "no class"), in the order they were added.
inline constexpr int kFirstExtraMaterial = 128;
inline constexpr int kLastExtraMaterial = 254;

class MaterialTable {
 public:
  static MaterialTable builtin();
  // Throws DataError naming `source`, the line, the column, the value and the admissible range.
  static MaterialTable parse(std::string_view csv, const std::string& source);
  static MaterialTable read_csv(const std::filesystem::path& path);

  const MaterialProperties& operator[](Material material) const;
  // The land-cover classes in Material order, then the extra materials in code order.
  const std::vector<MaterialProperties>& all() const { return rows_; }

  // Adds a material no legend maps to (its `material` field is set to the new code) and returns
  // its code; throws InputError when all the extra codes are taken.
  int add_extra(MaterialProperties row);
  std::size_t extra_count() const { return rows_.size() - materials().size(); }
  // A land-cover class or an extra material by its code; null for codes it does not hold.
  const MaterialProperties* find(int code) const;

 private:
  std::vector<MaterialProperties> rows_;
};

// What a band needs per class, computed once when the band is switched to: emitted in-band
// radiance e B_band(T) (W m^-2 sr^-1) for IR bands, the laser reflectance for the laser band,
// the albedo's mean for the visual band (relative units).
struct BandAttributes {
  radiometry::SpectralBand band;
  std::vector<double> emitted_radiance;   // per class, in Material order
  std::vector<double> reflectance;        // per class: 1 - emissivity (IR), laser or visual
};

BandAttributes band_attributes(const MaterialTable& table, const radiometry::SpectralBand& band,
                               double sun_elevation_deg);

}  // namespace littoral::lcc
