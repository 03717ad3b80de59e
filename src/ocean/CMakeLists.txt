# Ocean maths (no GL): dispersion, wave spectra, the sea state as a wavenumber spectrum, FFT
# cascades (FFTW, single precision), foam and the physics query of the sea surface.
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
littoral_module(ocean
  SOURCES dispersion.cpp spectrum.cpp sea_state.cpp cascade.cpp foam.cpp ocean_surface.cpp slopes.cpp
          field_texels.cpp drawn_relief.cpp
          detail/fft.cpp
  DEPENDS littoral::core
  PRIVATE_DEPENDS PkgConfig::FFTW3F Threads::Threads)
