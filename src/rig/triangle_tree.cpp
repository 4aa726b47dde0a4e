#include "rig/triangle_tree.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>

namespace synopsis {

namespace {

constexpr int kLeafSize = 4;

// Slab test of the segment a + t d, t in [0, 1], against a box.
bool segment_meets_box(const Eigen::Vector3d& a, const Eigen::Vector3d& d, const Eigen::Vector3d& low,
                       const Eigen::Vector3d& high) {
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) {
      if (a[k] < low[k] || a[k] > high[k]) return false;
      continue;
    }
    double near = (low[k] - a[k]) / d[k], far = (high[k] - a[k]) / d[k];
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return false;
  }
  return true;
}

// Moller-Trumbore, with the segment parameter kept inside (0, 1).
bool segment_meets_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& d, const Eigen::Vector3d& p0,
                            const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0;
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-300) return false;  // parallel to the plane
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = a - p0;
  const double u = inv * s.dot(h);
  if (u < 0 || u > 1) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = inv * d.dot(q);
  if (v < 0 || u + v > 1) return false;
  const double t = inv * e2.dot(q);
  return t > 1e-9 && t < 1 - 1e-9;
}

}  // namespace

TriangleTree::TriangleTree(const TriangleMesh& mesh) : triangles_(mesh.triangles) {
  points_.reserve(mesh.positions.size());
  for (const Eigen::Vector3f& p : mesh.positions) points_.push_back(p.cast<double>());
  order_.resize(triangles_.size());
  std::iota(order_.begin(), order_.end(), 0);
  if (!triangles_.empty()) build(0, static_cast<int>(triangles_.size()));
}

int TriangleTree::build(int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
  Eigen::Vector3d centre_low = low, centre_high = high;
  auto centroid = [&](int t) {
    const Eigen::Vector3i& tri = triangles_[t];
    return Eigen::Vector3d((points_[tri[0]] + points_[tri[1]] + points_[tri[2]]) / 3.0);
  };
  for (int i = first; i < first + count; ++i) {
    const Eigen::Vector3i& tri = triangles_[order_[i]];
    for (int k = 0; k < 3; ++k) low = low.cwiseMin(points_[tri[k]]), high = high.cwiseMax(points_[tri[k]]);
    const Eigen::Vector3d c = centroid(order_[i]);
    centre_low = centre_low.cwiseMin(c), centre_high = centre_high.cwiseMax(c);
  }
  nodes_[index].low = low;
  nodes_[index].high = high;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  (centre_high - centre_low).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](int x, int y) { return centroid(x)[axis] < centroid(y)[axis]; });
  const int left = build(first, half);
  const int right = build(first + half, count - half);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

bool TriangleTree::crosses(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int skip_vertex) const {
  if (nodes_.empty()) return false;
  const Eigen::Vector3d d = b - a;
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (!segment_meets_box(a, d, node.low, node.high)) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const Eigen::Vector3i& t = triangles_[order_[i]];
        if (t[0] == skip_vertex || t[1] == skip_vertex || t[2] == skip_vertex) continue;
        if (segment_meets_triangle(a, d, points_[t[0]], points_[t[1]], points_[t[2]])) return true;
      }
    } else {
      stack.push_back(node.left);
      stack.push_back(node.right);
    }
  }
  return false;
}

}  // namespace synopsis
