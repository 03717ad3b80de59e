#pragma once
// Hulls as closed triangle meshes in the body frame (x forward, y to port, z up; metres), the
// parametric hulls of the validation cases (a box barge, a Wigley hull), their mass properties
// by the divergence theorem (Mirtich 1996, "Fast and accurate computation of polyhedral mass
// properties": volume, centroid and inertia of the enclosed solid as sums over signed
// tetrahedra from the origin), and the watertightness check the hydrostatics rely on: every
// edge used exactly twice, in opposite directions. Plain C++.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace littoral::vessel {

// A named part of a hull's surface, so each can have its own radiometric material
// (vessel/appearance.hpp): the parametric hulls' "hull" (bottom and sides) and "deck", or an OBJ
// file's `usemtl` materials with the Blinn-Phong colours its .mtl gives them.
struct HullPart {
  std::string name;
  std::optional<std::array<double, 3>> diffuse;  // MTL Kd (linear)
  std::optional<double> specular;                // MTL Ks, its mean
  std::optional<double> shininess;               // MTL Ns
};

struct HullMesh {
  std::vector<glm::dvec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<HullPart> parts{HullPart{"hull", {}, {}, {}}};
  std::vector<std::uint16_t> triangle_parts;  // per triangle, into parts; missing: the first

  std::size_t part_of(std::size_t triangle) const {
    return triangle < triangle_parts.size() ? triangle_parts[triangle] : 0;
  }
};

struct SolidProperties {
  double volume_m3 = 0.0;
  glm::dvec3 centroid{0.0};
  glm::dmat3 inertia_per_density{0.0};  // about the centroid, for density 1 (kg/m^3)
};

// The parametric hulls' parts: "hull", and "deck" for the facets whose corners are all at the
// mesh's top (the deck at the freeboard).
void tag_deck(HullMesh& hull);

// Length along x, beam along y, depth along z; keel at z = 0, centred in x and y.
HullMesh box_hull(double length_m, double beam_m, double depth_m);

// Wigley's parabolic hull y = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2) below the design waterline z = 0
// (keel at z = -T), extended wall-sided to z = freeboard; `stations` x `waterlines` facets a
// side, closed by a deck.
HullMesh wigley_hull(double length_m, double beam_m, double draft_m, double freeboard_m,
                     int stations = 40, int waterlines = 12);

// A hard-chine planing hull: a V bottom of `deadrise_deg` from the keel to the chines, the keel
// `draft_m` below the design waterline (z = 0) over the after 60 % of the length and rising
// to 30 % of the freeboard at the stem, the chine beam constant aft and tapering elliptically
// forward, vertical topsides to the deck at `freeboard_m`, a flat transom; `stations` sections.
HullMesh planing_hull(double length_m, double beam_m, double draft_m, double freeboard_m,
                      double deadrise_deg = 15.0, int stations = 24);

SolidProperties solid_properties(const HullMesh& hull);

// "va -> vb" (vertex numbers from 1, as in OBJ files) for every edge not matched by its reverse
// exactly once; empty for a closed mesh.
std::vector<std::string> open_edges(const HullMesh& hull);
// Throws DataError naming `source` and up to ten open edges.
void check_watertight(const HullMesh& hull, const std::string& source);

}  // namespace littoral::vessel
