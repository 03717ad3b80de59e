# Ocean maths (no GL): dispersion and wave spectra. The FFT fields, cascades, foam and the
# physics query come with the ocean issue.
littoral_module(ocean
  SOURCES dispersion.cpp spectrum.cpp
  DEPENDS littoral::core)
