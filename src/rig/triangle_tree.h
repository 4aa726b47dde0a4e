// triangle_tree.h — whether a segment crosses a mesh: a bounding-box tree over its triangles.
//
// Built once per mesh (median splits along the longest axis, at most 4 triangles a leaf), then
// each query walks only the boxes the segment passes through: O(log triangles) for a short
// segment. Used by bone_heat.h to decide whether a vertex "sees" a bone. Double precision; the
// tree keeps its own copy of the positions.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rig/mesh.h"

namespace synopsis {

class TriangleTree {
 public:
  explicit TriangleTree(const TriangleMesh& mesh);

  // Whether the segment from a to b crosses the interior of a triangle that does not have
  // `skip_vertex` as a corner (-1: none skipped). Touching an edge or ending on a face counts as
  // crossing; the ends themselves (parameter below 1e-9 or above 1 - 1e-9) do not.
  bool crosses(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int skip_vertex) const;

 private:
  struct Node {
    Eigen::Vector3d low, high;
    int first = 0, count = 0;  // a leaf: triangles order_[first, first + count)
    int left = -1, right = -1;
  };
  int build(int first, int count);

  std::vector<Eigen::Vector3d> points_;
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace synopsis
