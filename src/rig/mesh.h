// mesh.h — a triangle mesh in world space: what the rig hands to the renderer and to OBJ export.
//
// Positions and normals are single precision because that is what Embree traces and what a
// figure needs; one normal per vertex (smooth shading), triangles wound counter-clockwise seen
// from outside. Units are the clip's length units (times the loader's scale).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace synopsis {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;    // unit length, one per position
  std::vector<Eigen::Vector3i> triangles;  // indices into positions

  int vertex_count() const { return static_cast<int>(positions.size()); }
  int triangle_count() const { return static_cast<int>(triangles.size()); }
};

}  // namespace synopsis
