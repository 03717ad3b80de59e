littoral_module(geo
  SOURCES scene_frame.cpp sensor_pose.cpp trajectory.cpp
  DEPENDS littoral::core glm::glm littoral_geographiclib)
