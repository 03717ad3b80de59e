#include "vessel/obj_hull.hpp"

#include "core/error.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cstdint>

namespace littoral::vessel {
namespace {

HullPart part_of_material(const tinyobj::material_t& m) {
  HullPart part{m.name, {}, {}, {}};
  part.diffuse = std::array<double, 3>{std::clamp<double>(m.diffuse[0], 0.0, 1.0),
                                       std::clamp<double>(m.diffuse[1], 0.0, 1.0),
                                       std::clamp<double>(m.diffuse[2], 0.0, 1.0)};
  part.specular = std::clamp<double>((m.specular[0] + m.specular[1] + m.specular[2]) / 3.0, 0.0, 1.0);
  part.shininess = std::clamp<double>(m.shininess, 1.0, 10000.0);
  return part;
}

}  // namespace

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
  const std::string& warning = reader.Warning();
  if (const std::size_t at = warning.find("not found"); at != std::string::npos) {
    // A usemtl without its material (or a missing mtllib): the part's name would be lost.
    const std::size_t start = warning.rfind('\n', at);
    const std::size_t end = warning.find('\n', at);
    throw DataError(path, "a usemtl material that the OBJ's .mtl file (mtllib) does not define: " +
                              warning.substr(start == std::string::npos ? 0 : start + 1,
                                             end == std::string::npos ? std::string::npos : end - start - 1));
  }
  HullMesh mesh;
  const std::vector<tinyobj::real_t>& v = reader.GetAttrib().vertices;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) mesh.vertices.push_back({v[i], v[i + 1], v[i + 2]});
  // Part numbers of the .mtl's materials; one named "hull" is the default part itself.
  std::vector<std::uint16_t> part_of_id;
  for (const tinyobj::material_t& m : reader.GetMaterials()) {
    if (m.name == mesh.parts.front().name) {
      mesh.parts.front() = part_of_material(m);
      part_of_id.push_back(0);
    } else {
      part_of_id.push_back(static_cast<std::uint16_t>(mesh.parts.size()));
      mesh.parts.push_back(part_of_material(m));
    }
  }
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const std::vector<tinyobj::index_t>& idx = shape.mesh.indices;
    for (std::size_t k = 0; k + 2 < idx.size(); k += 3) {
      for (std::size_t corner = k; corner < k + 3; ++corner) {
        // tinyobjloader passes a face's vertex numbers through unchecked (1-based in the file).
        if (idx[corner].vertex_index < 0 || static_cast<std::size_t>(idx[corner].vertex_index) >= mesh.vertices.size()) {
          throw DataError(path, "face " + std::to_string(mesh.triangles.size() + 1) + " (after triangulation) uses vertex " +
                                    std::to_string(idx[corner].vertex_index + 1) + ", but the file has " +
                                    std::to_string(mesh.vertices.size()) + " vertices (v lines)");
        }
      }
      mesh.triangles.push_back({static_cast<std::uint32_t>(idx[k].vertex_index),
                                static_cast<std::uint32_t>(idx[k + 1].vertex_index),
                                static_cast<std::uint32_t>(idx[k + 2].vertex_index)});
      const std::size_t face = k / 3;
      const int material = face < shape.mesh.material_ids.size() ? shape.mesh.material_ids[face] : -1;
      mesh.triangle_parts.push_back(material < 0 ? 0 : part_of_id.at(static_cast<std::size_t>(material)));
    }
  }
  if (mesh.triangles.empty()) throw DataError(path, "an OBJ mesh with faces (f lines), found none");
  check_watertight(mesh, path.string());
  return mesh;
}

}  // namespace littoral::vessel
