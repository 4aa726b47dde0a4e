#include "rig/obj_rig.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "motion/clip.h"
#include "rig/bone_heat.h"
#include "rig/bones.h"
#include "rig/obj_mesh.h"
#include "test_paths.h"
#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

fs::path mesh_file() { return testing::source_path("scenes/meshes/makehuman_hm08_body_apose.obj"); }
fs::path points_file() { return testing::source_path("scenes/meshes/makehuman_hm08_joint_centroids.txt"); }
fs::path map_file() { return testing::source_path("scenes/rigs/makehuman_cmu.json"); }

// One binding shared by the tests that only look at it (binding takes a fraction of a second).
struct Bound {
  Clip clip;
  Rig rig;
  ObjBindReport report;
  double height = 0;
};

const Bound& bound() {
  static const Bound b = [] {
    Bound out;
    out.clip = load_clip(testing::test_mocap("cmu_49_03_jump_up_down_hop_one_foot.bvh"));
    out.rig = bind_obj_mesh(mesh_file(), out.clip.skeleton, {map_file()}, &out.report);
    const WorldPose rest = rest_pose(out.clip.skeleton);
    double low = 1e300, high = -1e300;
    for (const Eigen::Vector3d& p : rest.positions) low = std::min(low, p.y()), high = std::max(high, p.y());
    for (const Eigen::Vector3d& p : rest.end_sites) low = std::min(low, p.y()), high = std::max(high, p.y());
    out.height = high - low;
    return out;
  }();
  return b;
}

double weight_on(const VertexInfluences& in, int joint) {
  double w = 0;
  for (int k = 0; k < kMaxInfluences; ++k) w += in.joints[k] == joint ? in.weights[k] : 0;
  return w;
}

double to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

TEST(ObjRig, BindsMakeHumanToACmuSkeleton) {
  const Bound& b = bound();
  ASSERT_TRUE(b.rig.valid());
  EXPECT_EQ(b.rig.bind_mesh.vertex_count(), 13380);
  EXPECT_EQ(b.rig.bind_mesh.triangle_count(), 2 * 13378);  // quads, triangulated
  EXPECT_EQ(b.rig.joint_count(), b.clip.skeleton.joint_count());
  // 16.7 dm of mesh onto a 1.4-1.6 m skeleton of 0.05644 m units: 1.4-1.7 units a decimetre.
  EXPECT_GT(b.report.scale, 1.3);
  EXPECT_LT(b.report.scale, 1.8);
}

// Where a joint sits in the bind pose, from its inverse bind transform.
Eigen::Vector3d bind_position(const Rig& rig, int joint) {
  const InverseBind& ib = rig.inverse_bind[joint];
  return -(ib.rotation.conjugate() * ib.translation);
}

TEST(ObjRig, TheMeshKneeLandsOnTheSkeletonKnee) {
  const Bound& b = bound();
  const Skeleton& s = b.clip.skeleton;
  for (const char* name : {"LeftLeg", "RightLeg", "LeftFoot", "LeftForeArm", "Head"}) {
    SCOPED_TRACE(name);
    const int j = s.find(name);
    const Eigen::Vector3d joint = bind_position(b.rig, j);
    // Scaled and placed, the mesh's own reference point is already near the joint (the rest
    // is the difference in proportions, which binding then fits away)...
    EXPECT_LT((b.report.reference_points[j] - joint).norm(), 0.08 * b.height);
    // ...and in the bound mesh the joint lies inside the limb, about a limb's radius from the
    // skin all round: its nearest vertices are no closer than 1% of the height, and there are
    // vertices on both sides of it in every direction across the limb.
    double nearest = 1e300;
    int around[6] = {0, 0, 0, 0, 0, 0};
    for (const Eigen::Vector3f& p : b.rig.bind_mesh.positions) {
      const Eigen::Vector3d d = p.cast<double>() - joint;
      nearest = std::min(nearest, d.norm());
      if (d.norm() < 0.06 * b.height)
        for (int k = 0; k < 3; ++k) around[2 * k + (d[k] > 0)] += std::abs(d[k]) > 0.5 * d.norm();
    }
    EXPECT_GT(nearest, 0.01 * b.height);
    EXPECT_LT(nearest, 0.05 * b.height);
    const int across = std::string(name) == "Head" ? 0 : 1;  // the y axis runs along a limb here
    for (int k = 0; k < 3; ++k) {
      if (k == across) continue;
      EXPECT_GT(std::min(around[2 * k], around[2 * k + 1]), 0) << "axis " << k;
    }
  }
}

TEST(ObjRig, DoesNotDependOnTheThreadCount) {
  const Bound& b = bound();
  set_thread_count(1);
  const Rig one = bind_obj_mesh(mesh_file(), b.clip.skeleton, {map_file()});
  set_thread_count(0);
  EXPECT_EQ(one.bind_mesh.positions, b.rig.bind_mesh.positions);
  EXPECT_EQ(one.bind_mesh.normals, b.rig.bind_mesh.normals);
  ASSERT_EQ(one.influences.size(), b.rig.influences.size());
  for (size_t v = 0; v < one.influences.size(); ++v) {
    EXPECT_EQ(one.influences[v].joints, b.rig.influences[v].joints) << v;
    EXPECT_EQ(one.influences[v].weights, b.rig.influences[v].weights) << v;
  }
}

TEST(ObjRig, TheBindPoseGivesBackTheBindMesh) {
  const Bound& b = bound();
  WorldPose bind;
  for (const InverseBind& ib : b.rig.inverse_bind) {
    bind.orientations.push_back(ib.rotation.conjugate());
    bind.positions.push_back(-(ib.rotation.conjugate() * ib.translation));
  }
  const TriangleMesh posed = b.rig.pose(bind);
  double worst = 0;
  for (int v = 0; v < posed.vertex_count(); ++v)
    worst = std::max(worst, static_cast<double>((posed.positions[v] - b.rig.bind_mesh.positions[v]).norm()));
  EXPECT_LT(worst, 1e-5 * b.height);
}

TEST(ObjRig, PosingKeepsTheSkinOnItsBones) {
  const Bound& b = bound();
  const Skeleton& s = b.clip.skeleton;
  for (int frame : {1, 150, 1144}) {
    SCOPED_TRACE(frame);
    const WorldPose pose = forward_kinematics(s, b.clip.motion, frame);
    const TriangleMesh posed = b.rig.pose(pose);
    const std::vector<Bone> bones = skeleton_bones(s, pose);
    // The bones a joint moves: its own, and those whose first half it owns.
    std::vector<std::vector<int>> moved(s.joint_count());
    for (size_t i = 0; i < bones.size(); ++i) {
      moved[bones[i].joint].push_back(static_cast<int>(i));
      if (bones[i].owner >= 0) moved[bones[i].owner].push_back(static_cast<int>(i));
    }
    int far = 0;
    for (int v = 0; v < posed.vertex_count(); ++v) {
      const int j = b.rig.influences[v].joints[0];
      double d = 1e300;
      for (int i : moved[j])
        d = std::min(d, to_segment(posed.positions[v].cast<double>(), bones[i].start, bones[i].end));
      far += d > 0.12 * b.height;
    }
    EXPECT_EQ(far, 0) << "vertices more than 12% of the height from their strongest joint's bones";
  }
}

TEST(ObjRig, ArmsDoNotPullTheTorsoNorThighsEachOther) {
  const Bound& b = bound();
  const Skeleton& s = b.clip.skeleton;
  const Eigen::Vector3d hip = bind_position(b.rig, s.find("LeftUpLeg"));
  const Eigen::Vector3d shoulder = bind_position(b.rig, s.find("LeftArm"));
  const std::vector<int> arms = {s.find("LeftArm"),  s.find("LeftForeArm"),  s.find("LeftHand"),
                                 s.find("RightArm"), s.find("RightForeArm"), s.find("RightHand")};
  int torso = 0, pulled = 0;
  for (int v = 0; v < b.rig.bind_mesh.vertex_count(); ++v) {
    const Eigen::Vector3d p = b.rig.bind_mesh.positions[v].cast<double>();
    // The trunk from just above the hip joints to below the armpits, within 60% of the
    // shoulders' width: skin no arm should move.
    const double up = (p.y() - hip.y()) / (shoulder.y() - hip.y());
    if (up < 0.1 || up > 0.7 || std::abs(p.x()) > 0.6 * std::abs(shoulder.x())) continue;
    ++torso;
    double w = 0;
    for (int arm : arms) w += weight_on(b.rig.influences[v], arm);
    pulled += w > 0;
  }
  EXPECT_GT(torso, 300);
  EXPECT_EQ(pulled, 0) << "trunk vertices moved by an arm";

  const int thigh_l = s.find("LeftUpLeg"), thigh_r = s.find("RightUpLeg");
  const int shin_l = s.find("LeftLeg"), shin_r = s.find("RightLeg");
  int inner = 0, sticky = 0, dragged = 0;
  for (int v = 0; v < b.rig.bind_mesh.vertex_count(); ++v) {
    const VertexInfluences& in = b.rig.influences[v];
    const double left = weight_on(in, thigh_l) + weight_on(in, shin_l);
    const double right = weight_on(in, thigh_r) + weight_on(in, shin_r);
    // A hand's breadth below the crotch the legs are apart: each thigh follows its own leg.
    if (b.rig.bind_mesh.positions[v].y() < hip.y() - 0.1 * b.height) {
      ++inner;
      sticky += std::min(left, right) > 0.01;
    }
    // At the crotch the pelvis carries most; a leg's own skin takes little from the other leg.
    dragged += std::max(left, right) > 0.5 && std::min(left, right) > 0.2;
  }
  EXPECT_GT(inner, 3000);
  EXPECT_EQ(sticky, 0) << "thigh vertices moved more than 1% by the other leg";
  EXPECT_EQ(dragged, 0) << "leg vertices moved more than 20% by the other leg";
}

// ---- Bad input

class BadObjInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::scratch_dir("obj_rig_bad");
    std::ifstream in(map_file());
    map_ = nlohmann::json::parse(in);
    map_["reference_points"] = points_file().string();
    skeleton_ = load_clip(testing::test_mocap("cmu_02_01_walk.bvh")).skeleton;
  }
  fs::path write_map() {
    const fs::path p = dir_ / "map.json";
    std::ofstream(p) << map_.dump(2);
    return p;
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // The InputError message, or "" when none is thrown.
  std::string error(const fs::path& obj, const fs::path& map) {
    try {
      bind_obj_mesh(obj, skeleton_, {map});
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
  nlohmann::json map_;
  Skeleton skeleton_;
};

TEST_F(BadObjInput, TheGoodMapBinds) { EXPECT_EQ(error(mesh_file(), write_map()), ""); }

TEST_F(BadObjInput, MissingFiles) {
  EXPECT_NE(error(dir_ / "nowhere.obj", write_map()).find("nowhere.obj"), std::string::npos);
  EXPECT_NE(error(mesh_file(), dir_ / "nomap.json").find("nomap.json"), std::string::npos);
  map_["reference_points"] = (dir_ / "nopoints.txt").string();
  EXPECT_NE(error(mesh_file(), write_map()).find("nopoints.txt"), std::string::npos);
}

TEST_F(BadObjInput, MalformedObj) {
  const fs::path map = write_map();
  const std::string out_of_range = error(write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"), map);
  EXPECT_NE(out_of_range.find("range.obj"), std::string::npos) << out_of_range;
  const std::string faceless = error(write("faceless.obj", "v 0 0 0\nv 1 0 0\n"), map);
  EXPECT_NE(faceless.find("no faces"), std::string::npos) << faceless;
}

TEST_F(BadObjInput, AMeshThatDoesNotFitItsMapIsRefusedNamingTheJointsWithNoVertexNear) {
  const std::string e = error(write("triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), write_map());
  EXPECT_EQ(e.rfind((dir_ / "triangle.obj").string() + ": the mesh does not fit the joint map ", 0), 0u) << e;
  EXPECT_NE(e.find(" of the 31 joints have no vertex near their reference points"), std::string::npos) << e;
  EXPECT_NE(e.find("'LeftFoot'"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line";
}

TEST(ObjMesh, FacesAreCountedBeforeTinyObjLoaderReadsThem) {
  std::string vertices;
  for (int i = 0; i < 300; ++i) vertices += "v " + std::to_string(i) + " " + std::to_string(i * i % 7) + " 0\n";
  const auto face = [](int corners) {
    std::string f = "f";
    for (int i = 1; i <= corners; ++i) f.append(" ").append(std::to_string(i));  // not " " + s: GCC 12 -Wrestrict
    return f + "\n";
  };
  EXPECT_EQ(parse_obj_mesh("m.obj", vertices + face(4) + face(255)).triangle_count(), 2 + 253);
  try {
    parse_obj_mesh("m.obj", vertices + face(3) + face(256));
    FAIL() << "a 256-corner face was read";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "m.obj:302: a face of 256 corners; expected at most 255");
  }
}

// Found by fuzzing: tinyobjloader turns a skin-weight line's joint into an int unchecked.
TEST(ObjMesh, SkinWeightLinesAreSkipped) {
  const TriangleMesh mesh =
      parse_obj_mesh("m.obj", "v 0 0 0\nv 1 0 0\nvw 3 2e38\nv 0 1 0\n  vw 1 0 1 1e380\nf 1 2 3\n");
  EXPECT_EQ(mesh.vertex_count(), 3);
  EXPECT_EQ(mesh.triangle_count(), 1);
}

// Found by fuzzing: two parts of a mesh joined only by a triangle without area. The diffusion sees
// them apart, so each must get heat of its own, or the system is singular.
TEST(BoneHeat, PartsJoinedOnlyByADegenerateTriangleAreWeightedApart) {
  TriangleMesh mesh = parse_obj_mesh("m.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\n"    // part A
                                     "v 5 0 0\nv 6 0 0\nv 5 1 0\n"    // part B, no bone near
                                     "v 1 0 0\n"                      // on A's vertex 2
                                     "f 1 2 3\nf 4 6 5\nf 2 7 4\n");  // B faces away; 2, 7, 4: no area
  // Below A: A's skin sees the bones, B's (facing away) does not.
  const Eigen::MatrixXd w = bone_heat_weights(mesh, {{Eigen::Vector3d(0.2, 0.2, -2), Eigen::Vector3d(0.2, 0.2, -1)},
                                                     {Eigen::Vector3d(0.3, 0.3, -2), Eigen::Vector3d(0.3, 0.3, -1.5)}});
  ASSERT_TRUE(w.allFinite());
  for (int v = 0; v < mesh.vertex_count(); ++v) EXPECT_NEAR(w.row(v).sum(), 1.0, 1e-9) << v;
}

TEST_F(BadObjInput, MalformedMap) {
  const std::string json = error(mesh_file(), write("broken.json", "{\"joints\": "));
  EXPECT_NE(json.find("broken.json"), std::string::npos);
  EXPECT_NE(json.find("JSON"), std::string::npos);
  map_["extra"] = 1;
  EXPECT_NE(error(mesh_file(), write_map()).find("/extra: unknown key"), std::string::npos);
}

TEST_F(BadObjInput, UnmappedJoint) {
  map_["joints"].erase("LeftFoot");
  const std::string e = error(mesh_file(), write_map());
  EXPECT_NE(e.find("map.json"), std::string::npos) << e;
  EXPECT_NE(e.find("'LeftFoot'"), std::string::npos) << e;
}

TEST_F(BadObjInput, MissingReferencePoint) {
  map_["joints"]["LeftLeg"] = "joint-l-nowhere";
  const std::string e = error(mesh_file(), write_map());
  EXPECT_NE(e.find("joint-l-nowhere"), std::string::npos) << e;
  EXPECT_NE(e.find("makehuman_hm08_joint_centroids.txt"), std::string::npos) << e;
}

TEST_F(BadObjInput, AJointTheSkeletonLacks) {
  map_["joints"]["LFingers"] = "joint-l-finger-3-1";  // the 2008 cgspeed name
  const std::string e = error(mesh_file(), write_map());
  EXPECT_NE(e.find("names 1 joint the skeleton lacks ('LFingers'): the map is for joints named like 'Head', "),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(", this clip's are 'Hips', "), std::string::npos) << e;
  map_["joints"].erase("LFingers");
  map_["end_sites"]["Tail"] = "joint-pelvis";
  EXPECT_NE(error(mesh_file(), write_map()).find("'Tail'"), std::string::npos);
}

TEST_F(BadObjInput, MapsThatContradictTheSkeleton) {
  map_["joints"]["LHipJoint"] = "joint-l-upper-leg";  // sits on Hips, so it must share its point
  EXPECT_NE(error(mesh_file(), write_map()).find("sits on 'Hips'"), std::string::npos);
  map_["joints"]["LHipJoint"] = map_["joints"]["Hips"];
  map_["joints"]["LeftLeg"] = map_["joints"]["LeftUpLeg"];  // a real bone onto one point
  EXPECT_NE(error(mesh_file(), write_map()).find("bone between them"), std::string::npos);
  map_["joints"]["LeftLeg"] = "joint-l-knee";
  map_["end_sites"]["LeftLeg"] = "joint-l-ankle";  // has no end site
  EXPECT_NE(error(mesh_file(), write_map()).find("0 end sites"), std::string::npos);
}

TEST_F(BadObjInput, MalformedReferencePoints) {
  map_["reference_points"] = write("points.txt", "# name x y z\njoint-pelvis 0 1\n").string();
  const std::string e = error(mesh_file(), write_map());
  EXPECT_NE(e.find("points.txt:2:"), std::string::npos) << e;
}

}  // namespace
}  // namespace synopsis
