#pragma once
// The reference renderer: draws the full-resolution TerrainMesh from a pinhole sensor into an
// ideal range image and (optionally) a sun-lit visual image. Vertices are made camera-relative
// in double precision on the CPU for every pose, so a 20 km range keeps millimetre precision;
// depth is reversed-Z float32. It is brute force on purpose and stays the exact reference the
// clipmap renderer is measured against. Needs a current OpenGL 4.5 context.

#include "core/scene.hpp"
#include "geo/sensor_pose.hpp"
#include "gl/objects.hpp"
#include "output/frame_images.hpp"
#include "render/frame_targets.hpp"
#include "render/sky_pass.hpp"
#include "terrain/terrain_mesh.hpp"

#include <glm/vec3.hpp>

#include <memory>
#include <vector>

namespace littoral::render {

struct SensorView {
  geo::PinholeIntrinsics intrinsics;
  geo::SensorPose pose;
  double near_m = 1.0;
  double max_range_m = 1.0e5;
  bool read_surface = false;  // read the G-buffer's surface attachment back (the ladar pass)
  double time_s = 0.0;        // scene time of the frame (the sea's waves)
};

struct Lighting {
  glm::dvec3 sun_direction_enu{0.0, 0.0, 1.0};  // unit vector towards the sun
  glm::vec3 horizon_radiance{0.55f, 0.62f, 0.75f};
  glm::vec3 zenith_radiance{0.18f, 0.30f, 0.60f};
  double visibility_m = 80000.0;  // meteorological range of the haze (clear air)
  // A cubemap of the visual sky (radiometry/sky_map.hpp faces, RGB linear, not owned): the sky
  // behind the terrain and what water reflects; 0: the gradient from horizon to zenith.
  GLuint sky_map = 0;
};

// Towards the sun in the anchor's ENU frame: (sin az cos el, cos az cos el, sin el).
glm::dvec3 sun_direction_enu(const SunConfig& sun);

struct FrameTimings {
  double cpu_ms = 0.0;        // CPU: camera-relative vertices (reference) or level updates
                              // (clipmap), with their upload
  double draw_ms = 0.0;               // sky and terrain draw, finished (glFinish)
  double read_back_ms = 0.0;          // attachments to host memory
  double total_ms() const { return cpu_ms + draw_ms + read_back_ms; }
};

class ReferenceRenderer {
 public:
  ReferenceRenderer(const terrain::TerrainMesh& mesh, bool with_visual);

  output::FrameImages render(const SensorView& view, const Lighting& lighting);

  std::size_t triangle_count() const { return index_count_ / 3; }
  const FrameTimings& last_timings() const { return timings_; }

 private:
  void upload_relative_vertices(const glm::dvec3& camera_enu);

  const terrain::TerrainMesh* mesh_;
  bool with_visual_;
  std::size_t index_count_ = 0;
  std::vector<glm::vec3> relative_positions_;
  gl::Buffer positions_;   // camera-relative, rewritten per pose
  gl::Buffer attributes_;  // normal, height, slope; static
  gl::Buffer indices_;
  gl::VertexArray vertex_array_;
  gl::Program terrain_program_;
  std::unique_ptr<SkyPass> sky_;  // with the visual image only
  FrameTargets targets_;
  FrameTimings timings_;
};

}  // namespace littoral::render
