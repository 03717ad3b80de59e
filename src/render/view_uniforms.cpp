#include "render/view_uniforms.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace littoral::render {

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

}  // namespace littoral::render
