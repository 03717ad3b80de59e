littoral_module(geo
  SOURCES scene_frame.cpp frame_lattice.cpp sensor_pose.cpp trajectory.cpp camera_model.cpp lens_distortion.cpp
  DEPENDS littoral::core glm::glm littoral_geographiclib)
