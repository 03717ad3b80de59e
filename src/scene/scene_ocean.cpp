#include "scene/scene_ocean.hpp"

namespace littoral {
namespace {

ocean::SpectrumModel model_of(OceanSpectrum spectrum) {
  switch (spectrum) {
    case OceanSpectrum::kPiersonMoskowitz: return ocean::SpectrumModel::kPiersonMoskowitz;
    case OceanSpectrum::kPhillips: return ocean::SpectrumModel::kPhillips;
    case OceanSpectrum::kTma: return ocean::SpectrumModel::kTma;
    case OceanSpectrum::kJonswap: break;
  }
  return ocean::SpectrumModel::kJonswap;
}

}  // namespace

ocean::OceanConfig ocean_config(const OceanSceneConfig& scene_ocean, std::uint64_t scene_seed,
                                bool queried) {
  ocean::OceanConfig config;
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
  config.velocities = queried;
  config.band_derivatives = queried;
  config.depth_bands_m = scene_ocean.depth_bands_m;
  config.breaking_ratio = scene_ocean.breaking_ratio;
  config.foam = scene_ocean.foam;
  // The ocean's own stream of the scene's seed (other subsystems draw from theirs).
  config.seed = scene_seed ^ 0x6f6365616e000000ULL;  // "ocean"
  return config;
}

}  // namespace littoral
