#include "ocean/ocean_surface.hpp"

#include "core/check.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace littoral::ocean {
namespace {

constexpr double kDeepBlendRatio = 2.0;  // deep water alone from twice the first band's depth
constexpr double kNewtonTolerance_m = 1e-6;
constexpr int kNewtonIterations = 24;

// Bilinear, wrapped sample weights of world (x, y) on a cascade's grid.
struct Tap {
  std::size_t s00, s10, s01, s11;
  double fx, fy;
};

Tap tap(const CascadeSpec& spec, double x, double y) {
  const int n = spec.n;
  const double scale = n / spec.patch_m;
  auto wrap = [n](double u, int& i0, int& i1, double& f) {
    const double w = u - n * std::floor(u / n);
    const double fl = std::floor(w);
    i0 = static_cast<int>(fl) % n;
    i1 = (i0 + 1) % n;
    f = w - fl;
  };
  int x0, x1, y0, y1;
  Tap t{};
  wrap(x * scale, x0, x1, t.fx);
  wrap(y * scale, y0, y1, t.fy);
  const std::size_t row0 = static_cast<std::size_t>(y0) * n, row1 = static_cast<std::size_t>(y1) * n;
  t.s00 = row0 + x0, t.s10 = row0 + x1, t.s01 = row1 + x0, t.s11 = row1 + x1;
  return t;
}

double lerp_field(const float* f, const Tap& t) {
  const double a = f[t.s00] + t.fx * (f[t.s10] - f[t.s00]);
  const double b = f[t.s01] + t.fx * (f[t.s11] - f[t.s01]);
  return a + t.fy * (b - a);
}

// All fields at an undisplaced point, summed over cascades and blended over bands.
struct PointFields {
  std::array<double, kFieldCount> v{};
};

}  // namespace

OceanSurface::OceanSurface(const OceanConfig& config) : config_(config) {
  LITTORAL_CHECK(config.n >= 4 && (config.n & (config.n - 1)) == 0, "ocean n a power of two");
  LITTORAL_CHECK(config.cascades >= 1, "at least one cascade");
  specs_ = plan_cascades(config.sea, config.n, config.cascades, config.first_patch_m);
  band_depths_.push_back(kDeep);
  std::vector<double> shallow = config.depth_bands_m;
  std::sort(shallow.begin(), shallow.end(), std::greater<>());
  for (double d : shallow) {
    LITTORAL_CHECK(d > 0.0 && std::isfinite(d), "depth bands finite and > 0");
    if (d < band_depths_.back()) band_depths_.push_back(d);
  }
  const CascadeOptions options{config.choppiness, config.velocities, 1.0};
  for (const double depth : band_depths_) {
    double m0 = 0.0;
    for (const CascadeSpec& spec : specs_) {
      m0 += band_variance(config.sea, depth, std::max(spec.k_lo, 1e-9), spec.k_hi);
    }
    const double hs = 4.0 * std::sqrt(m0);
    const double cap = std::isfinite(depth) ? config.breaking_ratio * depth : hs;
    const double scale = hs > cap && hs > 0.0 ? cap / hs : 1.0;
    band_hs_.push_back(hs * scale);
    for (int c = 0; c < static_cast<int>(specs_.size()); ++c) {
      CascadeOptions o = options;
      o.amplitude_scale = scale;
      o.derivatives = !std::isfinite(depth) || config.band_derivatives;
      cascades_.push_back(std::make_unique<WaveCascade>(config.sea, specs_[c], depth, config.seed, c, o));
    }
  }
  if (config.foam) {
    for (std::size_t c = 0; c < specs_.size(); ++c) {
      foam_history_.push_back(std::make_unique<FoamHistory>(config.foam_config));
    }
    foam_lattice_.resize(specs_.size());
  }
  band_time_.assign(band_depths_.size(), time_);
}

WaveCascade& OceanSurface::cascade(int band, int index) {
  return *cascades_.at(static_cast<std::size_t>(band) * specs_.size() + index);
}

const WaveCascade& OceanSurface::cascade(int band, int index) const {
  return *cascades_.at(static_cast<std::size_t>(band) * specs_.size() + index);
}

double OceanSurface::band_significant_height(int band) const { return band_hs_.at(band); }

BandWeights OceanSurface::band_weights(double depth_m) const {
  BandWeights w;
  if (!(depth_m > 0.0)) return w;  // dry or no data: still
  const int last = static_cast<int>(band_depths_.size()) - 1;
  if (last == 0 || depth_m >= kDeepBlendRatio * band_depths_[1]) {
    w.weight = {1.0, 0.0};
    return w;
  }
  if (depth_m <= band_depths_[last]) {
    w.band = {last, last};
    w.weight = {depth_m / band_depths_[last], 0.0};
    return w;
  }
  for (int b = 0; b < last; ++b) {
    const double upper = b == 0 ? kDeepBlendRatio * band_depths_[1] : band_depths_[b];
    const double lower = band_depths_[b + 1];
    if (depth_m > lower) {
      const double f = std::log(depth_m / lower) / std::log(upper / lower);
      w.band = {b, b + 1};
      w.weight = {f, 1.0 - f};
      return w;
    }
  }
  return w;
}

void OceanSurface::update(double t) { update(t, std::span<std::vector<float>>{}); }

void OceanSurface::update(double t, std::span<std::vector<float>> coverage) {
  LITTORAL_CHECK(coverage.empty() || coverage.size() == specs_.size(),
                 "a foam plane per deep-water cascade");
  const std::size_t texels =
      static_cast<std::size_t>(config_.n) * static_cast<std::size_t>(config_.n);
  // One round of threads: each deep-water cascade brings its foam lattice along (and its
  // coverage when asked; deep water's cascades come first, so their longer work starts first).
  parallel_for(cascades_.size(), [&](std::size_t c) {
    cascades_[c]->evaluate(t);
    if (c >= specs_.size()) return;
    if (config_.foam) {
      foam_lattice_[c] = foam_history_[c]->advance(*cascades_[c], t);
      if (!coverage.empty()) foam_history_[c]->coverage(*cascades_[c], t, coverage[c]);
    } else if (!coverage.empty()) {
      coverage[c].assign(texels, 0.0f);
    }
  });
  time_ = t;
  band_time_.assign(band_depths_.size(), t);
  complete_ = true;
}

void OceanSurface::update(double t, std::span<const int> bands) {
  std::vector<std::size_t> chosen;
  for (std::size_t b = 0; b < band_depths_.size(); ++b) {
    if (b != 0 && std::find(bands.begin(), bands.end(), static_cast<int>(b)) == bands.end()) continue;
    for (std::size_t c = 0; c < specs_.size(); ++c) chosen.push_back(b * specs_.size() + c);
  }
  parallel_for(chosen.size(), [&](std::size_t i) { cascades_[chosen[i]]->evaluate(t); });
  time_ = t;
  complete_ = false;
  for (std::size_t i = 0; i < chosen.size(); i += specs_.size()) band_time_[chosen[i] / specs_.size()] = t;
}

FoamHistory::Lattice OceanSurface::foam_lattice(int index) const {
  LITTORAL_CHECK(config_.foam, "foam enabled");
  return foam_lattice_.at(index);
}

std::vector<float> OceanSurface::foam(int index) {
  std::vector<float> coverage;
  foam(index, coverage);
  return coverage;
}

void OceanSurface::foam(int index, std::vector<float>& out) {
  LITTORAL_CHECK(config_.foam, "foam enabled");
  foam_history_.at(index)->coverage(*cascades_[index], time_, out);
}

std::size_t OceanSurface::field_bytes() const {
  std::size_t bytes = 0;
  for (const auto& c : cascades_) {
    bytes += static_cast<std::size_t>(c->field_count()) * c->spec().n * c->spec().n * sizeof(float);
  }
  return bytes;
}

int OceanSurface::transforms_per_update() const {
  int count = 0;
  for (const auto& c : cascades_) count += c->field_count();
  return count;
}

namespace {

// The fields Newton's inversion needs (the displacement and its derivatives), and the others.
constexpr std::array kInversionFields{Field::kDispX, Field::kDispY, Field::kDxx, Field::kDyy, Field::kDxy};
constexpr std::array kSurfaceFields{Field::kHeight, Field::kSlopeX, Field::kSlopeY,
                                    Field::kVelX,   Field::kVelY,   Field::kVelZ};

// `fields` at an undisplaced point, summed over cascades and blended over bands, added to `out`
// (velocities only when the cascades have them).
void add_fields(const OceanSurface& surface, const BandWeights& w, double x, double y,
                std::span<const Field> fields, PointFields& out) {
  const bool velocities = surface.config().velocities;
  for (int k = 0; k < 2; ++k) {
    if (w.weight[k] == 0.0) continue;
    for (int c = 0; c < static_cast<int>(surface.specs().size()); ++c) {
      const WaveCascade& cascade = surface.cascade(w.band[k], c);
      const Tap t = tap(cascade.spec(), x, y);
      for (const Field f : fields) {
        if (static_cast<int>(f) >= kRenderFieldCount && !velocities) continue;
        out.v[static_cast<std::size_t>(f)] += w.weight[k] * lerp_field(cascade.field(f), t);
      }
    }
  }
}

PointFields inversion_fields_at(const OceanSurface& surface, const BandWeights& w, double x, double y) {
  PointFields out;
  add_fields(surface, w, x, y, kInversionFields, out);
  return out;
}

double field(const PointFields& p, Field f) { return p.v[static_cast<int>(f)]; }

}  // namespace

SurfaceSample OceanSurface::sample(const WaterPoint& point) const {
  SurfaceSample s;
  const BandWeights w = band_weights(point.depth_m);
  for (int k = 0; k < 2; ++k) {
    LITTORAL_CHECK(w.weight[k] == 0.0 || band_time_[static_cast<std::size_t>(w.band[k])] == time_,
                   "the depth band sampled was evaluated at the surface's time");
    LITTORAL_CHECK(w.weight[k] == 0.0 || cascade(w.band[k], 0).has(Field::kDxx),
                   "the depth band sampled has its derivatives (OceanConfig::band_derivatives)");
  }
  double px = point.x_m, py = point.y_m;
  PointFields f = inversion_fields_at(*this, w, px, py);
  for (; s.iterations < kNewtonIterations; ++s.iterations) {
    const double rx = px + field(f, Field::kDispX) - point.x_m;
    const double ry = py + field(f, Field::kDispY) - point.y_m;
    if (rx * rx + ry * ry < kNewtonTolerance_m * kNewtonTolerance_m) break;
    const double a = 1.0 + field(f, Field::kDxx), d = 1.0 + field(f, Field::kDyy);
    const double b = field(f, Field::kDxy), det = a * d - b * b;
    if (det > 0.05) {  // Newton on the choppy map; near a fold, a damped fixed-point step
      px -= (d * rx - b * ry) / det;
      py -= (a * ry - b * rx) / det;
    } else {
      px -= 0.5 * rx;
      py -= 0.5 * ry;
    }
    f = inversion_fields_at(*this, w, px, py);
  }
  add_fields(*this, w, px, py, kSurfaceFields, f);  // the rest, once, where the inversion ended
  s.undisplaced = {px, py};
  s.height_m = field(f, Field::kHeight);
  const double a = 1.0 + field(f, Field::kDxx), d = 1.0 + field(f, Field::kDyy);
  const double b = field(f, Field::kDxy);
  const double sx = field(f, Field::kSlopeX), sy = field(f, Field::kSlopeY);
  s.jacobian = a * d - b * b;
  // Normal of the displaced surface: (d/dpx) x (d/dpy) of (p + D(p), eta(p)), upwards.
  double nx = b * sy - sx * d, ny = sx * b - a * sy, nz = s.jacobian;
  const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
  const double sign = nz < 0.0 ? -1.0 : 1.0;
  if (len > 0.0) s.normal = {sign * nx / len, sign * ny / len, sign * nz / len};
  if (config_.velocities) {
    s.velocity_mps = {field(f, Field::kVelX), field(f, Field::kVelY), field(f, Field::kVelZ)};
  }
  return s;
}

void OceanSurface::sample(std::span<const WaterPoint> points, std::span<SurfaceSample> out) const {
  LITTORAL_CHECK(points.size() == out.size(), "one sample per point");
  parallel_for(points.size(), [&](std::size_t i) { out[i] = sample(points[i]); });
}

}  // namespace littoral::ocean
