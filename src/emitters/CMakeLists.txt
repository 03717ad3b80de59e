# Emitters (no GL): billboard puffs of spray and plumes, launched on the world's fixed step and
# flown in closed form in the wind (drag, gravity, buoyancy), growing, thinning and cooling.
littoral_module(emitters
  SOURCES flight.cpp particle_cloud.cpp
  DEPENDS littoral::core glm::glm)
