#pragma once
// In-band atmospheric transmission and path radiance along a slant path (docs/design.md, "Flash
// ladar and passive radiance: propagation"): from a table over sensor altitude, target altitude
// and slant range, as a MODTRAN run produces it, interpolated trilinearly; or, by default,
// Beer-Lambert with an extinction coefficient that falls off exponentially with altitude,
//   beta(z) = beta0 exp(-z / H),  tau = exp(-integral of beta ds)
//           = exp(-beta0 H R / (z2 - z1) (e^{-z1/H} - e^{-z2/H}))   (beta0 R e^{-z/H} if z1 = z2),
// and the path radiance of an isothermal path (1 - tau) L_air (L_air: the band radiance of the
// air, or the horizon sky in the visual band). The table is read and checked once; a query is a
// few multiplications, so passes evaluate it per frame or per pixel. Plain C++.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace littoral::radiometry {

struct PathOptics {
  double transmission = 1.0;     // in [0, 1]
  double path_radiance = 0.0;    // W m^-2 sr^-1 in band (relative units in the visual band)
};

struct BeerLambert {
  double extinction_per_m = 0.0;   // beta0 at altitude 0
  double scale_height_m = 8000.0;  // H; infinity for a homogeneous atmosphere
  double air_radiance = 0.0;       // L_air
};

// Extinction of the visual band for a meteorological range (Koschmieder: 3.912 / V).
double koschmieder_extinction(double visibility_m);

PathOptics beer_lambert(const BeerLambert& model, double sensor_altitude_m,
                        double target_altitude_m, double slant_range_m);

// A regular grid over (sensor altitude, target altitude, slant range): every combination of the
// axes' values present once. CSV with a header naming the columns sensor_altitude_m,
// target_altitude_m, slant_range_m, transmission, path_radiance (any order, more allowed).
// Queries outside the axes are clamped to the nearest table edge.
class AtmosphereTable {
 public:
  // Throws DataError naming the file, line and column on anything malformed: a missing column,
  // a value that is not a finite number, transmission outside [0, 1], negative path radiance,
  // fewer than two values on an axis, or a grid point missing or repeated.
  static AtmosphereTable read_csv(const std::filesystem::path& path);

  PathOptics at(double sensor_altitude_m, double target_altitude_m, double slant_range_m) const;

  const std::vector<double>& sensor_altitudes() const { return axes_[0]; }
  const std::vector<double>& target_altitudes() const { return axes_[1]; }
  const std::vector<double>& slant_ranges() const { return axes_[2]; }

 private:
  std::vector<double> axes_[3];
  std::vector<PathOptics> values_;  // sensor-major, then target, then range
};

// The sun's path down through the atmosphere at one elevation: how deep a column it crosses and
// along how long a slant (SlantPath::sun_path), so that many altitudes under one sun share them.
struct SunPath {
  bool above_horizon = false;
  double depth_m = 0.0;  // the column's height above the altitude asked for
  double slant_m = 0.0;  // depth / sin(elevation)
  // Beer-Lambert: the slant times the column's mean density relative to its foot's,
  // (1 - e^{-depth/H}) H / depth, so that the optical depth down to z is beta0 e^{-z/H} of it.
  double relative_slant_m = 0.0;
};

// A lit sample's two paths: the sensor's to it and the sun's down to it (SlantPath::lit_path).
struct LitPath {
  PathOptics sensor;
  double sun_transmission = 0.0;
};

// One band's slant path: Beer-Lambert with an altitude scale height by default, or a table.
class SlantPath {
 public:
  explicit SlantPath(const BeerLambert& model) : model_(model) {}
  explicit SlantPath(AtmosphereTable table) : table_(std::move(table)) {}

  PathOptics path(double sensor_altitude_m, double target_altitude_m, double slant_range_m) const;
  // Transmission from the top of the atmosphere down to `altitude_m` along the sun's direction
  // (0 with the sun at or below the horizon).
  double sun_transmission(double altitude_m, double sun_elevation_rad) const {
    return sun_transmission(altitude_m, sun_path(sun_elevation_rad));
  }
  SunPath sun_path(double sun_elevation_rad) const;
  double sun_transmission(double altitude_m, const SunPath& sun) const;
  // path() to the target and sun_transmission() at its altitude, the same values, with the
  // exponential of the target's altitude worked out once for both.
  LitPath lit_path(double sensor_altitude_m, double target_altitude_m, double slant_range_m,
                   const SunPath& sun) const;
  bool tabulated() const { return table_.has_value(); }

 private:
  BeerLambert model_;
  std::optional<AtmosphereTable> table_;
};

}  // namespace littoral::radiometry
