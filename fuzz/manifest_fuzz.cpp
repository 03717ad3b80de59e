// The terrain package's manifest.json (package/manifest.hpp, docs/terrain-package.md) on any
// bytes: JSON that parses is read into a manifest or refused with an InputError.
#include "fuzz_support.hpp"
#include "package/manifest.hpp"

#include <nlohmann/json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json document = nlohmann::json::parse(data, data + size, nullptr, false);
  if (document.is_discarded()) return 0;  // not JSON: the package reader refuses it before this
  littoral::fuzz::refuse_only_cleanly([&] { (void)littoral::package::manifest_from_json(document, "manifest.json"); });
  return 0;
}
