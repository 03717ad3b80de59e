#pragma once
// The CPU side of the clipmap's per-level textures (Losasso & Hoppe 2004, sec. 4): for each
// level, the n x n vertices around the viewer, kept toroidally (toroidal.hpp) and refreshed
// strip by strip from a terrain package as the viewer moves. Each texel holds, for a vertex at
// lattice point (X s, Y s) of its level (s = cell size; the point itself is offset, below):
//   (dx, dy, dz) = ENU(x, y, h) - (x, y, 0)   the exact east-north-up position of the surface point
//                                            minus the map-frame grid position, in metres: the
//                                            earth's curvature and the projection's scale, in a
//                                            small float (|dz| ~ d^2 / 2R, under 1 km at 100 km)
//   h                                         the height above the ellipsoid (NaN = no data)
// so that the GPU rebuilds every vertex camera-relative from integer grid coordinates plus a
// small delta (which also holds the lattice's half-cell offset), and the rendered surface is
// the ellipsoid-correct one at any range.
// The clipmap lattice is offset by half a finest cell from the anchor, so that level-0 vertices
// sit on the package's cell centres and take their values exactly: vertex (X, Y) of level l is at
// map position (X s_l + s_0 / 2, Y s_l + s_0 / 2). Coarser vertices take the bilinear value of
// the package's level l (its 2^l-averaged overview) there, or of the coarsest level for levels
// beyond the package's; no-data cells are left out of the bilinear weights. The geodesy of a
// level's lattice (ENU position, up, Jacobian, and the latitude and longitude at which the geoid
// is looked up) is exact every 2 km or so and interpolated between (geo/frame_lattice.hpp: under
// 0.1 mm), so that filling a level costs tens of exact transforms, not n^2.
//
// The terrain layer also keeps each level's normal map (clipmap/normal_map.hpp): four normals a
// vertex, at its lattice point and the midpoints east, north and north-east of it, from central
// differences of the bilinear surface of the next finer package level (level l's map uses
// package level l - 1, its step half the level's cell: one source cell; level 0 its own level,
// a step of one cell), turned into ENU by the vertex's map-to-ENU Jacobian. The geoid's own
// slope (under 1e-4) is left out.
//
// The water layer (the ocean's water pass, render/water_pass.hpp) is a second store over the same package with
// its own levels, which may start finer than the package (level_offset < 0: cells of s_0 / 2^k,
// bilinear between the package's cells, so the waves get vertices at or under 1 m). Its texel
// holds the still-water point instead of the terrain's:
//   (dx, dy, dz) = ENU(x, y, w) - (x, y, 0)   w the sea level: the geoid (egm96 packages) or the
//                                            ellipsoid (heights above it), at every vertex
//   depth                                     w - h of the bilinear terrain under it, signed
//                                            (negative where the terrain stands above the sea
//                                            level; deep, 1e4 m, where the nearest cell has no
//                                            terrain), or NaN where the vertex is not sea
// A vertex is sea where its nearest cell is: water in the mask with terrain no higher than
// w + kSeaTolerance_m there, or none (a lake above sea level stays the land pass's water
// class); terrain lower than w - kSeaTolerance_m, whatever the mask says (the sea floods it: a
// polder behind a dike would be flooded too, a known limit); with set_sea_beyond_data(true), also where neither layer has data (beyond the
// package's extent: the open sea runs on to the horizon, deep). A vertex that is not sea but
// has a sea cell among the four around it is shore, with the same signed depth (negative): the
// land's triangles that touch a cell without terrain are not drawn, and the water reaches under
// the land's edge to meet them. The signed depth is smooth across the nearest-cell mask, so what
// follows it (the shore foam, shaders/water.frag) follows the terrain's coastline, not the cells.

#include "clipmap/layout.hpp"
#include "clipmap/normal_map.hpp"
#include "clipmap/toroidal.hpp"
#include "geo/frame_lattice.hpp"
#include "geo/scene_frame.hpp"
#include "lcc/material_class.hpp"
#include "package/package_reader.hpp"
#include "terrain/geoid.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <vector>

namespace littoral::clipmap {

using Texel = std::array<float, 4>;   // dx, dy, dz, h

// Texels to copy into one level's textures: a rectangle of the wrapped texture, row-major; when
// the package has a class layer, the material class of each vertex (nearest cell) for the
// land-cover passes; for the terrain layer, each vertex's four normal-map texels (the rectangle
// (2 x, 2 y, 2 width, 2 height) of the level's normal map: normal_texture_rows()).
struct TexelUpload {
  int level = 0;
  TexelRect rect;
  std::vector<Texel> texels;
  std::vector<std::uint8_t> classes;  // empty without a class layer
  std::vector<NormalQuad> normals;    // empty for the water layer
};

// Running bounds of the deltas (dx, dy, dz) of every valid texel a level has held: a box that
// holds the level's surface around its lattice, for culling (only ever grows, so conservative).
struct DeltaBounds {
  std::array<float, 3> lo{0.0f, 0.0f, 0.0f};
  std::array<float, 3> hi{0.0f, 0.0f, 0.0f};
  bool any = false;
  void add(const Texel& t);
};

// Bytes of one vertex's data in a land level's textures: its RGBA32F texel, its four RG16_SNORM
// normal-map texels, and an R8UI class when there is a class layer.
inline std::size_t land_vertex_bytes(bool classes) {
  return sizeof(Texel) + kNormalQuadBytes + (classes ? 1 : 0);
}
// GPU bytes of one land level's textures (n x n vertices).
inline std::size_t level_texture_bytes(int n, bool classes) {
  return static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * land_vertex_bytes(classes);
}

enum class StoreLayer { kTerrain, kWater };
inline constexpr float kDeepWater_m = 1.0e4f;
inline constexpr double kSeaTolerance_m = 1.0;

struct StoreCounters {
  std::uint64_t strips_requested = 0;
  std::uint64_t strips_served = 0;
  std::uint64_t texels_uploaded = 0;
  std::uint64_t bytes_read = 0;       // from the package
  std::uint64_t full_refreshes = 0;   // levels replaced whole (first fill, jumps)
};

class LevelStore {
 public:
  // Levels beyond the package's coarsest read that level at a stride (every 2nd, 4th ... node).
  // Level i of `layout` holds package level i + level_offset (level_offset <= 0; finer ones
  // interpolate level 0).
  LevelStore(const package::TerrainPackage& package, const geo::SceneFrame& frame,
             const ClipmapLayout& layout, StoreLayer layer = StoreLayer::kTerrain,
             int level_offset = 0);

  // Moves every level from `first` on to the viewer (map-frame metres) and returns what to
  // upload. With `toroidal` false every level is refreshed whole on every move (the comparison
  // baseline). Levels finer than `first` are not kept up to date; when they are needed again
  // they are refilled whole.
  std::vector<TexelUpload> update(double x_m, double y_m, bool toroidal = true, int first = 0);

  double cell_size_m(int level) const {
    return spacing_m_ * std::ldexp(1.0, level + level_offset_);
  }
  // The lattice's offset from the map grid: half a package cell (both layers).
  double lattice_offset_m() const { return 0.5 * spacing_m_; }
  // A map-frame coordinate in finest cells of the (half-cell offset) clipmap lattice.
  double viewer_cells(double map_m) const {
    return (map_m - lattice_offset_m()) / cell_size_m(0);
  }
  StoreLayer layer() const { return layer_; }
  int level_offset() const { return level_offset_; }
  void set_sea_beyond_data(bool on) { sea_beyond_data_ = on; }
  bool sea_beyond_data() const { return sea_beyond_data_; }
  const package::TerrainPackage& package() const { return *package_; }
  // The sea level w (height above the ellipsoid) at a map-frame point.
  double sea_level_m(double x_m, double y_m) const;
  Int2 origin(int level) const { return origins_.at(static_cast<std::size_t>(level)); }
  const StoreCounters& counters() const { return counters_; }
  const DeltaBounds& delta_bounds(int level) const {
    return bounds_.at(static_cast<std::size_t>(level));
  }

  // The texels (and classes) of a rectangle of a level's vertices, row-major from its south-west
  // corner, read from the package now: the reader behind update(), and the streamer's I/O.
  struct Samples {
    std::vector<Texel> texels;
    std::vector<std::uint8_t> classes;  // empty without a class layer
    std::vector<NormalQuad> normals;    // empty for the water layer
  };
  Samples read_samples(int level, const SampleRect& rect);
  // After a read failed: the next one opens the package's files afresh (WindowReader::reopen).
  void reopen_package() { reader_.reopen(); }
  // Grows a level's delta bounds by texels that reached its texture another way (the streamer).
  void extend_bounds(int level, const Texel& t) { bounds_.at(static_cast<std::size_t>(level)).add(t); }

  // The texel of vertex (X, Y) of a level, computed directly (for tests and for the CPU mirror).
  Texel texel_at(int level, std::int64_t x, std::int64_t y);
  // The material class of vertex (X, Y): the package's class cell nearest to it at the level's
  // source resolution (its MODE overview); lcc::kNoMaterial without a class layer.
  std::uint8_t class_at(int level, std::int64_t x, std::int64_t y);
  // The four normal-map texels of vertex (X, Y), computed directly.
  NormalQuad normals_at(int level, std::int64_t x, std::int64_t y);
  bool has_normals() const { return layer_ == StoreLayer::kTerrain; }
  bool has_classes() const {
    return layer_ == StoreLayer::kTerrain && package_->manifest().has_classes;
  }

 private:
  // What the cells around a vertex say: the bilinear height over the valid ones (NaN: none),
  // the nearest cell's height and code (class or water), and whether any of the four is sea.
  struct CellSample {
    double height = 0.0;
    float nearest_height = 0.0f;
    std::uint8_t nearest_code = 0;
    bool touches_sea = false;
  };
  bool is_sea(float height, std::uint8_t water) const;
  // The texel of either layer at map-frame lattice point (x, y) from the point's geodesy, and
  // for the terrain, where it has data, the map-to-ENU Jacobian there.
  Texel texel_of(double x, double y, const CellSample& cells, const geo::LatticeGeodesy& geodesy,
                 glm::dmat3* jacobian) const;
  // The normal quads of a rectangle of a level's vertices (texels: their texels, jacobians:
  // their Jacobians; both row-major).
  std::vector<NormalQuad> read_normals(int level, const SampleRect& rect,
                                       const std::vector<Texel>& texels,
                                       const std::vector<glm::dmat3>& jacobians);

  const package::TerrainPackage* package_;
  const geo::SceneFrame* frame_;
  ClipmapLayout layout_;
  StoreLayer layer_;
  int level_offset_;
  bool sea_beyond_data_ = false;
  package::WindowReader reader_;
  std::shared_ptr<const terrain::Egm96Geoid> geoid_;
  double spacing_m_ = 0.0;                 // level 0 cell size
  std::array<double, 2> grid_corner_m_{};  // package x_min, y_max
  std::vector<Int2> origins_;
  std::vector<DeltaBounds> bounds_;
  std::vector<bool> current_;  // the level's texture holds its origins_ entry
  StoreCounters counters_;
};

}  // namespace littoral::clipmap
