#pragma once
// Hulls from Wavefront OBJ files (tinyobjloader, Debian's libtinyobjloader-dev): every face of
// every object, triangulated (polygons as fans), vertex positions in the body frame as they
// stand in the file (x forward, y to port, z up, metres). The mesh must be watertight. Faces
// under a `usemtl` belong to the part of that name (vessel/hull.hpp), whose visual Blinn-Phong
// colours come from the file's .mtl (Kd, Ks, Ns); faces before any `usemtl` are the "hull".

#include "vessel/hull.hpp"

#include <filesystem>

namespace littoral::vessel {

// Throws DataError naming the file: missing or unreadable, no faces, not watertight (naming
// open edges by vertex number), a `usemtl` material its .mtl does not define.
HullMesh read_obj_hull(const std::filesystem::path& path);

}  // namespace littoral::vessel
