#include "render/terrain_pass.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace littoral::render {

void begin_terrain_pass(FrameTargets& targets, const SkyPass* sky, const gl::Program& program,
                        const SensorView& view, const Lighting& lighting) {
  targets.ensure_size(view.intrinsics.width_px, view.intrinsics.height_px);
  targets.bind_and_clear();
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glDisable(GL_CULL_FACE);
  if (sky) sky->draw(targets.framebuffer(), view.intrinsics, view.pose, lighting);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);  // reversed Z: nearer is larger
  use_view_program(program.name(), view, lighting);
}

void use_view_program(GLuint program, const SensorView& view, const Lighting& lighting) {
  glUseProgram(program);
  const auto location = [&](const char* name) { return glGetUniformLocation(program, name); };
  const glm::mat4 view_projection(
      geo::camera_relative_view_projection(view.intrinsics, view.pose, view.near_m));
  glUniformMatrix4fv(location("view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform1f(location("max_range_m"), static_cast<float>(view.max_range_m));
  const glm::vec3 sun(lighting.sun_direction_enu);
  glUniform3fv(location("sun_direction_enu"), 1, glm::value_ptr(sun));
  glUniform3fv(location("horizon_radiance"), 1, glm::value_ptr(lighting.horizon_radiance));
  glUniform3fv(location("zenith_radiance"), 1, glm::value_ptr(lighting.zenith_radiance));
  glUniform1f(location("visibility_m"), static_cast<float>(lighting.visibility_m));
  bind_sky_map(program, lighting);
}

void bind_sky_map(GLuint program, const Lighting& lighting) {
  glUniform1i(glGetUniformLocation(program, "use_sky_map"), lighting.sky_map != 0);
  if (lighting.sky_map != 0) glBindTextureUnit(kSkyMapUnit, lighting.sky_map);
}

output::FrameImages end_terrain_pass(FrameTargets& targets, bool with_visual, bool with_surface,
                                     std::chrono::steady_clock::time_point draw_start,
                                     FrameTimings& timings) {
  glFinish();
  timings.draw_ms = milliseconds_since(draw_start);
  const auto start = std::chrono::steady_clock::now();
  output::FrameImages images = targets.read_back(with_visual, with_surface);
  timings.read_back_ms = milliseconds_since(start);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return images;
}

}  // namespace littoral::render
