#pragma once
// The sky behind the terrain in the visual image: one full-screen triangle shaded from the
// horizon to the zenith colour by view direction. Shared by the reference and clipmap renderers.

#include "geo/sensor_pose.hpp"
#include "gl/objects.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace littoral::render {

struct Lighting;  // render/view.hpp

class SkyPass {
 public:
  SkyPass();
  // Draws into attachment 0 of `framebuffer` only, without depth; restores both draw buffers.
  void draw(GLuint framebuffer, const geo::PinholeIntrinsics& intrinsics,
            const geo::SensorPose& pose, const Lighting& lighting) const;

 private:
  gl::Program program_;
  gl::VertexArray empty_vertex_array_;
};

}  // namespace littoral::render
