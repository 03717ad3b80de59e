# Boats (no GL): hull meshes and their mass properties, hydrostatic and drag forces per facet on
# the water surface interface, the 6-DOF rigid body and its sub-stepped integration.
littoral_module(vessel
  SOURCES hull.cpp hull_forces.cpp vessel.cpp
  DEPENDS littoral::core littoral::ocean glm::glm)
