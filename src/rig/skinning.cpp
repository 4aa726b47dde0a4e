#include "rig/skinning.h"

#include <algorithm>
#include <cmath>

#include "rig/dual_quaternion.h"
#include "rig/vertex_normals.h"
#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {

namespace {

std::vector<DualQuaternion> skin_transforms(const Rig& rig, const WorldPose& pose) {
  SYNOPSIS_CHECK(static_cast<int>(pose.positions.size()) == rig.joint_count());
  SYNOPSIS_CHECK_EQ(pose.orientations.size(), pose.positions.size());
  std::vector<DualQuaternion> out(rig.inverse_bind.size());
  for (size_t j = 0; j < out.size(); ++j) {
    const InverseBind& b = rig.inverse_bind[j];
    const Eigen::Quaterniond& o = pose.orientations[j];
    out[j] = DualQuaternion::rigid(o * b.rotation, pose.positions[j] + o * b.translation);
  }
  return out;
}

// Positions of [begin, end), and the bind normals turned by each vertex's blend (the fallback of
// normals_range).
void skin_range(const Rig& rig, const std::vector<DualQuaternion>& transforms, int begin, int end, TriangleMesh* out) {
  for (int v = begin; v < end; ++v) {
    const VertexInfluences& in = rig.influences[v];
    const DualQuaternion& reference = transforms[in.joints[0]];
    DualQuaternion sum = DualQuaternion::zero();
    for (int k = 0; k < kMaxInfluences && in.weights[k] > 0; ++k) {
      const DualQuaternion& t = transforms[in.joints[k]];
      sum.add(t.aligned_with(reference) * in.weights[k], t);
    }
    const DualQuaternion blend = sum.normalised();
    out->positions[v] = blend.transform_point(rig.bind_mesh.positions[v].cast<double>()).cast<float>();
    out->normals[v] = blend.rotate(rig.bind_mesh.normals[v].cast<double>()).normalized().cast<float>();
  }
}

void normals_range(const VertexFans& fans, int begin, int end, TriangleMesh* out) {
  for (int v = begin; v < end; ++v) {
    const Eigen::Vector3f n = fan_normal(*out, fans, v);
    if (!n.isZero()) out->normals[v] = n;
  }
}

void prepare(const Rig& rig, TriangleMesh* out) {
  SYNOPSIS_CHECK_EQ(rig.influences.size(), rig.bind_mesh.positions.size());
  out->positions.resize(rig.bind_mesh.positions.size());
  out->normals.resize(rig.bind_mesh.positions.size());
  out->triangles = rig.bind_mesh.triangles;
}

// One frame on the calling thread (pose_frames spreads frames over the threads instead).
void pose_serial(const Rig& rig, const VertexFans& fans, const WorldPose& pose, TriangleMesh* out) {
  const std::vector<DualQuaternion> transforms = skin_transforms(rig, pose);
  prepare(rig, out);
  skin_range(rig, transforms, 0, out->vertex_count(), out);
  normals_range(fans, 0, out->vertex_count(), out);
}

}  // namespace

void Rig::pose(const WorldPose& pose, TriangleMesh* out) const {
  const std::vector<DualQuaternion> transforms = skin_transforms(*this, pose);
  prepare(*this, out);
  const VertexFans fans = vertex_fans(bind_mesh);
  parallel_for(out->vertex_count(), [&](int begin, int end) { skin_range(*this, transforms, begin, end, out); });
  parallel_for(out->vertex_count(), [&](int begin, int end) { normals_range(fans, begin, end, out); });
}

TriangleMesh Rig::pose(const WorldPose& pose) const {
  TriangleMesh out;
  this->pose(pose, &out);
  return out;
}

bool Rig::valid() const {
  const size_t n = bind_mesh.positions.size();
  if (bind_mesh.normals.size() != n || influences.size() != n || inverse_bind.empty()) return false;
  for (const Eigen::Vector3i& t : bind_mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= static_cast<int>(n)) return false;
  for (const Eigen::Vector3f& normal : bind_mesh.normals)
    if (!(std::abs(normal.norm() - 1.0f) < 1e-4f)) return false;
  for (const VertexInfluences& in : influences) {
    double sum = 0;
    for (int k = 0; k < kMaxInfluences; ++k) {
      if (!(in.weights[k] >= 0) || in.joints[k] < 0 || in.joints[k] >= joint_count()) return false;
      sum += in.weights[k];
    }
    if (!(std::abs(sum - 1.0) <= 1e-5) || !(in.weights[0] > 0)) return false;
  }
  return true;
}

Rig make_rig(TriangleMesh bind_mesh, std::vector<VertexInfluences> influences, const WorldPose& bind_pose) {
  Rig rig;
  rig.bind_mesh = std::move(bind_mesh);
  compute_normals(&rig.bind_mesh);
  rig.influences = std::move(influences);
  rig.inverse_bind.resize(bind_pose.positions.size());
  for (size_t j = 0; j < bind_pose.positions.size(); ++j) {
    const Eigen::Quaterniond inverse = bind_pose.orientations[j].normalized().conjugate();
    rig.inverse_bind[j] = {inverse, -(inverse * bind_pose.positions[j])};
  }
  SYNOPSIS_CHECK(rig.valid());
  return rig;
}

VertexInfluences strongest_influences(std::vector<std::pair<int, double>> weights) {
  std::sort(weights.begin(), weights.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  const size_t kept = std::min<size_t>(weights.size(), kMaxInfluences);
  double sum = 0;
  for (size_t k = 0; k < kept; ++k) {
    SYNOPSIS_CHECK(weights[k].second >= 0);
    sum += weights[k].second;
  }
  SYNOPSIS_CHECK(sum > 0);
  VertexInfluences out;
  for (size_t k = 0; k < kept; ++k) {
    out.joints[k] = weights[k].first;
    out.weights[k] = static_cast<float>(weights[k].second / sum);
  }
  // Rounding to float can leave the sum a few ulps off 1; the largest weight absorbs it.
  float total = 0;
  for (size_t k = 1; k < kept; ++k) total += out.weights[k];
  out.weights[0] = 1.0f - total;
  return out;
}

std::vector<TriangleMesh> pose_frames(const Rig& rig, const Skeleton& skeleton, const Motion& motion,
                                      const std::vector<int>& frames) {
  std::vector<TriangleMesh> out(frames.size());
  const VertexFans fans = vertex_fans(rig.bind_mesh);
  const int count = static_cast<int>(frames.size());
  if (count < thread_count()) {  // too few frames to keep every thread busy: split the vertices
    for (int i = 0; i < count; ++i) rig.pose(forward_kinematics(skeleton, motion, frames[i]), &out[i]);
    return out;
  }
  parallel_for(count, [&](int begin, int end) {
    WorldPose pose;
    for (int i = begin; i < end; ++i) {
      forward_kinematics(skeleton, motion, frames[i], &pose);
      pose_serial(rig, fans, pose, &out[i]);
    }
  });
  return out;
}

}  // namespace synopsis
