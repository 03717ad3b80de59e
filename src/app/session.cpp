#include "app/session.hpp"

#include "app/terrain_package.hpp"

namespace littoral::app {
Session::Session(Scene scene, const ContextFactory& context, bool quiet) : scene_(std::move(scene)) {
  const Plan first = make_plan(scene_);
  if (first.terrain.prepare_package) prepare_terrain_package(scene_, quiet);
  plan_ = first.terrain.package ? make_plan(scene_, probe_package(*first.terrain.package)) : first;
  world_ = std::make_unique<world::World>(scene_, plan_);
  if (context) context_ = context();
  renderer_ = std::make_unique<render::FrameRenderer>(*world_);
}

Session::~Session() = default;

}  // namespace littoral::app
