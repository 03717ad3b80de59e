#include "vessel/hull.hpp"

#include "core/error.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace littoral::vessel {
namespace {

void add_quad(HullMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  mesh.triangles.push_back({a, b, c});
  mesh.triangles.push_back({a, c, d});
}

}  // namespace

void tag_deck(HullMesh& hull) {
  if (hull.vertices.empty()) return;
  double top = hull.vertices.front().z;
  for (const glm::dvec3& v : hull.vertices) top = std::max(top, v.z);
  hull.parts = {HullPart{"hull", {}, {}, {}}, HullPart{"deck", {}, {}, {}}};
  hull.triangle_parts.assign(hull.triangles.size(), 0);
  for (std::size_t t = 0; t < hull.triangles.size(); ++t) {
    const auto& corners = hull.triangles[t];
    const bool deck = std::all_of(corners.begin(), corners.end(),
                                  [&](std::uint32_t v) { return hull.vertices[v].z >= top - 1e-9; });
    if (deck) hull.triangle_parts[t] = 1;
  }
}

HullMesh box_hull(double length_m, double beam_m, double depth_m) {
  const double x = 0.5 * length_m, y = 0.5 * beam_m;
  HullMesh mesh;
  mesh.vertices = {{-x, -y, 0.0}, {x, -y, 0.0}, {x, y, 0.0}, {-x, y, 0.0},
                   {-x, -y, depth_m}, {x, -y, depth_m}, {x, y, depth_m}, {-x, y, depth_m}};
  add_quad(mesh, 0, 3, 2, 1);  // bottom, facing down
  add_quad(mesh, 4, 5, 6, 7);  // deck
  add_quad(mesh, 0, 1, 5, 4);  // starboard (y = -B/2)
  add_quad(mesh, 2, 3, 7, 6);  // port
  add_quad(mesh, 1, 2, 6, 5);  // bow
  add_quad(mesh, 3, 0, 4, 7);  // stern
  tag_deck(mesh);
  return mesh;
}

HullMesh wigley_hull(double length_m, double beam_m, double draft_m, double freeboard_m,
                     int stations, int waterlines) {
  // Vertex rows: waterlines from the keel (j = 0) up to the deck (j = waterlines, z = freeboard);
  // each row has stations + 1 points on the starboard side and the same mirrored to port; the
  // keel row is shared (y = 0).
  HullMesh mesh;
  const auto half_breadth = [&](double x, double z) {
    const double u = 2.0 * x / length_m, w = std::min(z, 0.0) / draft_m;
    return 0.5 * beam_m * (1.0 - u * u) * (1.0 - w * w);
  };
  const auto z_of = [&](int j) {
    const int below = waterlines - 2;  // rows on the parabolic part, then the waterline, the deck
    if (j <= below + 1) return -draft_m + draft_m * j / (below + 1);
    return freeboard_m;
  };
  std::vector<std::vector<std::uint32_t>> starboard(static_cast<std::size_t>(waterlines) + 1),
      port(static_cast<std::size_t>(waterlines) + 1);
  for (int j = 0; j <= waterlines; ++j) {
    for (int i = 0; i <= stations; ++i) {
      const double x = -0.5 * length_m + length_m * i / stations, z = z_of(j);
      const double y = (i == 0 || i == stations || j == 0) ? 0.0 : half_breadth(x, z);
      const auto index = static_cast<std::uint32_t>(mesh.vertices.size());
      mesh.vertices.push_back({x, -y, z});
      starboard[static_cast<std::size_t>(j)].push_back(index);
      if (y == 0.0) {
        port[static_cast<std::size_t>(j)].push_back(index);  // on the centre plane: shared
      } else {
        mesh.vertices.push_back({x, y, z});
        port[static_cast<std::size_t>(j)].push_back(index + 1);
      }
    }
  }
  for (int j = 0; j < waterlines; ++j) {
    const auto& s0 = starboard[static_cast<std::size_t>(j)];
    const auto& s1 = starboard[static_cast<std::size_t>(j) + 1];
    const auto& p0 = port[static_cast<std::size_t>(j)];
    const auto& p1 = port[static_cast<std::size_t>(j) + 1];
    for (std::size_t i = 0; i < static_cast<std::size_t>(stations); ++i) {
      // Starboard faces -y, port +y; degenerate triangles (shared vertices) are skipped.
      for (const auto& t : {std::array<std::uint32_t, 3>{s0[i], s0[i + 1], s1[i + 1]},
                            std::array<std::uint32_t, 3>{s0[i], s1[i + 1], s1[i]},
                            std::array<std::uint32_t, 3>{p0[i], p1[i + 1], p0[i + 1]},
                            std::array<std::uint32_t, 3>{p0[i], p1[i], p1[i + 1]}}) {
        const bool degenerate = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
        const auto on_centre = [&](std::uint32_t v) { return mesh.vertices[v].y == 0.0; };
        // At the bow and stern a triangle with all three corners on the centre plane would
        // meet its mirror image: both are left out.
        if (!degenerate && !(on_centre(t[0]) && on_centre(t[1]) && on_centre(t[2]))) {
          mesh.triangles.push_back(t);
        }
      }
    }
  }
  // The deck closes the top row: a fan over each station pair.
  const auto& ds = starboard.back();
  const auto& dp = port.back();
  for (std::size_t i = 0; i < static_cast<std::size_t>(stations); ++i) {
    for (const auto& t : {std::array<std::uint32_t, 3>{ds[i], ds[i + 1], dp[i + 1]},
                          std::array<std::uint32_t, 3>{ds[i], dp[i + 1], dp[i]}}) {
      if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) mesh.triangles.push_back(t);
    }
  }
  tag_deck(mesh);
  return mesh;
}

HullMesh planing_hull(double length_m, double beam_m, double draft_m, double freeboard_m,
                      double deadrise_deg, int stations) {
  HullMesh mesh;
  const double x_shoulder = 0.1 * length_m;  // from here forward the hull narrows and rises
  const double tan_deadrise = std::tan(deadrise_deg * std::numbers::pi / 180.0);
  constexpr int kLoop = 5;  // deck port, chine port, keel, chine starboard, deck starboard
  for (int i = 0; i <= stations; ++i) {
    const double x = -0.5 * length_m + length_m * i / stations;
    const double u = std::clamp((x - x_shoulder) / (0.5 * length_m - x_shoulder), 0.0, 1.0);
    const double half = std::max(0.5 * beam_m * std::sqrt(1.0 - u * u), 0.005);  // a thin stem
    const double keel = -draft_m + u * (draft_m + 0.3 * freeboard_m);
    const double chine = std::clamp(keel + half * tan_deadrise, keel, 0.99 * freeboard_m);
    for (const auto& [y, z] : std::array<std::pair<double, double>, kLoop>{
             {{half, freeboard_m}, {half, chine}, {0.0, keel}, {-half, chine}, {-half, freeboard_m}}}) {
      mesh.vertices.push_back({x, y, z});
    }
  }
  const auto at = [](int station, int k) { return static_cast<std::uint32_t>(station * kLoop + k); };
  for (int i = 0; i < stations; ++i) {
    for (int k = 0; k < kLoop; ++k) {  // the last edge of each loop is the deck's
      const int k2 = (k + 1) % kLoop;
      mesh.triangles.push_back({at(i, k), at(i, k2), at(i + 1, k2)});
      mesh.triangles.push_back({at(i, k), at(i + 1, k2), at(i + 1, k)});
    }
  }
  for (int k = 1; k + 1 < kLoop; ++k) {  // transom and stem
    mesh.triangles.push_back({at(0, 0), at(0, k + 1), at(0, k)});
    mesh.triangles.push_back({at(stations, 0), at(stations, k), at(stations, k + 1)});
  }
  // Counter-clockwise seen from outside: a positive enclosed volume (else flip every facet).
  double volume = 0.0;
  for (const auto& t : mesh.triangles) {
    volume += glm::dot(mesh.vertices[t[0]], glm::cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
  }
  if (volume < 0.0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  tag_deck(mesh);
  return mesh;
}

SolidProperties solid_properties(const HullMesh& hull) {
  // Signed tetrahedra (0, a, b, c): volume, first and second moments (Tonon 2004's closed forms
  // for a tetrahedron with one vertex at the origin).
  double volume = 0.0;
  glm::dvec3 first(0.0);
  glm::dmat3 second(0.0);  // integral of x_i x_j dV
  for (const auto& t : hull.triangles) {
    const glm::dvec3 &a = hull.vertices[t[0]], &b = hull.vertices[t[1]], &c = hull.vertices[t[2]];
    const double v = glm::dot(a, glm::cross(b, c)) / 6.0;
    volume += v;
    first += v * (a + b + c) / 4.0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        second[j][i] += v / 20.0 *
                        (2.0 * (a[i] * a[j] + b[i] * b[j] + c[i] * c[j]) + a[i] * b[j] + a[j] * b[i] +
                         a[i] * c[j] + a[j] * c[i] + b[i] * c[j] + b[j] * c[i]);
      }
    }
  }
  SolidProperties p;
  p.volume_m3 = volume;
  if (volume <= 0.0) return p;
  p.centroid = first / volume;
  // Second moments about the centroid, then the inertia tensor I = tr(S) 1 - S.
  glm::dmat3 s = second;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) s[j][i] -= volume * p.centroid[i] * p.centroid[j];
  }
  const double trace = s[0][0] + s[1][1] + s[2][2];
  p.inertia_per_density = glm::dmat3(trace) - s;
  return p;
}

std::vector<std::string> open_edges(const HullMesh& hull) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : hull.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]}];
  }
  std::vector<std::string> open;
  for (const auto& [edge, count] : edges) {
    const auto reverse = edges.find({edge.second, edge.first});
    if (count != 1 || reverse == edges.end() || reverse->second != 1) {
      open.push_back("v" + std::to_string(edge.first + 1) + " -> v" + std::to_string(edge.second + 1));
    }
  }
  return open;
}

void check_watertight(const HullMesh& hull, const std::string& source) {
  const std::vector<std::string> open = open_edges(hull);
  if (open.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < open.size() && i < 10; ++i) list += (i ? ", " : "") + open[i];
  throw DataError(source, "the hull is not watertight: " + std::to_string(open.size()) +
                              " edge(s) not shared by exactly two facets in opposite directions (" +
                              list + (open.size() > 10 ? ", ..." : "") +
                              "); hydrostatics need a closed mesh");
}

}  // namespace littoral::vessel
