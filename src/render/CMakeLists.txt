littoral_module(render
  SOURCES clipmap_draw.cpp frame_targets.cpp reference_renderer.cpp scene_renderer.cpp sky_pass.cpp
          terrain_pass.cpp clipmap_renderer.cpp water_pass.cpp boat_pass.cpp land_cover_splat.cpp
          sky_map_texture.cpp view.cpp view_uniforms.cpp
  DEPENDS littoral::core littoral::geo littoral::terrain littoral::output littoral::gl
          littoral::clipmap littoral::lcc littoral::ladar littoral::ocean littoral::radiometry littoral::vessel)
