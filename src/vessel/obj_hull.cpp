#include "vessel/obj_hull.hpp"

#include "core/error.hpp"

#include <tiny_obj_loader.h>

namespace littoral::vessel {

HullMesh read_obj_hull(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw DataError(path, "no such hull file (expected a Wavefront OBJ mesh)");
  }
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path.string(), config)) {
    throw DataError(path, "not a readable OBJ mesh: " + reader.Error());
  }
  HullMesh mesh;
  const std::vector<tinyobj::real_t>& v = reader.GetAttrib().vertices;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) mesh.vertices.push_back({v[i], v[i + 1], v[i + 2]});
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const std::vector<tinyobj::index_t>& idx = shape.mesh.indices;
    for (std::size_t k = 0; k + 2 < idx.size(); k += 3) {
      mesh.triangles.push_back({static_cast<std::uint32_t>(idx[k].vertex_index),
                                static_cast<std::uint32_t>(idx[k + 1].vertex_index),
                                static_cast<std::uint32_t>(idx[k + 2].vertex_index)});
    }
  }
  if (mesh.triangles.empty()) throw DataError(path, "an OBJ mesh with faces (f lines), found none");
  check_watertight(mesh, path.string());
  return mesh;
}

}  // namespace littoral::vessel
