// The OBJ/MTL hull loader (vessel/obj_hull.hpp) on any bytes: the input up to its first NUL
// byte is the OBJ, the rest its material library "hull.mtl" (which the OBJ names with
// `mtllib hull.mtl`, or not). An accepted hull's mass properties are then computed.
#include "fuzz_support.hpp"
#include "vessel/hull.hpp"
#include "vessel/obj_hull.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = littoral::fuzz::text_of(data, size);
  const std::size_t split = input.find('\0');
  littoral::fuzz::write_file("hull.mtl", split == std::string_view::npos ? std::string_view() : input.substr(split + 1));
  const auto obj = littoral::fuzz::write_file("hull.obj", input.substr(0, split));
  littoral::fuzz::refuse_only_cleanly([&] {
    const littoral::vessel::HullMesh hull = littoral::vessel::read_obj_hull(obj);
    (void)littoral::vessel::solid_properties(hull);
  });
  return 0;
}
