#pragma once
// The boats in every image: each boat's hull from the world's fleet (vessel/fleet.hpp) at the
// frame's time, made camera-relative in double (scene frame -> ENU, exact) and drawn as facets
// into the frame's targets after the land and the sea. Each vertex carries its part's
// material (vessel/appearance.hpp: code, albedo, Blinn-Phong, temperature at the sun's
// elevation) and its body-frame position, from which the fragment shader adds the boat's hot
// spots; the G-buffer gets the part's code and the fragment's temperature (shaders/boat.vert,
// boat.frag). Needs a current OpenGL 4.5 context.

#include "geo/scene_frame.hpp"
#include "gl/objects.hpp"
#include "render/pass.hpp"
#include "vessel/appearance.hpp"
#include "vessel/fleet.hpp"

#include <glm/vec3.hpp>

#include <vector>

namespace littoral::render {

class BoatPass final : public Pass {
 public:
  // `fleet`, `appearance` (its boats') and `frame` must outlive the pass.
  BoatPass(const vessel::Fleet& fleet, const vessel::FleetAppearance& appearance,
           const geo::SceneFrame& frame, bool with_visual);

  PassKind kind() const override { return PassKind::kBoats; }
  // Draws the fleet as it is now into the bound targets (reversed-Z depth, after the terrain).
  void draw(const SensorView& view, const Lighting& lighting) override;
  std::size_t triangles() const override { return triangles_; }

 private:
  struct Vertex {
    glm::vec3 position_rel;
    glm::vec3 normal;
    glm::vec3 position_body;
    glm::vec3 albedo;
    glm::vec4 material;  // code, part temperature (K), specular, shininess
    float boat = 0.0f;
  };
  void build_vertices(const glm::dvec3& camera_enu, double sun_elevation_deg);
  void set_hot_spots();

  const vessel::Fleet* fleet_;
  const vessel::FleetAppearance* appearance_;
  const geo::SceneFrame* frame_;
  gl::Program program_;
  gl::VertexArray vertex_array_;
  gl::StreamedVertexBuffer buffer_;
  std::vector<Vertex> vertices_;
  std::size_t triangles_ = 0;
};

}  // namespace littoral::render
