#pragma once
// The boats in every pass (issue 8, item 4): each boat's hull from vessel/fleet.hpp at the
// frame's time, made camera-relative in double (scene frame -> ENU, exact) and drawn as facets
// into the frame's targets after the terrain and the sea, with the vessel_hull material class
// in the G-buffer (shaders/boat.vert, boat.frag). Needs a current OpenGL 4.5 context.

#include "geo/scene_frame.hpp"
#include "gl/objects.hpp"
#include "render/reference_renderer.hpp"
#include "vessel/fleet.hpp"

#include <glm/vec3.hpp>

#include <vector>

namespace littoral::render {

class BoatPass {
 public:
  // `fleet` and `frame` must outlive the pass.
  BoatPass(const vessel::Fleet& fleet, const geo::SceneFrame& frame, bool with_visual);

  // Draws the fleet as it is now into the bound targets (reversed-Z depth, after the terrain).
  void draw(const SensorView& view, const Lighting& lighting);
  std::size_t last_triangles() const { return triangles_; }

 private:
  struct Vertex {
    glm::vec3 position_rel;
    glm::vec3 normal;
  };
  void build_vertices(const glm::dvec3& camera_enu);

  const vessel::Fleet* fleet_;
  const geo::SceneFrame* frame_;
  gl::Program program_;
  gl::VertexArray vertex_array_;
  gl::Buffer buffer_;
  std::size_t capacity_ = 0;
  std::vector<Vertex> vertices_;
  std::size_t triangles_ = 0;
};

}  // namespace littoral::render
