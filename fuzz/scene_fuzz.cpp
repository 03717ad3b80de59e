// The scene reader (TOML, docs/scene-file.md) on any bytes, and the plan made from what it
// accepts: a scene is read whole or refused with an InputError naming the file, line and key.
#include "fuzz_support.hpp"
#include "scene/plan.hpp"
#include "scene/scene_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = littoral::fuzz::write_file("scene.toml", littoral::fuzz::text_of(data, size));
  littoral::fuzz::refuse_only_cleanly([&] {
    const littoral::Scene scene = littoral::read_scene(path);
    (void)littoral::make_plan(scene);
  });
  return 0;
}
