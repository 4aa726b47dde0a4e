// obj_mesh.h — a static triangle mesh from an OBJ file (tinyobjloader): props, and the surface a
// character rig binds (obj_rig.h).
//
// Polygons are triangulated; only positions and faces are used (vertices no face uses are
// dropped; tinyobjloader's skin-weight lines "vw" are skipped before it reads the text); normals are computed from the
// triangles (vertex_normals.h), since OBJ normals are optional and often per-corner. Coordinates are taken as they are
// in the file.
//
// Limits (util/limits.h): the file at most kFileBytes, at most kTriangles triangles after
// triangulation, a face at most kMaxFaceCorners corners; the faces are counted before
// tinyobjloader reads anything, so a huge or hostile file allocates nothing.
//
// Errors (InputError naming the file): missing, unreadable, over a limit, rejected by
// tinyobjloader, no faces, a face index out of range, a non-finite position.
#pragma once

#include <filesystem>
#include <string>

#include "rig/mesh.h"

namespace synopsis {

// Triangulating an n-gon costs tinyobjloader O(n^2), and it stores a face's corner count in a byte.
inline constexpr int kMaxFaceCorners = 255;

TriangleMesh read_obj_mesh(const std::filesystem::path& path);
TriangleMesh parse_obj_mesh(const std::string& file, const std::string& text);  // file: for messages

}  // namespace synopsis
