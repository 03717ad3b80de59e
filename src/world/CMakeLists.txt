# The world (no GL): the terrain, the still water, the one ocean, the fleet, the sensors' poses
# and the ground truth at a time, and the sidecar a frame records of it.
littoral_module(world
  SOURCES still_water.cpp world.cpp sidecar.cpp
  DEPENDS littoral::core littoral::geo littoral::terrain littoral::package littoral::clipmap
          littoral::ocean littoral::ladar littoral::vessel littoral::output littoral::points littoral::scene
          nlohmann_json::nlohmann_json)
