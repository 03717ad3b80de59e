#pragma once
// Spray, plumes and flares in every image (docs/design.md, "Spray and plumes"): the world's
// billboard puffs (emitters/particle_cloud.hpp) at the frame's time, sorted back to front on the
// CPU (a stable order: the same bytes every run), drawn as camera-facing quads after every opaque
// pass, depth-tested against it without writing it, and blended "over" (shaders/puff.vert,
// puff.frag). Each puff's sources are set here: visual, its albedo lit as a half-sunlit sphere
// (0.5 of the sun's zenith irradiance when the sun is up, plus 0.25 sky); infrared, per band
// S = eps B(T) + (1 - eps) L_amb, L_amb the mean of the band's sky and sea radiance it scatters.
// The veil attachments (render/frame_targets.hpp) carry the premultiplied infrared sources,
// laser reflectance, coverage and range for the infrared images (lcc/infrared.hpp: add_veil) and
// the ladar (ladar/ladar_frame.hpp). Needs a current OpenGL 4.5 context.

#include "emitters/particle_cloud.hpp"
#include "geo/scene_frame.hpp"
#include "gl/objects.hpp"
#include "lcc/infrared.hpp"
#include "render/pass.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <vector>

namespace littoral::render {

class PuffPass final : public Pass {
 public:
  // `cloud` and `frame` must outlive the pass; the puffs are drawn as they are at the view's time.
  PuffPass(const emitters::ParticleCloud& cloud, const geo::SceneFrame& frame);

  PassKind kind() const override { return PassKind::kPuffs; }
  // The infrared bands whose sources the puffs carry (MWIR, LWIR; null: none); they must outlive
  // the pass.
  void set_bands(const lcc::InfraredBand* mwir, const lcc::InfraredBand* lwir);
  void draw(const SensorView& view, const Lighting& lighting) override;
  std::size_t triangles() const override { return 2 * instances_.size(); }
  std::size_t gpu_bytes() const override { return buffer_.capacity(); }

 private:
  struct Instance {
    glm::vec4 centre_radius;
    glm::vec4 optics;  // optical depth, laser reflectance, MWIR source, LWIR source
    glm::vec3 visual;
  };
  struct BandSource {
    const lcc::InfraredBand* band = nullptr;
    double ambient = 0.0;
  };
  double source(const BandSource& b, const emitters::Puff& puff) const;

  const emitters::ParticleCloud* cloud_;
  const geo::SceneFrame* frame_;
  std::array<BandSource, 2> bands_{};
  gl::Program program_;
  gl::VertexArray vertex_array_;
  gl::StreamedVertexBuffer buffer_;
  std::vector<Instance> instances_;
};

}  // namespace littoral::render
