# The scene layer: the scene file read and validated into the modules' parameter structs, the
# plan of what a scene needs, and the few mappings from the scene onto a module's own config.
littoral_module(scene
  SOURCES scene_reader.cpp ladar_reader.cpp ocean_reader.cpp boat_reader.cpp emitter_reader.cpp detail/toml_reader.cpp
          plan.cpp terrain_cache.cpp scene_ocean.cpp sensors.cpp
  DEPENDS littoral::core littoral::geo littoral::terrain littoral::clipmap littoral::ocean
          littoral::ladar littoral::lcc littoral::vessel littoral::output littoral::points littoral::package
          nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
