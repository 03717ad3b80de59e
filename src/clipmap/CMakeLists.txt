# Clipmap maths and data (no GL): level layout, toroidal addressing, and the per-level vertex data
# streamed from a terrain package.
littoral_module(clipmap
  SOURCES layout.cpp toroidal.cpp level_store.cpp culling.cpp streamer.cpp normal_map.cpp sea_levels.cpp level_coverage.cpp level_set.cpp level_focus.cpp range_error.cpp
  DEPENDS littoral::core littoral::geo littoral::package littoral::terrain Threads::Threads)
