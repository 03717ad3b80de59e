# The frame (GL): the passes a plan asks for — sky, land (the clipmap's on the level set, or the
# reference mesh), water, boats — drawn into the frame's targets, and the frame renderer that
# draws them from the world.
littoral_module(render
  SOURCES view.cpp view_uniforms.cpp frame_targets.cpp pass.cpp sky_pass.cpp sky_map_texture.cpp
          clipmap_draw.cpp clipmap_land_pass.cpp land_cover_splat.cpp reference_land_pass.cpp
          water_pass.cpp boat_pass.cpp puff_pass.cpp frame_renderer.cpp clipmap_renderer.cpp reference_renderer.cpp
  DEPENDS littoral::core littoral::geo littoral::terrain littoral::output littoral::gl
          littoral::clipmap littoral::lcc littoral::ladar littoral::ocean littoral::radiometry
          littoral::vessel littoral::scene littoral::world)
