// vertex_normals.h — smooth per-vertex normals from a mesh's own triangles.
//
// A vertex's normal is the normalised sum of the cross products of the triangles around it: each
// face normal weighted by the face's area, which is what makes the result independent of how a
// flat region happens to be split into triangles. Triangles wound counter-clockwise seen from
// outside give outward normals. A vertex none of whose triangles has any area gets no direction
// from them: fan_normal() returns zero and the caller decides (compute_normals() puts +Y).
//
// The fans (the triangles of every vertex, in ascending order) are built once per topology; with
// them each vertex's normal is computed on its own, in a fixed summation order, so normals can be
// filled in parallel and come out bit for bit the same however the work is split.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rig/mesh.h"

namespace synopsis {

// Compressed lists: the triangles of vertex v are triangles[offsets[v]] .. triangles[offsets[v + 1] - 1].
struct VertexFans {
  std::vector<int> offsets;    // vertex_count + 1
  std::vector<int> triangles;  // 3 per triangle in all
};

VertexFans vertex_fans(const TriangleMesh& mesh);

// The unit normal of vertex v from the current positions, or zero (see above).
Eigen::Vector3f fan_normal(const TriangleMesh& mesh, const VertexFans& fans, int v);

// Sets mesh->normals for every vertex. Cost O(triangles).
void compute_normals(TriangleMesh* mesh);

}  // namespace synopsis
