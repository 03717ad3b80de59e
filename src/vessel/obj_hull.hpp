#pragma once
// Hulls from Wavefront OBJ files (tinyobjloader, Debian's libtinyobjloader-dev): every face of
// every object, triangulated (polygons as fans), vertex positions in the body frame as they
// stand in the file (x forward, y to port, z up, metres). The mesh must be watertight.

#include "vessel/hull.hpp"

#include <filesystem>

namespace littoral::vessel {

// Throws DataError naming the file: missing or unreadable, no faces, not watertight (naming
// open edges by vertex number).
HullMesh read_obj_hull(const std::filesystem::path& path);

}  // namespace littoral::vessel
