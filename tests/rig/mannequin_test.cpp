#include "rig/mannequin.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <numbers>

#include "motion/clip.h"
#include "rig/loft.h"
#include "rig/vertex_normals.h"
#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

struct Box {
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = Eigen::Vector3d::Constant(-1e300);
  void add(const Eigen::Vector3d& p) { low = low.cwiseMin(p), high = high.cwiseMax(p); }
};

Box joint_box(const WorldPose& pose) {
  Box b;
  for (const Eigen::Vector3d& p : pose.positions) b.add(p);
  for (const Eigen::Vector3d& p : pose.end_sites) b.add(p);
  return b;
}

// Every undirected edge is used by exactly two triangles, once in each direction: the surface is
// closed (watertight) and consistently wound.
void expect_closed_and_oriented(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  int bad = 0;
  for (const auto& [edge, count] : edges) {
    const auto back = edges.find({edge.second, edge.first});
    if (count != 1 || back == edges.end() || back->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0) << "edges not shared by exactly two opposite triangles";
}

double signed_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (const Eigen::Vector3i& t : mesh.triangles)
    v += mesh.positions[t[0]].cast<double>().dot(
        mesh.positions[t[1]].cast<double>().cross(mesh.positions[t[2]].cast<double>()));
  return v / 6;
}

// The generalised winding number at p: how many of the mesh's closed parts hold it.
double winding_number(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double sum = 0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.positions[t[0]].cast<double>() - p, b = mesh.positions[t[1]].cast<double>() - p,
                          c = mesh.positions[t[2]].cast<double>() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    sum += 2 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return sum / (4 * std::numbers::pi);
}

void expect_sane(const TriangleMesh& mesh, const std::string& what) {
  int bad_position = 0, bad_normal = 0, flat = 0;
  for (const Eigen::Vector3f& p : mesh.positions) bad_position += !p.allFinite();
  for (const Eigen::Vector3f& n : mesh.normals) bad_normal += !(std::abs(n.norm() - 1.0f) < 1e-4f);
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    flat += !((b - a).cross(c - a).norm() > 0);
  }
  EXPECT_EQ(bad_position, 0) << what;
  EXPECT_EQ(bad_normal, 0) << what;
  EXPECT_EQ(flat, 0) << what << ": triangles without area";
}

std::vector<std::string> every_clip() {
  std::vector<std::string> clips;
  for (const auto& e : fs::directory_iterator(testing::test_mocap("")))
    if (e.path().extension() == ".bvh" || e.path().extension() == ".amc") clips.push_back(e.path().string());
  std::sort(clips.begin(), clips.end());
  return clips;
}

TEST(Mannequin, FitsEveryDevelopmentClip) {
  const std::vector<std::string> clips = every_clip();
  ASSERT_GE(clips.size(), 10u);  // nine BVH files and the ASF/AMC pair
  for (const std::string& path : clips) {
    SCOPED_TRACE(path);
    const Clip clip = load_clip(path);
    const Rig rig = make_mannequin(clip.skeleton);
    ASSERT_TRUE(rig.valid());
    EXPECT_EQ(rig.joint_count(), clip.skeleton.joint_count());
    EXPECT_GE(rig.bind_mesh.triangle_count(), 10000);
    EXPECT_LE(rig.bind_mesh.triangle_count(), 40000);
    expect_sane(rig.bind_mesh, "bind");
    expect_closed_and_oriented(rig.bind_mesh);
    EXPECT_GT(signed_volume(rig.bind_mesh), 0);  // normals outward

    // The body covers the skeleton and reaches past it by about a limb's radius, no more.
    const WorldPose rest = rest_pose(clip.skeleton);
    const Box joints = joint_box(rest);
    Box mesh;
    for (const Eigen::Vector3f& p : rig.bind_mesh.positions) mesh.add(p.cast<double>());
    const double height = joints.high.y() - joints.low.y();
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(mesh.low[k], joints.low[k] + 0.005 * height) << k;
      EXPECT_GE(mesh.high[k], joints.high[k] - 0.005 * height) << k;
      EXPECT_GE(mesh.low[k], joints.low[k] - 0.12 * height) << k;
      EXPECT_LE(mesh.high[k], joints.high[k] + 0.12 * height) << k;
    }

    // The rest pose gives back the bind mesh; posed, it stays finite and around the skeleton.
    const TriangleMesh again = rig.pose(rest);
    double worst = 0;
    for (int v = 0; v < again.vertex_count(); ++v)
      worst = std::max(worst, static_cast<double>((again.positions[v] - rig.bind_mesh.positions[v]).norm()));
    EXPECT_LT(worst, 1e-5 * height);
    for (int frame : {1, clip.motion.frame_count / 2, clip.motion.frame_count - 1}) {
      const WorldPose pose = forward_kinematics(clip.skeleton, clip.motion, frame);
      const TriangleMesh posed = rig.pose(pose);
      expect_sane(posed, "frame " + std::to_string(frame));
      const Box around = joint_box(pose);
      int outside = 0;
      for (const Eigen::Vector3f& p : posed.positions)
        outside += ((p.cast<double>() - around.low).minCoeff() < -0.15 * height) ||
                   ((around.high - p.cast<double>()).minCoeff() < -0.15 * height);
      EXPECT_EQ(outside, 0) << "frame " << frame;
    }
  }
}

TEST(Mannequin, BlendsWeightsAcrossJoints) {
  const Clip clip = load_clip(testing::test_mocap("cmu_49_03_jump_up_down_hop_one_foot.bvh"));
  const Rig rig = make_mannequin(clip.skeleton);
  const int thigh = clip.skeleton.find("LeftUpLeg"), shin = clip.skeleton.find("LeftLeg");
  int shared = 0, most = 0;
  for (const VertexInfluences& in : rig.influences) {
    double a = 0, b = 0;
    int used = 0;
    for (int k = 0; k < kMaxInfluences; ++k) {
      a += in.joints[k] == thigh ? in.weights[k] : 0;
      b += in.joints[k] == shin ? in.weights[k] : 0;
      used += in.weights[k] > 0;
    }
    shared += a > 0.2 && b > 0.2;
    most = std::max(most, used);
  }
  EXPECT_GT(shared, 100) << "vertices blended between thigh and shin at the knee";
  EXPECT_LE(most, 2);
}

// Points on a shell around a bent joint, inside the ball both limb segments end in, are still
// inside the body: bending opens no gap.
TEST(Mannequin, BentJointsStayClosed) {
  const Clip clip = load_clip(testing::test_mocap("cmu_49_03_jump_up_down_hop_one_foot.bvh"));
  const Skeleton& s = clip.skeleton;
  const Rig rig = make_mannequin(s);
  const double height = joint_box(rest_pose(s)).high.y() - joint_box(rest_pose(s)).low.y();
  for (const char* name : {"LeftLeg", "RightForeArm"}) {
    SCOPED_TRACE(name);
    const int joint = s.find(name);
    Motion m(1, s.joint_count(), 1.0);
    for (int j = 0; j < s.joint_count(); ++j) m.translation(0, j) = s.offsets[j];
    const Eigen::Vector3d bone = s.offsets[joint + 1].normalized();
    const Eigen::Vector3d hinge = bone.cross(Eigen::Vector3d::UnitZ()).normalized();
    m.rotation(0, joint) = Eigen::Quaterniond(Eigen::AngleAxisd(2.0, hinge));  // 115 degrees
    const WorldPose pose = forward_kinematics(s, m, 0);
    const TriangleMesh posed = rig.pose(pose);
    const Eigen::Vector3d centre = pose.positions[joint];
    const double r = 0.02 * height;  // inside the smallest ball at an elbow or knee (2.5%)
    int outside = 0;
    for (int i = 0; i < 40; ++i) {
      const double z = 1 - 2 * (i + 0.5) / 40, phi = i * 2.39996;  // a Fibonacci sphere
      const Eigen::Vector3d d(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
      outside += winding_number(posed, centre + r * d) < 0.5;
    }
    EXPECT_EQ(outside, 0);
  }
}

TEST(Mannequin, ZeroLengthBonesMakeNoGarbage) {
  // A chain with links of zero length, a zero end site and a fan of coincident children.
  Skeleton s;
  s.names = {"root", "hub", "a", "b", "c", "tip"};
  s.parents = {-1, 0, 1, 1, 1, 4};
  s.offsets = {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d::Zero(),  Eigen::Vector3d(1, 0, 0),
               Eigen::Vector3d::Zero(),  Eigen::Vector3d(0, 2, 0), Eigen::Vector3d::Zero()};
  s.end_sites = {{5, Eigen::Vector3d::Zero()}, {3, Eigen::Vector3d(-1, -1, 0)}, {2, Eigen::Vector3d(1e-9, 0, 0)}};
  ASSERT_TRUE(s.valid());
  const Rig rig = make_mannequin(s);
  ASSERT_TRUE(rig.valid());
  EXPECT_GT(rig.bind_mesh.triangle_count(), 0);
  expect_sane(rig.bind_mesh, "bind");
  expect_closed_and_oriented(rig.bind_mesh);
}

TEST(Mannequin, OptionsScaleDetailAndGirth) {
  const Clip clip = load_clip(testing::test_mocap("cmu_02_01_walk.bvh"));
  const Rig normal = make_mannequin(clip.skeleton);
  const Rig fine = make_mannequin(clip.skeleton, {.detail = 2.0});
  const Rig thick = make_mannequin(clip.skeleton, {.girth = 1.3});
  EXPECT_GT(fine.bind_mesh.triangle_count(), 2 * normal.bind_mesh.triangle_count());
  EXPECT_GT(signed_volume(thick.bind_mesh), 1.4 * signed_volume(normal.bind_mesh));
}

TEST(Mannequin, ASkeletonWithoutExtentIsAnInputError) {
  Skeleton s;
  s.names = {"root", "child"};
  s.parents = {-1, 0};
  s.offsets = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  EXPECT_THROW(make_mannequin(s), InputError);
}

TEST(Loft, CapsuleIsTheHullOfItsBalls) {
  TriangleMesh mesh;
  std::vector<double> x;
  const Eigen::Vector3d a(1, 2, 3), b(1, 2, 7);
  append_loft(capsule_loft(a, b, 1.0, 0.5, Eigen::Vector3d::UnitX(), 1.0, 0.05), 32, &mesh, &x);
  compute_normals(&mesh);
  expect_closed_and_oriented(mesh);
  EXPECT_GT(signed_volume(mesh), 0);
  ASSERT_EQ(x.size(), mesh.positions.size());
  double lowest = 1e9, highest = -1e9;
  for (size_t v = 0; v < x.size(); ++v) {
    const Eigen::Vector3d p = mesh.positions[v].cast<double>();
    EXPECT_NEAR(x[v], (p - a).z(), 1e-5);  // the coordinate is the distance along a -> b
    // On the hull: at distance ra from a (cap), rb from b (cap), or between on the cone.
    const double da = (p - a).norm(), db = (p - b).norm();
    EXPECT_TRUE(std::abs(da - 1.0) < 1e-5 || std::abs(db - 0.5) < 1e-5 || (p - a).z() > 0) << v;
    EXPECT_LE(da, 4.5 + 1e-5);
    lowest = std::min(lowest, p.z()), highest = std::max(highest, p.z());
  }
  EXPECT_NEAR(lowest, 2.0, 1e-5);
  EXPECT_NEAR(highest, 7.5, 1e-5);
}

}  // namespace
}  // namespace synopsis
