# Point clouds of the ladar's frames (LAS 1.4, PLY) in the CRS a scene names (no GL).
littoral_module(points
  SOURCES points_config.cpp gps_time.cpp point_crs.cpp classification.cpp ladar_points.cpp
          las_file.cpp ply_file.cpp frame_points.cpp
  DEPENDS littoral::core littoral::geo littoral::lcc littoral::ladar littoral::output
  PRIVATE_DEPENDS GDAL::GDAL nlohmann_json::nlohmann_json)
