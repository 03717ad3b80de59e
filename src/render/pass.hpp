#pragma once
// One pass of a frame (docs/design.md, "The frame"): the frame renderer draws a list of passes
// — sky, land, water, boats, puffs (spray and plumes) — into the frame's targets, in the
// plan's order. A pass brings its GPU data up to date for the view in prepare() (CPU work and
// uploads, before any draw) and draws in draw(): the sky without depth into the visual image,
// the others with reversed-Z depth into every attachment (range, visual, G-buffer). A pass
// reads the world (src/world) and holds no simulation state. A new pass is one file here plus
// its state in the world. Needs a current OpenGL 4.5 context.

#include "output/frame_images.hpp"
#include "render/frame_targets.hpp"
#include "render/view.hpp"
#include "scene/plan.hpp"

#include <chrono>
#include <cstddef>
#include <span>

namespace littoral::render {

class Pass {
 public:
  virtual ~Pass() = default;
  virtual PassKind kind() const = 0;
  // Whether the pass draws with the depth test (all but the sky).
  virtual bool uses_depth() const { return true; }
  virtual void prepare(const SensorView& view) { (void)view; }
  virtual void draw(const SensorView& view, const Lighting& lighting) = 0;
  // Triangles the last draw() issued (degenerate ones included).
  virtual std::size_t triangles() const { return 0; }
  // GPU memory the pass holds (textures and buffers).
  virtual std::size_t gpu_bytes() const { return 0; }
};

// One frame: sizes, binds and clears `targets`, draws `passes` in order (reversed-Z depth for
// those that use it), waits for the GPU (timings.draw_ms from the first draw) and reads the
// attachments back (timings.read_back_ms): the visual image when `with_visual`, the G-buffer's
// surface when the view asks for it.
output::FrameImages draw_frame(FrameTargets& targets, std::span<Pass* const> passes,
                               const SensorView& view, const Lighting& lighting, bool with_visual,
                               FrameTimings& timings);

}  // namespace littoral::render
