// The sea surface: physics query against the rendered (displaced) surface, depth bands, foam,
// determinism and the extreme cases.

#include "ocean/ocean_surface.hpp"

#include "core/check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace littoral::ocean {
namespace {

OceanConfig small_config() {
  OceanConfig config;
  config.n = 64;
  config.cascades = 2;
  config.seed = 9;
  return config;
}

double field_at_node(const WaveCascade& c, Field f, int i, int j) {
  return c.field(f)[static_cast<std::size_t>(j) * c.spec().n + i];
}

bool all_finite(const WaveCascade& c) {
  for (int f = 0; f < kFieldCount; ++f) {
    if (!c.has(static_cast<Field>(f))) continue;
    const float* v = c.field(static_cast<Field>(f));
    for (int s = 0; s < c.spec().n * c.spec().n; ++s) {
      if (!std::isfinite(v[s])) return false;
    }
  }
  return true;
}

// The renderer moves the grid point p to p + D(p) at height eta(p), D and eta sampled bilinearly
// (so exactly at the nodes of the largest cascade's grid, here a clipmap-like grid of 1.37 m).
TEST(OceanSurfaceTest, QueryFindsTheRenderedSurface) {
  OceanConfig config = small_config();
  config.choppiness = 0.9;
  OceanSurface surface(config);
  surface.update(12.5);
  // Displace vertices with the fields directly, then query at the displaced position.
  int checked = 0;
  for (int j = 0; j < 12; ++j) {
    for (int i = 0; i < 12; ++i) {
      const double px = i * 1.37 - 5.0, py = j * 1.37 + 1e5;
      double dx = 0.0, dy = 0.0, eta = 0.0;
      // Sum the cascades' bilinear samples as the vertex shader does.
      for (int c = 0; c < config.cascades; ++c) {
        const WaveCascade& cascade = surface.cascade(0, c);
        const CascadeSpec& s = cascade.spec();
        const double u = px * s.n / s.patch_m, v = py * s.n / s.patch_m;
        const double fu = u - std::floor(u), fv = v - std::floor(v);
        const int i0 = static_cast<int>(std::floor(u)) % s.n, j0 = static_cast<int>(std::floor(v)) % s.n;
        const int iu = (i0 + s.n) % s.n, jv = (j0 + s.n) % s.n;
        auto bilinear = [&](Field f) {
          const double a = field_at_node(cascade, f, iu, jv), b = field_at_node(cascade, f, (iu + 1) % s.n, jv);
          const double c2 = field_at_node(cascade, f, iu, (jv + 1) % s.n);
          const double d = field_at_node(cascade, f, (iu + 1) % s.n, (jv + 1) % s.n);
          return (1 - fv) * ((1 - fu) * a + fu * b) + fv * ((1 - fu) * c2 + fu * d);
        };
        dx += bilinear(Field::kDispX);
        dy += bilinear(Field::kDispY);
        eta += bilinear(Field::kHeight);
      }
      const SurfaceSample s = surface.sample({px + dx, py + dy, kDeep});
      if (s.jacobian < 0.2) continue;  // near a fold the inverse is not unique
      EXPECT_NEAR(s.height_m, eta, 1e-4) << i << "," << j;
      EXPECT_NEAR(s.undisplaced[0], px, 1e-4);
      EXPECT_NEAR(s.undisplaced[1], py, 1e-4);
      ++checked;
    }
  }
  EXPECT_GT(checked, 130);
}

TEST(OceanSurfaceTest, NormalIsThatOfTheQueriedHeights) {
  // Waves longer than ~40 m on 2.3 m cells, so that bilinear heights have the spectral slopes.
  OceanConfig config = small_config();
  config.n = 256;
  config.cascades = 1;
  config.first_patch_m = 600.0;
  config.sea.model = SpectrumModel::kPhillips;
  config.sea.phillips_suppression_m = 10.0;
  config.choppiness = 0.8;
  OceanSurface surface(config);
  surface.update(3.0);
  const double e = 0.01;
  for (double x : {0.0, 17.3, -250.9}) {
    const double y = 44.4;
    const SurfaceSample s = surface.sample({x, y, kDeep});
    const double hx = (surface.sample({x + e, y, kDeep}).height_m - surface.sample({x - e, y, kDeep}).height_m) / (2 * e);
    const double hy = (surface.sample({x, y + e, kDeep}).height_m - surface.sample({x, y - e, kDeep}).height_m) / (2 * e);
    const double len = std::sqrt(hx * hx + hy * hy + 1.0);
    // Bilinear heights are only piecewise smooth: their slopes agree to a few parts in 1000.
    EXPECT_NEAR(s.normal[0], -hx / len, 0.004) << x;
    EXPECT_NEAR(s.normal[1], -hy / len, 0.004) << x;
    EXPECT_NEAR(s.normal[2], 1.0 / len, 0.001) << x;
  }
}

TEST(OceanSurfaceTest, BatchedQueryEqualsSingleQueries) {
  OceanSurface surface(small_config());
  surface.update(1.0);
  std::vector<WaterPoint> points;
  for (int i = 0; i < 257; ++i) points.push_back({i * 3.1, -i * 0.7, i % 3 == 0 ? 4.0 : kDeep});
  std::vector<SurfaceSample> out(points.size());
  surface.sample(points, out);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(out[i].height_m, surface.sample(points[i]).height_m);
  }
}

TEST(OceanSurfaceTest, DepthBandsBlendAndFadeToTheShore) {
  OceanConfig config = small_config();
  config.sea.wind_speed_mps = 15.0;
  config.depth_bands_m = {2.0, 20.0, 6.0};
  OceanSurface surface(config);
  ASSERT_EQ(surface.bands().size(), 4u);
  EXPECT_EQ(surface.bands()[1], 20.0);
  EXPECT_EQ(surface.bands()[3], 2.0);
  for (double d : {1000.0, 40.0, 30.0, 20.0, 10.0, 6.0, 3.0, 2.0}) {
    const BandWeights w = surface.band_weights(d);
    EXPECT_NEAR(w.weight[0] + w.weight[1], 1.0, 1e-12) << d;
  }
  EXPECT_NEAR(surface.band_weights(1.0).weight[0], 0.5, 1e-12);
  EXPECT_EQ(surface.band_weights(0.0).weight[0], 0.0);
  EXPECT_EQ(surface.band_weights(-3.0).weight[0], 0.0);
  // Breaking cap: Hs <= 0.55 h in each band; deep water keeps the full sea (3.1 m at 15 m/s
  // and 100 km fetch).
  EXPECT_GT(surface.band_significant_height(0), 2.5);
  EXPECT_LE(surface.band_significant_height(3), 0.55 * 2.0 + 1e-12);
  surface.update(2.0);
  EXPECT_EQ(surface.sample({10.0, 10.0, 0.0}).height_m, 0.0);  // the shoreline is still
}

// Evaluating some bands only (the fleet's): they sample exactly as after a full update; a band
// left out cannot be sampled at the new time.
TEST(OceanSurfaceTest, SomeBandsOnlySampleAsAFullUpdateAndTheRestAreRefused) {
  OceanConfig config = small_config();
  config.sea.wind_speed_mps = 12.0;
  config.foam = false;
  config.depth_bands_m = {20.0, 6.0, 2.0};
  OceanSurface full(config), some(config);
  full.update(4.0);
  const std::vector<int> bands{2};  // 6 m; deep water always
  some.update(4.0, bands);
  for (const double depth : {kDeep, 10.0, 6.0}) {  // deep, then between 20 and 6 m, then 6 m
    const WaterPoint p{13.0, -7.0, depth};
    if (some.band_weights(depth).weight[0] > 0.0 && some.band_weights(depth).band[0] == 1) {
      EXPECT_THROW(some.sample(p), ContractError) << depth;  // the 20 m band was left out
      continue;
    }
    EXPECT_EQ(some.sample(p).height_m, full.sample(p).height_m) << depth;
  }
  EXPECT_THROW(some.sample({13.0, -7.0, 4.0}), ContractError);  // blends 6 m with 2 m
  EXPECT_THROW(some.sample({13.0, -7.0, 1.0}), ContractError);  // the 2 m band fading out
  some.update(5.0);  // a full update makes every band current again
  EXPECT_NO_THROW(some.sample({13.0, -7.0, 1.0}));
}

// A sea only drawn (no boats query it) leaves out the depth bands' derivatives: the fields drawn
// are the same bytes, deep water keeps its derivatives (its whitecaps), the transforms fall from
// 8 to 5 a band cascade, and the query over a band is refused rather than read unset fields.
TEST(OceanSurfaceTest, ASeaOnlyDrawnLeavesOutTheBandsDerivatives) {
  OceanConfig config = small_config();
  config.velocities = false;
  config.depth_bands_m = {20.0, 6.0, 2.0};
  OceanSurface queried(config);
  config.band_derivatives = false;
  OceanSurface drawn(config);
  EXPECT_EQ(queried.transforms_per_update(), 4 * 2 * 8);
  EXPECT_EQ(drawn.transforms_per_update(), 2 * 8 + 3 * 2 * 5);
  queried.update(7.0);
  drawn.update(7.0);
  const std::size_t bytes = 64 * 64 * sizeof(float);
  for (int b = 0; b < 4; ++b) {
    for (int c = 0; c < 2; ++c) {
      for (const Field f :
           {Field::kHeight, Field::kDispX, Field::kDispY, Field::kSlopeX, Field::kSlopeY}) {
        EXPECT_EQ(std::memcmp(queried.cascade(b, c).field(f), drawn.cascade(b, c).field(f), bytes),
                  0)
            << "band " << b << ", cascade " << c << ", field " << static_cast<int>(f);
      }
      EXPECT_EQ(drawn.cascade(b, c).has(Field::kDxx), b == 0);
    }
  }
  EXPECT_EQ(std::memcmp(queried.foam(0).data(), drawn.foam(0).data(), bytes), 0);
  EXPECT_EQ(drawn.sample({13.0, -7.0, kDeep}).height_m,
            queried.sample({13.0, -7.0, kDeep}).height_m);
  EXPECT_THROW(drawn.sample({13.0, -7.0, 10.0}), ContractError);
  EXPECT_THROW(drawn.cascade(1, 0).field(Field::kDxy), ContractError);
}

TEST(OceanSurfaceTest, SameSeedSameBytesWhateverTheFrameOrder) {
  OceanConfig config = small_config();
  config.choppiness = 1.5;
  OceanSurface a(config), b(config);
  for (double t = 0.0; t < 3.0; t += 1.0 / 30.0) a.update(t);
  a.update(3.0);
  b.update(3.0);
  const std::size_t bytes = 64 * 64 * sizeof(float);
  for (int c = 0; c < 2; ++c) {
    EXPECT_EQ(std::memcmp(a.cascade(0, c).field(Field::kHeight), b.cascade(0, c).field(Field::kHeight), bytes), 0);
    EXPECT_EQ(std::memcmp(a.foam(c).data(), b.foam(c).data(), bytes), 0) << "foam, cascade " << c;
  }
}

// The foam the update brings along on its threads is foam()'s, byte for byte, frame after
// frame (each cascade's history advanced once a frame either way); with foam off, zero planes.
TEST(OceanSurfaceTest, FoamBesideTheUpdateIsTheFoamAskedAfterIt) {
  OceanConfig config = small_config();
  config.sea.wind_speed_mps = 20.0;
  config.choppiness = 4.0;
  OceanSurface alongside(config), after(config);
  std::vector<std::vector<float>> planes(2);
  const std::size_t bytes = 64 * 64 * sizeof(float);
  for (double t = 0.0; t <= 7.0; t += 0.5) {
    alongside.update(t, planes);
    after.update(t);
    for (int c = 0; c < 2; ++c) {
      ASSERT_EQ(planes[c].size(), 64u * 64u);
      EXPECT_EQ(std::memcmp(planes[c].data(), after.foam(c).data(), bytes), 0)
          << "t " << t << ", cascade " << c;
    }
  }
  float most = 0.0f;
  for (const std::vector<float>& plane : planes)
    most = std::max(most, *std::max_element(plane.begin(), plane.end()));
  EXPECT_GT(most, 0.0f) << "no foam to compare";
  config.foam = false;
  OceanSurface calm(config);
  calm.update(7.0, planes);
  for (const std::vector<float>& plane : planes) {
    EXPECT_EQ(plane, std::vector<float>(64 * 64, 0.0f));
  }
  std::vector<std::vector<float>> one(1);
  EXPECT_THROW(calm.update(7.5, one), ContractError);
}

TEST(OceanSurfaceTest, FoamAppearsPastTheFoldingLimitAndNothingIsNaN) {
  for (double lambda : {0.0, 1.0, 4.0, 8.0}) {
    OceanConfig config = small_config();
    config.sea.wind_speed_mps = 20.0;
    config.choppiness = lambda;
    OceanSurface surface(config);
    surface.update(7.0);
    float foam_max = 0.0f, j_min = 1.0f;
    for (int c = 0; c < 2; ++c) {
      ASSERT_TRUE(all_finite(surface.cascade(0, c)));
      for (float f : surface.foam(c)) {
        ASSERT_TRUE(std::isfinite(f) && f >= 0.0f && f <= 1.0f);
        foam_max = std::max(foam_max, f);
      }
      const WaveCascade& w = surface.cascade(0, c);
      for (int s = 0; s < 64 * 64; ++s) {
        const float jac = (1 + w.field(Field::kDxx)[s]) * (1 + w.field(Field::kDyy)[s]) -
                          w.field(Field::kDxy)[s] * w.field(Field::kDxy)[s];
        j_min = std::min(j_min, jac);
      }
    }
    const SurfaceSample s = surface.sample({3.0, 4.0, kDeep});
    EXPECT_TRUE(std::isfinite(s.height_m) && std::isfinite(s.normal[2]));
    if (lambda == 0.0) {
      EXPECT_EQ(foam_max, 0.0f);
    }
    if (lambda >= 4.0) {
      EXPECT_LT(j_min, 0.0f) << "folded at lambda " << lambda;
      EXPECT_GT(foam_max, 0.3f) << "lambda " << lambda;
    }
  }
}

TEST(OceanSurfaceTest, ExtremeSeasStayFinite) {
  struct Case {
    double wind, depth, t;
  };
  for (const Case& c : {Case{0.0, 50.0, 0.0}, Case{40.0, 0.5, 1e7}, Case{12.0, 0.5, 1e7}}) {
    OceanConfig config = small_config();
    config.sea.wind_speed_mps = c.wind;
    config.depth_bands_m = {c.depth};
    OceanSurface surface(config);
    surface.update(c.t);
    for (int b = 0; b < 2; ++b) {
      for (int k = 0; k < 2; ++k) ASSERT_TRUE(all_finite(surface.cascade(b, k))) << c.wind;
    }
    const SurfaceSample s = surface.sample({1.0, 2.0, c.depth});
    EXPECT_TRUE(std::isfinite(s.height_m));
    EXPECT_LE(std::abs(s.height_m), 0.55 * c.depth + 1e-9) << "wind " << c.wind;
    if (c.wind == 0.0) {
      EXPECT_EQ(s.height_m, 0.0);
      EXPECT_EQ(s.normal[2], 1.0);
    }
  }
}

TEST(OceanSurfaceTest, SmoothAfterTenMillionSeconds) {
  OceanSurface surface(small_config());
  auto step = [&](double t) {
    surface.update(t);
    const double h0 = surface.sample({5.0, 5.0, kDeep}).height_m;
    surface.update(t + 1.0 / 30.0);
    return std::abs(surface.sample({5.0, 5.0, kDeep}).height_m - h0);
  };
  double early = 0.0, late = 0.0;
  for (int i = 0; i < 30; ++i) early = std::max(early, step(i * 0.41));
  for (int i = 0; i < 30; ++i) late = std::max(late, step(1e7 + i * 0.41));
  EXPECT_GT(late, 0.2 * early);
  EXPECT_LT(late, 5.0 * early);
}

}  // namespace
}  // namespace littoral::ocean
