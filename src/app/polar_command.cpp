#include "app/commands.hpp"
#include "app/gl_platform.hpp"
#include "app/polar.hpp"

#include "core/error.hpp"
#include "core/log.hpp"
#include "output/atomic_files.hpp"
#include "scene/scene_reader.hpp"

#include <cstdlib>
#include <fstream>

namespace littoral::app {
namespace {

void write_text(output::AtomicFileSet& files, const std::filesystem::path& path, const std::string& text) {
  std::ofstream file(files.stage(path), std::ios::binary);
  file << text;
  if (!file.flush()) throw RuntimeFailure("cannot write " + path.string());
}

}  // namespace

void polar_command(const PolarRequest& request, std::ostream& out) {
  PolarOptions options;
  options.boat = request.boat;
  if (request.band == "lwir") {
    options.band = ImageKind::kLwir;
  } else if (request.band == "mwir") {
    options.band = ImageKind::kMwir;
  } else if (request.band == "visual") {
    options.band = ImageKind::kVisual;
  } else {
    throw InputError("--band " + request.band + ": lwir, mwir or visual");
  }
  if (!request.elevations_deg.empty()) options.elevations_deg = request.elevations_deg;
  for (const double e : options.elevations_deg) {
    if (!(e >= -10.0 && e <= 90.0)) throw InputError("--elevations: each in [-10, 90] degrees, not " + std::to_string(e));
  }
  options.azimuths = request.azimuths;
  options.distance_m = request.distance_m;
  options.size_px = request.size_px;
  options.time_s = request.time_s;
  const Scene scene = polar_scene(read_scene(request.scene_file), options);
  const std::unique_ptr<gl::Context> context = make_context(request.platform);
  Session with(scene, {}, request.quiet);
  Session without(without_boat(scene, options.boat), {}, request.quiet);
  log::info("polar: {} directions of {} in {}", options.azimuths * options.elevations_deg.size(), options.boat,
            request.band);
  const std::vector<output::PolarSample> samples = polar_samples(with, without, options);
  const std::string stem = "polar_" + options.boat + "_" + request.band;
  const std::string unit = options.band == ImageKind::kVisual ? "relative units x m^2 (visual, green)" : "W/sr";
  const std::string title = options.boat + ", " + request.band + ", " + scene.name;
  std::filesystem::create_directories(request.out_dir);
  output::AtomicFileSet files;
  write_text(files, request.out_dir / (stem + ".csv"), output::polar_csv(samples, title, unit));
  write_text(files, request.out_dir / (stem + ".gp"),
             output::polar_gnuplot(stem + ".csv", stem + ".png", stem + "_3d.png", title, unit, options.elevations_deg));
  files.commit();
  out << (request.out_dir / (stem + ".csv")).string() << '\n' << (request.out_dir / (stem + ".gp")).string() << '\n';
  // The plots through gnuplot, where it is installed (scripts/setup.sh installs it).
  const std::string command = "cd '" + request.out_dir.string() + "' && gnuplot '" + stem + ".gp' 2>&1";
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    log::warn("polar: gnuplot is not installed: {}.gp not drawn", stem);
    return;
  }
  if (std::system(command.c_str()) != 0) {
    std::filesystem::remove(request.out_dir / (stem + ".png"));
    std::filesystem::remove(request.out_dir / (stem + "_3d.png"));
    throw RuntimeFailure("gnuplot failed on " + (request.out_dir / (stem + ".gp")).string());
  }
  out << (request.out_dir / (stem + ".png")).string() << '\n' << (request.out_dir / (stem + "_3d.png")).string() << '\n';
}

}  // namespace littoral::app
