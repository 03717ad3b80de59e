#include "render/sky_pass.hpp"

#include "gl/shader_program.hpp"
#include "render/frame_targets.hpp"
#include "render/view.hpp"
#include "render/view_uniforms.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace littoral::render {

SkyPass::SkyPass(const FrameTargets& targets) : targets_(&targets) {
  const std::array<gl::ShaderStage, 2> stages{gl::ShaderStage{GL_VERTEX_SHADER, "sky.vert"},
                                              gl::ShaderStage{GL_FRAGMENT_SHADER, "sky.frag"}};
  program_ = gl::build_program(stages);
  empty_vertex_array_ = gl::VertexArray::create();
}

void SkyPass::draw(const SensorView& view, const Lighting& lighting) {
  const GLuint framebuffer = targets_->framebuffer();
  const geo::PinholeIntrinsics& intrinsics = view.intrinsics;
  const geo::SensorPose& pose = view.pose;
  const GLenum visual_only[] = {GL_COLOR_ATTACHMENT0, GL_NONE, GL_NONE, GL_NONE};
  glNamedFramebufferDrawBuffers(framebuffer, 4, visual_only);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(program_.name());
  const auto location = [&](const char* name) {
    return glGetUniformLocation(program_.name(), name);
  };
  const glm::mat3 camera_to_enu(pose.camera_to_enu);
  glUniformMatrix3fv(location("camera_to_enu"), 1, GL_FALSE, glm::value_ptr(camera_to_enu));
  // The projection's own scale (not the view-projection's diagonal, which the camera's rotation
  // mixes in: it flipped the sky for sensors looking south).
  const double half = std::numbers::pi / 360.0;
  glUniform2f(location("inverse_projection_scale"),
              static_cast<float>(std::tan(intrinsics.fov_x_deg * half)),
              static_cast<float>(std::tan(intrinsics.fov_y_deg() * half)));
  // The geometric horizon's dip for the sensor's height over a sphere of the earth's mean radius,
  // with the height counted from 110 m below the ellipsoid (below the geoid's lowest point, and the
  // earth's radii of curvature differ from the mean by under 0.5 %), so that no ray that reaches
  // the sea or the land at the limb falls on the "no data" colour.
  const double height = std::max(pose.geodetic.height_m + 110.0, 0.0);
  const double dip = std::acos(6.371e6 / (6.371e6 + height));
  glUniform1f(location("horizon_dip_sin"), static_cast<float>(std::sin(dip)));
  glUniform3fv(location("horizon_radiance"), 1, glm::value_ptr(lighting.horizon_radiance));
  bind_sky_map(program_.name(), lighting);
  glUniform3fv(location("zenith_radiance"), 1, glm::value_ptr(lighting.zenith_radiance));
  glBindVertexArray(empty_vertex_array_.name());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  FrameTargets::draw_to_all(framebuffer);
}

}  // namespace littoral::render
