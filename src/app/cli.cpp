#include "app/cli.hpp"

#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/version.hpp"

#include <CLI/CLI.hpp>

#include <map>

namespace littoral::app {
namespace {

const std::map<std::string, Platform> kPlatforms{{"auto", Platform::kAuto},
                                                 {"device", Platform::kDevice},
                                                 {"surfaceless", Platform::kSurfaceless},
                                                 {"window", Platform::kWindow}};

void add_platform_option(CLI::App& command, Platform& platform) {
  command
      .add_option("--platform", platform,
                  "OpenGL platform: auto (EGL device, else Mesa surfaceless), device, "
                  "surfaceless, or window (GLFW)")
      ->transform(CLI::CheckedTransformer(kPlatforms, CLI::ignore_case));
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"littoral: near-shore and open-sea scenes for ladar and infrared sensor testing"};
  app.set_version_flag("--version", std::string("littoral ") + kVersion + " (" + kGitDescribe + ")");
  app.require_subcommand(1);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical or off");
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "log warnings and errors only");

  Platform platform = Platform::kAuto;
  CLI::App* info = app.add_subcommand("info", "print the OpenGL context and its limits");
  add_platform_option(*info, platform);

  std::filesystem::path scene_file;
  CLI::App* plan = app.add_subcommand("plan", "print what a scene builds and reads");
  plan->add_option("scene", scene_file, "scene file (TOML)")->required();

  std::filesystem::path out_dir;
  CLI::App* render = app.add_subcommand("render", "render a scene's sensors to images");
  render->add_option("scene", scene_file, "scene file (TOML)")->required();
  render->add_option("--out", out_dir, "output directory (created if missing)")->required();
  add_platform_option(*render, platform);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error, out, err);
    return code == 0 ? kExitSuccess : kExitBadInput;
  }

  try {
    log::set_level(quiet ? "warn" : log_level);
    if (info->parsed()) info_command(platform, out);
    if (plan->parsed()) plan_command(scene_file, out);
    if (render->parsed()) render_command(scene_file, out_dir, platform, out);
    return kExitSuccess;
  } catch (const InputError& error) {
    err << "error: " << error.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& error) {
    err << "failure: " << error.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace littoral::app
