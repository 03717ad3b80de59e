# Clipmap maths (no GL): level layout and toroidal addressing.
littoral_module(clipmap
  SOURCES layout.cpp toroidal.cpp
  DEPENDS littoral::core)
