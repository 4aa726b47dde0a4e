#include "rig/bone_heat.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <numeric>

#include "rig/triangle_tree.h"
#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {

namespace {

// c in H = c / d^2. The diffusion reaches about d / sqrt(c) from where the heat is put.
constexpr double kHeat = 4.0;

Eigen::Vector3d nearest_on(const HeatBone& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = b.end - b.start;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - b.start).dot(d) / length2, 0.0, 1.0) : 0.0;
  return b.start + t * d;
}

int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

}  // namespace

Eigen::MatrixXd bone_heat_weights(const TriangleMesh& mesh, const std::vector<HeatBone>& bones) {
  const int n = mesh.vertex_count(), count = static_cast<int>(bones.size());
  SYNOPSIS_CHECK(count > 0 && n > 0 && mesh.triangle_count() > 0 && static_cast<int>(mesh.normals.size()) == n);
  std::vector<Eigen::Vector3d> x(n);
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
  for (int v = 0; v < n; ++v) {
    x[v] = mesh.positions[v].cast<double>();
    low = low.cwiseMin(x[v]), high = high.cwiseMax(x[v]);
  }
  const double size = (high - low).norm();

  // Stiffness and lumped mass.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(mesh.triangle_count()) * 12);
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Vector3i> used;  // the triangles with area: the ones in L
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const double area2 = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
    if (!(area2 > 1e-14 * size * size)) continue;
    used.push_back(t);
    for (int k = 0; k < 3; ++k) {
      const int i = t[k], j = t[(k + 1) % 3], o = t[(k + 2) % 3];
      const double cot = (x[i] - x[o]).dot(x[j] - x[o]) / area2;  // angle at o, opposite edge ij
      entries.emplace_back(i, j, -0.5 * cot);
      entries.emplace_back(j, i, -0.5 * cot);
      entries.emplace_back(i, i, 0.5 * cot);
      entries.emplace_back(j, j, 0.5 * cot);
      mass[i] += area2 / 6;
    }
  }

  // Nearest visible bones, per vertex (independent, so in parallel).
  const TriangleTree tree(mesh);
  std::vector<double> heat(n, 0.0);
  std::vector<std::vector<int>> sources(n);
  auto nearest_bones = [&](int v, bool need_sight) {
    sources[v].clear();
    std::vector<std::pair<double, int>> by_distance(count);
    for (int b = 0; b < count; ++b) by_distance[b] = {(nearest_on(bones[b], x[v]) - x[v]).norm(), b};
    std::sort(by_distance.begin(), by_distance.end());
    // Start just inside the surface, so the vertex's own triangles are behind the segment.
    const Eigen::Vector3d from = x[v] - 1e-4 * size * mesh.normals[v].cast<double>();
    double best = -1;
    const Eigen::Vector3d normal = mesh.normals[v].cast<double>();
    for (const auto& [d, b] : by_distance) {
      if (best >= 0 && d > best * 1.001) break;
      const Eigen::Vector3d q = nearest_on(bones[b], x[v]);
      // Skin faces away from its bone; where two limbs touch or overlap, the other limb's bone
      // lies on the skin's outer side and is no candidate.
      if (need_sight && ((x[v] - q).dot(normal) <= 0 || tree.crosses(from, q, v))) continue;
      if (best < 0) best = d;
      sources[v].push_back(b);
    }
    heat[v] = best > 0 ? kHeat / (best * best) : best == 0 ? 1.0 / (1e-6 * size * size) : 0.0;
  };
  parallel_for(n, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) nearest_bones(v, true);
  });

  // Parts of the mesh where no vertex sees a bone get heat from the nearest bones anyway. Parts
  // as L joins them: a triangle without area joins nothing, else a part it alone joined would
  // get no heat and leave L's block of it singular.
  std::vector<int> part(n);
  std::iota(part.begin(), part.end(), 0);
  for (const Eigen::Vector3i& t : used)
    for (int k = 0; k < 3; ++k) part[find_root(part, t[k])] = find_root(part, t[(k + 1) % 3]);
  std::vector<bool> heated(n, false);
  for (int v = 0; v < n; ++v)
    if (heat[v] > 0) heated[find_root(part, v)] = true;
  for (int v = 0; v < n; ++v)
    if (!heated[find_root(part, v)]) nearest_bones(v, false);

  for (int v = 0; v < n; ++v)
    if (heat[v] > 0) entries.emplace_back(v, v, mass[v] * heat[v]);
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  // A vertex in no triangle with area has an empty row: pin it to its own sources (or none).
  for (int v = 0; v < n; ++v)
    if (mass[v] == 0) a.coeffRef(v, v) += 1.0;
  // Positive definite for a mesh of real triangles; what still fails comes from the mesh.
  const auto unsolvable = [] {
    return InputError(
        "the mesh cannot be weighted: heat diffusion over its triangles has no solution "
        "(degenerate or far-out-of-range triangles)");
  };
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  if (solver.info() != Eigen::Success) throw unsolvable();

  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, count);
  for (int v = 0; v < n; ++v)
    for (int b : sources[v])
      rhs(v, b) += (mass[v] > 0 ? mass[v] * heat[v] : 1.0) / static_cast<double>(sources[v].size());
  Eigen::MatrixXd w = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !w.allFinite()) throw unsolvable();
  for (int v = 0; v < n; ++v) {
    w.row(v) = w.row(v).cwiseMax(0.0);
    const double sum = w.row(v).sum();
    if (sum > 0) {
      w.row(v) /= sum;
    } else {  // nothing reached it: its nearest bone
      nearest_bones(v, false);
      w.row(v).setZero();
      for (int b : sources[v]) w(v, b) = 1.0 / static_cast<double>(sources[v].size());
    }
  }
  return w;
}

}  // namespace synopsis
