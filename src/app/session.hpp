#pragma once
// The one start-up of every command that renders (render, fly, the benchmarks): the scene read
// and validated, its plan, the terrain package prepared into the cache when the plan reads one
// made from a DEM, the plan completed with the package's facts (its level count, class layer and
// sea), the world built from it, then the GL context and the frame renderer. Everything that can
// fail on bad input fails here, before any output is written.

#include "gl/context.hpp"
#include "render/frame_renderer.hpp"
#include "scene/plan.hpp"
#include "scene/scene.hpp"
#include "world/world.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

namespace littoral::app {

class Session {
 public:
  // Makes the GL context (after the world: bad input fails before any window opens); empty: the
  // caller's context is current and stays so (benchmarks that build several sessions).
  using ContextFactory = std::function<std::unique_ptr<gl::Context>()>;

  // `scene`: read and validated (read_scene); `quiet`: no progress bar while preparing.
  Session(Scene scene, const ContextFactory& context, bool quiet);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const Scene& scene() const { return scene_; }
  const Plan& plan() const { return plan_; }
  world::World& world() { return *world_; }
  render::FrameRenderer& renderer() { return *renderer_; }

 private:
  Scene scene_;
  Plan plan_;
  std::unique_ptr<world::World> world_;
  std::unique_ptr<gl::Context> context_;
  std::unique_ptr<render::FrameRenderer> renderer_;
};

}  // namespace littoral::app
