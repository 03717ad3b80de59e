// The fly script (app/fly_script.hpp) on any bytes, and every frame of an accepted script.
#include "app/fly_script.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = littoral::fuzz::write_file("flight.script", littoral::fuzz::text_of(data, size));
  littoral::fuzz::refuse_only_cleanly([&] {
    littoral::app::FlyScript script = littoral::app::FlyScript::read(path);
    littoral::app::ScriptFrame frame;
    for (int frames = 0; frames < 100000 && script.next(frame); ++frames) {
    }
  });
  return 0;
}
