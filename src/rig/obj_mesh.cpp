#include "rig/obj_mesh.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string>
#include <tiny_obj_loader.h>
#include <vector>

#include "rig/vertex_normals.h"
#include "util/error.h"
#include "util/limits.h"
#include "util/text_scanner.h"

namespace synopsis {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) { throw InputError(file, 0, 0, what); }

// A line of tinyobjloader's skin-weight extension ("vw joint weight ..."), from `begin`.
bool weight_line(const std::string& text, size_t begin, size_t end) {
  const size_t i = text.find_first_not_of(" \t", begin);
  return i != std::string::npos && i + 2 < end && text[i] == 'v' && text[i + 1] == 'w' &&
         (text[i + 2] == ' ' || text[i + 2] == '\t');
}

// The triangles the faces will make, counted on the text: "f a b c d" is 2. Refuses a face of more
// than kMaxFaceCorners corners and a total over the limit, naming the line. Returns whether the
// text has skin-weight lines.
bool check_faces(const std::string& file, const std::string& text) {
  bool weights = false;
  std::int64_t triangles = 0;
  long line = 0;
  for (size_t begin = 0; begin < text.size();) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    ++line;
    weights = weights || weight_line(text, begin, end);
    size_t i = text.find_first_not_of(" \t", begin);
    if (i < end && text[i] == 'f' && i + 1 < end && (text[i + 1] == ' ' || text[i + 1] == '\t')) {
      std::int64_t corners = 0;
      for (i += 1; i < end;) {
        i = text.find_first_not_of(" \t\r", i);
        if (i >= end) break;
        ++corners;
        i = text.find_first_of(" \t\r\n", i);
      }
      if (corners > kMaxFaceCorners)
        throw InputError(
            file, line, 0,
            "a face of " + std::to_string(corners) + " corners; expected at most " + std::to_string(kMaxFaceCorners));
      triangles += std::max<std::int64_t>(0, corners - 2);
      if (triangles > limit(Limit::kTriangles))
        throw InputError(file, line, 0, "too many triangles: " + over_limit(Limit::kTriangles));
    }
    begin = end + 1;
  }
  return weights;
}

// The text without its skin-weight lines, which synopsis does not read (it weights a mesh itself,
// obj_rig.h) and which Debian's tinyobjloader 2.0.0rc10 converts to int without a range check
// (undefined behaviour on "vw 1 2 1e380", found by fuzzing).
std::string without_weight_lines(const std::string& text) {
  std::string kept;
  for (size_t begin = 0; begin < text.size();) {
    size_t end = text.find('\n', begin);
    end = end == std::string::npos ? text.size() : end + 1;
    if (!weight_line(text, begin, end)) kept.append(text, begin, end - begin);
    begin = end;
  }
  return kept;
}

}  // namespace

TriangleMesh read_obj_mesh(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) fail(path.string(), "cannot open the mesh: no such file");
  return parse_obj_mesh(path.string(), read_text_file(path.string()));
}

TriangleMesh parse_obj_mesh(const std::string& path, const std::string& text) {
  const bool weights = check_faces(path, text);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(weights ? without_weight_lines(text) : text, "", config)) {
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
        if (i < 0 || i >= count)
          fail(path, "a face uses vertex " + std::to_string(i + 1) + " of " + std::to_string(count));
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
