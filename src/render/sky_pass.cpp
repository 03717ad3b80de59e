#include "render/sky_pass.hpp"

#include "gl/shader_program.hpp"
#include "render/frame_targets.hpp"
#include "render/reference_renderer.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <array>

namespace littoral::render {

SkyPass::SkyPass() {
  const std::array<gl::ShaderStage, 2> stages{gl::ShaderStage{GL_VERTEX_SHADER, "sky.vert"},
                                              gl::ShaderStage{GL_FRAGMENT_SHADER, "sky.frag"}};
  program_ = gl::build_program(stages);
  empty_vertex_array_ = gl::VertexArray::create();
}

void SkyPass::draw(GLuint framebuffer, const glm::dmat4& view_projection,
                   const geo::SensorPose& pose, const Lighting& lighting) const {
  const GLenum visual_only[] = {GL_COLOR_ATTACHMENT0, GL_NONE, GL_NONE};
  glNamedFramebufferDrawBuffers(framebuffer, 3, visual_only);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(program_.name());
  const auto location = [&](const char* name) {
    return glGetUniformLocation(program_.name(), name);
  };
  const glm::mat3 camera_to_enu(pose.camera_to_enu);
  glUniformMatrix3fv(location("camera_to_enu"), 1, GL_FALSE, glm::value_ptr(camera_to_enu));
  glUniform2f(location("inverse_projection_scale"),
              static_cast<float>(1.0 / view_projection[0][0]),
              static_cast<float>(1.0 / view_projection[1][1]));
  glUniform3fv(location("horizon_radiance"), 1, glm::value_ptr(lighting.horizon_radiance));
  glUniform3fv(location("zenith_radiance"), 1, glm::value_ptr(lighting.zenith_radiance));
  glBindVertexArray(empty_vertex_array_.name());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  FrameTargets::draw_to_all(framebuffer);
}

}  // namespace littoral::render
