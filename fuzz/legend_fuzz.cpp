// A land-cover legend CSV (data-prep/legend.hpp, data/legends/README.md) on any bytes.
#include "data-prep/legend.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  littoral::fuzz::refuse_only_cleanly(
      [&] { (void)littoral::prep::parse_legend(littoral::fuzz::text_of(data, size), "legend.csv"); });
  return 0;
}
