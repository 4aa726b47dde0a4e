#include "rig/vertex_normals.h"

#include <Eigen/Geometry>
#include <cmath>

#include "util/error.h"

namespace synopsis {

VertexFans vertex_fans(const TriangleMesh& mesh) {
  const int n = mesh.vertex_count();
  VertexFans fans;
  fans.offsets.assign(n + 1, 0);
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      SYNOPSIS_CHECK(t[k] >= 0 && t[k] < n);
      ++fans.offsets[t[k] + 1];
    }
  for (int v = 0; v < n; ++v) fans.offsets[v + 1] += fans.offsets[v];
  fans.triangles.resize(fans.offsets[n]);
  std::vector<int> fill(fans.offsets.begin(), fans.offsets.end() - 1);
  for (int i = 0; i < mesh.triangle_count(); ++i)
    for (int k = 0; k < 3; ++k) fans.triangles[fill[mesh.triangles[i][k]]++] = i;
  return fans;
}

Eigen::Vector3f fan_normal(const TriangleMesh& mesh, const VertexFans& fans, int v) {
  // Summed in double: a large, finely split mesh far from the origin loses little in float, but
  // cancellation near creases is cheaper to avoid than to reason about.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = fans.offsets[v]; k < fans.offsets[v + 1]; ++k) {
    const Eigen::Vector3i& t = mesh.triangles[fans.triangles[k]];
    const Eigen::Vector3d a = mesh.positions[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.positions[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions[t[2]].cast<double>();
    sum += (b - a).cross(c - a);
  }
  const double length = sum.norm();
  if (!(length > 0) || !std::isfinite(length)) return Eigen::Vector3f::Zero();
  return (sum / length).cast<float>();
}

void compute_normals(TriangleMesh* mesh) {
  const VertexFans fans = vertex_fans(*mesh);
  mesh->normals.resize(mesh->positions.size());
  for (int v = 0; v < mesh->vertex_count(); ++v) {
    const Eigen::Vector3f n = fan_normal(*mesh, fans, v);
    mesh->normals[v] = n.isZero() ? Eigen::Vector3f::UnitY() : n;
  }
}

}  // namespace synopsis
