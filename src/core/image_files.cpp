#include "core/image_files.hpp"

#include "core/error.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <thread>

namespace littoral::image_files {
namespace {

constexpr const char* kModuleName = "liblittoral_image_files.so";

std::vector<std::string> module_candidates() {
  std::vector<std::string> paths;
  if (const char* named = std::getenv("LITTORAL_IMAGE_MODULE"); named && *named) paths.emplace_back(named);
  paths.emplace_back(LITTORAL_IMAGE_MODULE_PATH);  // where this build put it
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) paths.push_back((self.parent_path() / kModuleName).string());
  return paths;
}

}  // namespace

const ImageCodec& load_codec(const std::vector<std::string>& paths) {
  std::string tried;
  for (const std::string& path : paths) {
    if (void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {  // never closed
      if (const auto entry = reinterpret_cast<CodecEntry>(dlsym(module, kCodecEntry))) return *entry();
      tried += "\n  " + path + ": no " + kCodecEntry;
      continue;
    }
    const char* why = dlerror();
    tried += "\n  " + path + ": " + (why ? why : "cannot be loaded");
  }
  throw RuntimeFailure(std::string("the image module (") + kModuleName +
                       ", OpenImageIO's reader and writer) cannot be loaded; looked in:" + tried +
                       "\n(set LITTORAL_IMAGE_MODULE to its path)");
}

const ImageCodec& codec() {
  static const ImageCodec& loaded = load_codec(module_candidates());
  return loaded;
}

void load_in_background() {
  struct Loader {
    std::thread thread{[] {
      try {
        codec();
      } catch (const std::exception&) {  // told again by the first real use
      }
    }};
    ~Loader() { thread.join(); }  // at exit, after the load
  };
  static Loader loader;
}

}  // namespace littoral::image_files
