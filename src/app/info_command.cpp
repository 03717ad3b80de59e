#include "app/commands.hpp"
#include "app/gl_platform.hpp"
#include "core/version.hpp"
#include "gl/gl_info.hpp"

#include <GeographicLib/Config.h>
#include <OpenImageIO/oiioversion.h>
#include <gdal_version.h>

#include <algorithm>
#include <iomanip>

namespace littoral::app {

void info_command(Platform platform, std::ostream& out) {
  const auto context = make_context(platform);
  const gl::GlInfo info = gl::query_gl_info();
  out << "littoral " << kVersion << " (" << kGitDescribe << ")\n"
      << "platform:     " << context->platform_description() << '\n'
      << "GL vendor:    " << info.vendor << '\n'
      << "GL renderer:  " << info.renderer << '\n'
      << "GL version:   " << info.version << '\n'
      << "GLSL version: " << info.glsl_version << '\n'
      << "limits:\n";
  std::size_t width = 0;
  for (const auto& [name, value] : info.limits) width = std::max(width, name.size());
  for (const auto& [name, value] : info.limits) {
    out << "  " << std::left << std::setw(static_cast<int>(width) + 2) << name << value << '\n';
  }
  out << "libraries:    GDAL " << GDAL_RELEASE_NAME << ", GeographicLib "
      << GEOGRAPHICLIB_VERSION_STRING << ", OpenImageIO " << OIIO_VERSION_STRING << '\n';
}

}  // namespace littoral::app
