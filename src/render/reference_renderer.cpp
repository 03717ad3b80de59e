#include "render/reference_renderer.hpp"

#include <vector>

namespace littoral::render {

ReferenceRenderer::ReferenceRenderer(const terrain::TerrainMesh& mesh, bool with_visual)
    : with_visual_(with_visual), land_(mesh, with_visual) {
  if (with_visual) sky_.emplace(targets_);
}

output::FrameImages ReferenceRenderer::render(const SensorView& view, const Lighting& lighting) {
  const auto start = std::chrono::steady_clock::now();
  land_.prepare(view);
  timings_.cpu_ms = milliseconds_since(start);
  std::vector<Pass*> passes;
  if (sky_) passes.push_back(&*sky_);
  passes.push_back(&land_);
  return draw_frame(targets_, passes, view, lighting, with_visual_, timings_);
}

}  // namespace littoral::render
