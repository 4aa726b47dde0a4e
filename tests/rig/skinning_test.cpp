#include "rig/skinning.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

#include "rig/loft.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

constexpr double kPi = std::numbers::pi;

double smooth(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// shoulder (root) -> elbow at x = 1 -> wrist at x = 2, fingertip end site at x = 3.
Skeleton arm() {
  Skeleton s;
  s.names = {"shoulder", "elbow", "wrist"};
  s.parents = {-1, 0, 1};
  s.offsets = {Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 0, 0)};
  s.end_sites = {{2, Eigen::Vector3d(1, 0, 0)}};
  return s;
}

constexpr double kRadius = 0.2;

// A tube of radius 0.2 along the arm, weighted by x: shoulder, blending into the elbow over
// [0.8, 1.2], elbow, blending into the wrist over [1.8, 2.2], wrist.
Rig arm_rig() {
  TriangleMesh mesh;
  std::vector<double> x;
  append_loft(capsule_loft({0, 0, 0}, {3, 0, 0}, kRadius, kRadius, Eigen::Vector3d::UnitY(), 1.0, 0.05), 24, &mesh, &x);
  std::vector<VertexInfluences> influences;
  for (double c : x) {
    const double elbow = smooth((c - 0.8) / 0.4), wrist = smooth((c - 1.8) / 0.4);
    std::vector<std::pair<int, double>> w;
    if (1 - elbow > 0) w.emplace_back(0, 1 - elbow);
    if (elbow - wrist > 0) w.emplace_back(1, elbow - wrist);
    if (wrist > 0) w.emplace_back(2, wrist);
    influences.push_back(strongest_influences(w));
  }
  return make_rig(mesh, influences, rest_pose(arm()));
}

Motion rest_motion(const Skeleton& s) {
  Motion m(1, s.joint_count(), 1.0);
  for (int j = 0; j < s.joint_count(); ++j) m.translation(0, j) = s.offsets[j];
  return m;
}

Eigen::Quaterniond turn(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

float weight_on(const VertexInfluences& in, int joint) {
  float w = 0;
  for (int k = 0; k < kMaxInfluences; ++k)
    if (in.joints[k] == joint) w += in.weights[k];
  return w;
}

TEST(Skinning, RestPoseReproducesTheBindMesh) {
  const Rig rig = arm_rig();
  const TriangleMesh posed = rig.pose(rest_pose(arm()));
  ASSERT_EQ(posed.vertex_count(), rig.bind_mesh.vertex_count());
  EXPECT_EQ(posed.triangles, rig.bind_mesh.triangles);
  for (int v = 0; v < posed.vertex_count(); ++v) {
    EXPECT_LT((posed.positions[v] - rig.bind_mesh.positions[v]).norm(), 1e-5 * 3) << v;
    EXPECT_LT((posed.normals[v] - rig.bind_mesh.normals[v]).norm(), 1e-5) << v;
  }
}

TEST(Skinning, TurningABoneMovesOnlyWhatItInfluences) {
  const Skeleton s = arm();
  const Rig rig = arm_rig();
  Motion m = rest_motion(s);
  m.rotation(0, 1) = turn(1.0, {0, 0, 1});
  const WorldPose pose = forward_kinematics(s, m, 0);
  const TriangleMesh posed = rig.pose(pose);
  int still = 0, rigid = 0;
  for (int v = 0; v < posed.vertex_count(); ++v) {
    const VertexInfluences& in = rig.influences[v];
    const Eigen::Vector3f& before = rig.bind_mesh.positions[v];
    if (weight_on(in, 1) == 0 && weight_on(in, 2) == 0) {
      EXPECT_EQ(posed.positions[v], before) << v;  // exactly: the shoulder did not move
      ++still;
    } else if (weight_on(in, 1) == 1) {
      // Carried rigidly by the elbow: its distance to the elbow joint is kept.
      const Eigen::Vector3f elbow(1, 0, 0);
      EXPECT_NEAR((posed.positions[v] - elbow).norm(), (before - elbow).norm(), 1e-5) << v;
      EXPECT_GT((posed.positions[v] - before).norm(), 1e-3) << v;
      ++rigid;
    }
  }
  EXPECT_GT(still, 100);
  EXPECT_GT(rigid, 100);
}

TEST(Skinning, RigidRootMotionMovesEveryVertexRigidly) {
  const Skeleton s = arm();
  const Rig rig = arm_rig();
  Motion m = rest_motion(s);
  const Eigen::Quaterniond r = turn(2.0, {1, 2, 3});
  const Eigen::Vector3d t(5, -2, 7);
  m.translation(0, 0) = t;
  m.rotation(0, 0) = r;
  const TriangleMesh posed = rig.pose(forward_kinematics(s, m, 0));
  for (int v = 0; v < posed.vertex_count(); ++v) {
    const Eigen::Vector3d expected = r * rig.bind_mesh.positions[v].cast<double>() + t;
    EXPECT_LT((posed.positions[v].cast<double>() - expected).norm(), 1e-5) << v;
    const Eigen::Vector3d normal = r * rig.bind_mesh.normals[v].cast<double>();
    EXPECT_LT((posed.normals[v].cast<double>() - normal).norm(), 1e-4) << v;
  }
}

TEST(Skinning, InfluencesAreAtMostFourNonNegativeAndSumToOne) {
  const Rig rig = arm_rig();
  EXPECT_TRUE(rig.valid());
  const VertexInfluences in = strongest_influences({{3, 0.1}, {1, 0.4}, {7, 0.05}, {2, 0.2}, {5, 0.25}});
  EXPECT_EQ(in.joints, (std::array<int, 4>{1, 5, 2, 3}));
  EXPECT_NEAR(in.weights[0], 0.4 / 0.95, 1e-6);
  EXPECT_NEAR(in.weights[3], 0.1 / 0.95, 1e-6);
  EXPECT_FLOAT_EQ(in.weights[0] + in.weights[1] + in.weights[2] + in.weights[3], 1.0f);
  const VertexInfluences one = strongest_influences({{4, 2.0}});
  EXPECT_EQ(one.joints[0], 4);
  EXPECT_EQ(one.weights[0], 1.0f);
  EXPECT_EQ(one.weights[1], 0.0f);
}

// The ring of vertices at the elbow (weighted half and half) under a twist about the bone.
double mean_ring_radius(const TriangleMesh& mesh, const Rig& rig, double x) {
  double sum = 0;
  int count = 0;
  for (int v = 0; v < mesh.vertex_count(); ++v)
    if (std::abs(rig.bind_mesh.positions[v].x() - x) < 1e-4 &&
        rig.bind_mesh.positions[v].tail<2>().norm() > 0.5 * kRadius) {
      sum += mesh.positions[v].cast<double>().tail<2>().norm();  // distance from the x axis
      ++count;
    }
  EXPECT_GT(count, 0);
  return sum / count;
}

TEST(Skinning, DualQuaternionsKeepATwistedJointsCrossSection) {
  const Skeleton s = arm();
  const Rig rig = arm_rig();
  for (double degrees : {90.0, 150.0}) {
    Motion m = rest_motion(s);
    m.rotation(0, 1) = turn(degrees * kPi / 180, {1, 0, 0});  // twist about the forearm
    const TriangleMesh posed = rig.pose(forward_kinematics(s, m, 0));
    // Find a ring near x = 1, where the weights are half and half.
    double ring_x = 0, best = 1;
    for (int v = 0; v < rig.bind_mesh.vertex_count(); ++v) {
      const double d = std::abs(rig.bind_mesh.positions[v].x() - 1.0);
      if (d < best) best = d, ring_x = rig.bind_mesh.positions[v].x();
    }
    const double r = mean_ring_radius(posed, rig, ring_x);
    EXPECT_GT(r, 0.98 * kRadius) << degrees;
    // Linear blending would have shrunk it to cos(theta / 2): 71% at 90 degrees, 26% at 150.
    const double lbs = kRadius * std::cos(degrees * kPi / 360);
    EXPECT_LT(lbs, 0.8 * kRadius);
  }
}

TEST(Skinning, DualQuaternionsKeepABentJointsThickness) {
  const Skeleton s = arm();
  const Rig rig = arm_rig();
  Motion m = rest_motion(s);
  m.rotation(0, 1) = turn(kPi / 2, {0, 0, 1});
  const TriangleMesh posed = rig.pose(forward_kinematics(s, m, 0));
  // The ring at the elbow is weighted about half and half. Blended as dual quaternions it turns
  // rigidly about the joint and keeps its distance from it; linear blending would pull the
  // points in the bending plane to cos(45 degrees) = 71% of it.
  const Eigen::Vector3f elbow(1, 0, 0);
  int ring = 0;
  for (int v = 0; v < posed.vertex_count(); ++v) {
    const Eigen::Vector3f& before = rig.bind_mesh.positions[v];
    if (std::abs(before.x() - 1.0f) > 0.03f) continue;
    EXPECT_NEAR((posed.positions[v] - elbow).norm(), (before - elbow).norm(), 1e-5) << v;
    ++ring;
  }
  EXPECT_GT(ring, 20);
}

TEST(Skinning, OppositeQuaternionSignsGiveTheSamePose) {
  const Skeleton s = arm();
  const Rig rig = arm_rig();
  Motion a = rest_motion(s), b = rest_motion(s);
  a.rotation(0, 1) = turn(2.5, {0, 1, 1});
  b.rotation(0, 1) = Eigen::Quaterniond(-a.rotation(0, 1).coeffs());
  a.rotation(0, 2) = turn(-1.0, {1, 0, 0});
  b.rotation(0, 2) = a.rotation(0, 2);
  const TriangleMesh pa = rig.pose(forward_kinematics(s, a, 0));
  const TriangleMesh pb = rig.pose(forward_kinematics(s, b, 0));
  for (int v = 0; v < pa.vertex_count(); ++v) EXPECT_LT((pa.positions[v] - pb.positions[v]).norm(), 1e-5) << v;
}

TEST(Skinning, PoseFramesMatchesPoseAndIgnoresTheThreadCount) {
  const Skeleton s = arm();
  const Rig rig = arm_rig();
  Motion m(5, 3, 0.1);
  for (int f = 0; f < 5; ++f) {
    for (int j = 0; j < 3; ++j) m.translation(f, j) = s.offsets[j];
    m.rotation(f, 1) = turn(0.3 * f, {0, 0, 1});
    m.rotation(f, 2) = turn(-0.2 * f, {0, 1, 0});
  }
  const std::vector<int> frames = {4, 0, 2, 3, 1};
  set_thread_count(1);
  const std::vector<TriangleMesh> one = pose_frames(rig, s, m, frames);
  set_thread_count(2);
  const std::vector<TriangleMesh> two = pose_frames(rig, s, m, frames);
  set_thread_count(0);
  ASSERT_EQ(one.size(), frames.size());
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(one[i].positions, two[i].positions);
    EXPECT_EQ(one[i].normals, two[i].normals);
    const TriangleMesh single = rig.pose(forward_kinematics(s, m, frames[i]));
    EXPECT_EQ(single.positions, one[i].positions);
    EXPECT_EQ(single.normals, one[i].normals);
  }
}

TEST(Skinning, PoseReusesTheOutputMesh) {
  const Skeleton s = arm();
  const Rig rig = arm_rig();
  TriangleMesh out;
  out.positions.assign(3, Eigen::Vector3f::Zero());  // stale content of another size
  rig.pose(rest_pose(s), &out);
  EXPECT_EQ(out.vertex_count(), rig.bind_mesh.vertex_count());
  EXPECT_EQ(out.normals.size(), out.positions.size());
  EXPECT_EQ(out.triangles, rig.bind_mesh.triangles);
}

}  // namespace
}  // namespace synopsis
