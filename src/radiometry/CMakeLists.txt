# Radiometry shared by every pass (no GL): Planck band radiance, spectral bands, Fresnel
# reflectance of water, atmospheric transmission and path radiance, sky maps.
littoral_module(radiometry
  SOURCES planck.cpp band.cpp fresnel.cpp atmosphere.cpp sky_map.cpp
  DEPENDS littoral::core glm::glm)
