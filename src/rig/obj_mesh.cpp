#include "rig/obj_mesh.h"

#include <tiny_obj_loader.h>

#include <cctype>
#include <string>
#include <vector>

#include "rig/vertex_normals.h"
#include "util/error.h"

namespace synopsis {

namespace {
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) { throw InputError(path.string(), 0, 0, what); }
}  // namespace

TriangleMesh read_obj_mesh(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) fail(path, "cannot open the mesh: no such file");
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path.string(), config)) {
    std::string why = reader.Error();
    while (!why.empty() && std::isspace(static_cast<unsigned char>(why.back()))) why.pop_back();
    fail(path, "not a readable OBJ: " + (why.empty() ? std::string("tinyobjloader refused it") : why));
  }
  const std::vector<tinyobj::real_t>& v = reader.GetAttrib().vertices;
  const int count = static_cast<int>(v.size() / 3);
  std::vector<int> index(static_cast<size_t>(count), -1);
  TriangleMesh mesh;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    size_t at = 0;
    for (const unsigned char corners : shape.mesh.num_face_vertices) {
      if (corners != 3) fail(path, "a face of " + std::to_string(corners) + " corners survived triangulation");
      Eigen::Vector3i t;
      for (int k = 0; k < 3; ++k) {
        const int i = shape.mesh.indices[at + static_cast<size_t>(k)].vertex_index;
        if (i < 0 || i >= count) fail(path, "a face uses vertex " + std::to_string(i + 1) + " of " + std::to_string(count));
        if (index[static_cast<size_t>(i)] < 0) {
          index[static_cast<size_t>(i)] = mesh.vertex_count();
          const size_t b = 3 * static_cast<size_t>(i);
          mesh.positions.emplace_back(v[b], v[b + 1], v[b + 2]);
        }
        t[k] = index[static_cast<size_t>(i)];
      }
      at += 3;
      mesh.triangles.push_back(t);
    }
  }
  if (mesh.triangles.empty()) fail(path, "the mesh has no faces");
  for (const Eigen::Vector3f& p : mesh.positions)
    if (!p.allFinite()) fail(path, "a vertex position is not a finite number");
  compute_normals(&mesh);
  return mesh;
}

}  // namespace synopsis
