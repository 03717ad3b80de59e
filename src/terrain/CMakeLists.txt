littoral_module(terrain
  SOURCES dem_grid.cpp dem_reader.cpp geoid.cpp terrain_mesh.cpp detail/gdal_support.cpp detail/raster_source.cpp
  DEPENDS littoral::core littoral::geo GDAL::GDAL Threads::Threads)
