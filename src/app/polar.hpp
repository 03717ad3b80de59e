#pragma once
// Radiant-intensity polar plots of a boat (docs/design.md, "Radiant-intensity polar plots"; the
// seed's VIRPolar): a camera placed on a sphere around the boat at each (azimuth from the bow,
// elevation) looks at the middle of its hull above the still water from a distance where the boat
// fills about two thirds
// of the image, renders the band with and without the boat (the same scene, the boat removed),
// and output/radiant_intensity.hpp turns each pair into the intensity, the contrast and the
// projected area of the boat's pixels, and the contrast with the puffs within half the distance
// of it (its plume and spray). The scene's atmosphere is switched off (intensities at
// the source), its sensors replaced by the polar camera. Needs a current OpenGL context.

#include "app/session.hpp"
#include "output/radiant_intensity.hpp"

#include <string>
#include <vector>

namespace littoral::app {

struct PolarOptions {
  std::string boat;
  ImageKind band = ImageKind::kLwir;  // kVisual, kMwir or kLwir
  std::vector<double> elevations_deg{0.0, 15.0, 30.0, 60.0};
  int azimuths = 24;                  // evenly from the bow, clockwise
  std::optional<double> distance_m;   // default: 50 boat lengths (the far field within 0.5 %)
  int size_px = 256;                  // the square image's side
  std::optional<double> time_s;       // default: the scene's start
};

// The scene made ready for polar renders: the polar camera as its only sensor, the band as its
// only image besides range, no atmosphere, no frame files. Throws InputError for an unknown boat
// (naming the boats there are) or band.
Scene polar_scene(Scene scene, const PolarOptions& options);
// The same scene without the boat (the background).
Scene without_boat(Scene scene, const std::string& boat);

// The samples, elevation-major, azimuths ascending; `with` and `without` are sessions of
// polar_scene and without_boat(polar_scene) sharing the current context.
std::vector<output::PolarSample> polar_samples(Session& with, Session& without, const PolarOptions& options);

}  // namespace littoral::app
