#include "render/puff_pass.hpp"

#include "gl/shader_program.hpp"
#include "lcc/material_class.hpp"
#include "radiometry/planck.hpp"
#include "render/view_uniforms.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <tuple>

namespace littoral::render {
namespace {

// A puff lit as a sphere: half its disc in the sun (relative to a white plate under a zenith
// sun), plus the sky's share.
constexpr double kSunlitShare = 0.5;
constexpr double kSkyShare = 0.25;

}  // namespace

PuffPass::PuffPass(const emitters::ParticleCloud& cloud, const geo::SceneFrame& frame)
    : cloud_(&cloud), frame_(&frame) {
  const std::array<gl::ShaderStage, 2> stages{gl::ShaderStage{GL_VERTEX_SHADER, "puff.vert"},
                                              gl::ShaderStage{GL_FRAGMENT_SHADER, "puff.frag"}};
  program_ = gl::build_program(stages, {});
  vertex_array_ = gl::VertexArray::create();
  const GLuint vao = vertex_array_.name();
  const std::array<std::tuple<GLuint, GLint, GLuint>, 3> attributes{
      {{0, 4, offsetof(Instance, centre_radius)}, {1, 4, offsetof(Instance, optics)},
       {2, 3, offsetof(Instance, visual)}}};
  for (const auto& [attribute, size, offset] : attributes) {
    glEnableVertexArrayAttrib(vao, attribute);
    glVertexArrayAttribFormat(vao, attribute, size, GL_FLOAT, GL_FALSE, offset);
    glVertexArrayAttribBinding(vao, attribute, 0);
  }
  glVertexArrayBindingDivisor(vao, 0, 1);
}

void PuffPass::set_bands(const lcc::InfraredBand* mwir, const lcc::InfraredBand* lwir) {
  const int sea = static_cast<int>(lcc::Material::kSeaWater);
  const auto of = [&](const lcc::InfraredBand* band) {
    return band ? BandSource{band, 0.5 * (band->sky_radiance() + band->emitted(sea))} : BandSource{};
  };
  bands_ = {of(mwir), of(lwir)};
}

// S = eps B(T) + (1 - eps) L_amb in the band (0 without it).
double PuffPass::source(const BandSource& b, const emitters::Puff& puff) const {
  if (!b.band) return 0.0;
  const radiometry::SpectralBand& band = b.band->band();
  return puff.emissivity * radiometry::band_radiance(band.lo_m, band.hi_m, puff.temperature_k) +
         (1.0 - puff.emissivity) * b.ambient;
}

void PuffPass::draw(const SensorView& view, const Lighting& lighting) {
  const std::vector<emitters::Puff> puffs = cloud_->puffs(view.time_s);
  const glm::dvec3 camera = view.pose.position_enu;
  std::vector<glm::dvec3> rel(puffs.size());
  std::vector<double> distance(puffs.size());
  for (std::size_t i = 0; i < puffs.size(); ++i) {
    const glm::dvec3& p = puffs[i].position_m;
    rel[i] = frame_->local_to_enu({p.x, p.y, p.z}) - camera;
    distance[i] = glm::length(rel[i]);
  }
  std::vector<std::size_t> order(puffs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return distance[a] > distance[b]; });
  const double lit = (lighting.sun_direction_enu.z > 0.0 ? kSunlitShare : 0.0) + kSkyShare;
  instances_.clear();
  for (const std::size_t i : order) {
    const emitters::Puff& puff = puffs[i];
    if (!(puff.optical_depth > 0.0) || distance[i] - puff.radius_m > view.max_range_m) continue;
    instances_.push_back({glm::vec4(glm::vec3(rel[i]), static_cast<float>(puff.radius_m)),
                          glm::vec4(static_cast<float>(puff.optical_depth), static_cast<float>(puff.laser_reflectance),
                                    static_cast<float>(source(bands_[0], puff)), static_cast<float>(source(bands_[1], puff))),
                          glm::vec3(puff.albedo * lit)});
  }
  if (instances_.empty()) return;
  buffer_.upload(vertex_array_.name(), sizeof(Instance), instances_.data(), instances_.size() * sizeof(Instance));
  GLint framebuffer = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  FrameTargets::draw_to_veil(static_cast<GLuint>(framebuffer));
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  // Premultiplied "over"; the visual image keeps its alpha, the veils gather coverage.
  glBlendFuncSeparatei(0, GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  for (const GLuint buffer : {4u, 5u}) glBlendFunci(buffer, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  use_view_program(program_.name(), view, lighting);
  glBindVertexArray(vertex_array_.name());
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(instances_.size()));
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  FrameTargets::draw_to_all(static_cast<GLuint>(framebuffer));
}

}  // namespace littoral::render
