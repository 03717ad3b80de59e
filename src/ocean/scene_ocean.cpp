#include "ocean/scene_ocean.hpp"

namespace littoral::ocean {
namespace {

SpectrumModel model_of(OceanSpectrum spectrum) {
  switch (spectrum) {
    case OceanSpectrum::kPiersonMoskowitz: return SpectrumModel::kPiersonMoskowitz;
    case OceanSpectrum::kPhillips: return SpectrumModel::kPhillips;
    case OceanSpectrum::kTma: return SpectrumModel::kTma;
    case OceanSpectrum::kJonswap: break;
  }
  return SpectrumModel::kJonswap;
}

}  // namespace

OceanConfig ocean_config(const OceanSceneConfig& scene_ocean, std::uint64_t scene_seed,
                         bool velocities) {
  OceanConfig config;
  config.sea.model = model_of(scene_ocean.spectrum);
  config.sea.wind_speed_mps = scene_ocean.wind_speed_mps;
  config.sea.wind_from_deg = scene_ocean.wind_from_deg;
  config.sea.fetch_m = scene_ocean.fetch_km * 1000.0;
  config.sea.gamma = scene_ocean.gamma;
  config.sea.spreading_s = scene_ocean.spreading;
  config.sea.phillips_amplitude = scene_ocean.phillips_amplitude;
  config.n = scene_ocean.fft_size;
  config.cascades = scene_ocean.cascades;
  config.first_patch_m = scene_ocean.first_patch_m.value_or(0.0);
  config.choppiness = scene_ocean.choppiness;
  config.velocities = velocities;
  config.depth_bands_m = scene_ocean.depth_bands_m;
  config.breaking_ratio = scene_ocean.breaking_ratio;
  config.foam = scene_ocean.foam;
  // The ocean's own stream of the scene's seed (other subsystems draw from theirs).
  config.seed = scene_seed ^ 0x6f6365616e000000ULL;  // "ocean"
  return config;
}

double resolved_slope_variance(const OceanSurface& ocean) {
  double variance = 0.0;
  for (int c = 0; c < static_cast<int>(ocean.specs().size()); ++c) {
    for (const auto& [k, mode_variance] : ocean.cascade(0, c).mode_variances()) {
      variance += k * k * mode_variance;
    }
  }
  return variance;
}

double cox_munk_slope_variance(double wind_speed_mps) { return 0.003 + 5.12e-3 * wind_speed_mps; }

}  // namespace littoral::ocean
