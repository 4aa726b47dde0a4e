// obj_mesh.h — a static triangle mesh from an OBJ file (tinyobjloader): props, and the surface a
// character rig binds (obj_rig.h).
//
// Polygons are triangulated; only positions and faces are used (vertices no face uses are
// dropped); normals are computed from the triangles (vertex_normals.h), since OBJ normals are
// optional and often per-corner. Coordinates are taken as they are in the file.
//
// Errors (InputError naming the file): missing, unreadable, rejected by tinyobjloader, no faces,
// a face index out of range, a non-finite position.
#pragma once

#include <filesystem>

#include "rig/mesh.h"

namespace synopsis {

TriangleMesh read_obj_mesh(const std::filesystem::path& path);

}  // namespace synopsis
