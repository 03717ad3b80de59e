# Georeferenced products of the frames (no GL): the ladar's point clouds (LAS 1.4, PLY) in the
# CRS a scene names, and a frame's range as a height raster (COG).
littoral_module(points
  SOURCES points_config.cpp gps_time.cpp point_crs.cpp fitted_map.cpp classification.cpp ladar_points.cpp
          las_file.cpp ply_file.cpp frame_points.cpp height_raster.cpp
  DEPENDS littoral::core littoral::geo littoral::lcc littoral::ladar littoral::output
  PRIVATE_DEPENDS GDAL::GDAL nlohmann_json::nlohmann_json)
