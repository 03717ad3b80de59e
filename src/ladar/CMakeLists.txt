# The flash-ladar signal model (no GL): Gaussian beam, laser-band BRDF per material class,
# in-band atmosphere, the passive background (sun, sky, emission, path), noise, detection and returns, and the frame from a G-buffer.
littoral_module(ladar
  SOURCES beam.cpp laser_surface.cpp passive_background.cpp signal_model.cpp ladar_frame.cpp ladar_summary.cpp
  DEPENDS littoral::core littoral::geo littoral::lcc littoral::radiometry)
