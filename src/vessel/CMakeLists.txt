# Boats (no GL): hull meshes (parametric and OBJ) and their mass properties, hydrostatic and
# drag forces per facet on the water surface interface (calm, or the FFT ocean), the 6-DOF
# rigid body and its sub-stepped integration.
find_package(tinyobjloader CONFIG REQUIRED)
littoral_module(vessel
  SOURCES hull.cpp hull_forces.cpp obj_hull.cpp vessel.cpp fleet.cpp autopilot.cpp appearance.cpp
          gridded_water.cpp wake_sources.cpp fleet_puffs.cpp
  DEPENDS littoral::core littoral::geo littoral::ocean littoral::lcc littoral::wake littoral::emitters glm::glm
  PRIVATE_DEPENDS tinyobjloader::tinyobjloader_double)
