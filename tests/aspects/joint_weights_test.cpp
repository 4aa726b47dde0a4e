#include "aspects/joint_weights.h"

#include <fstream>
#include <gtest/gtest.h>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

// root -> a (offset 0, coincident) -> b (offset 2) -> c (offset 4) -> end site 1.
// root -> d (offset 1) -> end site 1.
Skeleton chain() {
  Skeleton s;
  s.names = {"root", "a", "b", "c", "d"};
  s.parents = {-1, 0, 1, 2, 0};
  s.offsets = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {0, 2, 0}, {0, 4, 0}, {1, 0, 0}};
  s.end_sites = {{3, {0, 1, 0}}, {4, {1, 0, 0}}};
  return s;
}

TEST(JointWeights, PositionsWeighTheBoneEndingAtTheJoint) {
  const JointWeights w = joint_weights(chain());
  // Bone lengths 2, 4, 1: median 2.
  const auto& p = w[AspectKind::kPositions];
  EXPECT_DOUBLE_EQ(p[0], 1.0);  // the root
  EXPECT_DOUBLE_EQ(p[1], 0.0);  // sits on its parent
  EXPECT_DOUBLE_EQ(p[2], 1.0);
  EXPECT_DOUBLE_EQ(p[3], 1.0);  // capped
  EXPECT_DOUBLE_EQ(p[4], 0.5);
  EXPECT_EQ(w[AspectKind::kVelocities], p);
}

TEST(JointWeights, AnglesWeighTheReachBelowTheJoint) {
  const JointWeights w = joint_weights(chain());
  // Reach: c 1, b 5, a 7, d 1, root 7.
  const auto& a = w[AspectKind::kAngles];
  EXPECT_DOUBLE_EQ(a[0], 1.0);
  EXPECT_DOUBLE_EQ(a[1], 1.0);
  EXPECT_DOUBLE_EQ(a[2], 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(a[3], 1.0 / 7.0);
  EXPECT_DOUBLE_EQ(a[4], 1.0 / 7.0);
  EXPECT_EQ(w[AspectKind::kAngularSpeeds], a);
}

TEST(JointWeights, OverridesReplaceTheRulePerAspect) {
  JointWeightOverrides o;
  o.all["d"] = 3.0;
  o.per_aspect[static_cast<int>(AspectKind::kAngles)]["d"] = 0.25;
  const JointWeights w = joint_weights(chain(), o);
  EXPECT_DOUBLE_EQ(w[AspectKind::kPositions][4], 3.0);
  EXPECT_DOUBLE_EQ(w[AspectKind::kAngles][4], 0.25);
  EXPECT_DOUBLE_EQ(w[AspectKind::kAngularSpeeds][4], 3.0);
}

TEST(JointWeights, AStarStandsForEveryJoint) {
  JointWeightOverrides o;
  o.per_aspect[static_cast<int>(AspectKind::kVelocities)]["*"] = 0.0;
  o.per_aspect[static_cast<int>(AspectKind::kVelocities)]["d"] = 2.0;
  const JointWeights w = joint_weights(chain(), o);
  EXPECT_EQ(w[AspectKind::kVelocities], (std::vector<double>{0, 0, 0, 0, 2.0}));
  EXPECT_DOUBLE_EQ(w[AspectKind::kPositions][0], 1.0);
}

TEST(JointWeights, AnOverrideNamingNoJointIsAnInputError) {
  JointWeightOverrides o;
  o.all["elbow"] = 1.0;
  EXPECT_THROW(joint_weights(chain(), o), InputError);
}

TEST(JointWeights, ReadsTheJsonFormat) {
  const auto dir = testing::scratch_dir("weights");
  const std::string path = (dir / "w.json").string();
  std::ofstream(path) << R"({"d": 2, "angles": {"b": 0.5}})";
  const JointWeightOverrides o = read_joint_weight_overrides(path);
  EXPECT_DOUBLE_EQ(o.all.at("d"), 2.0);
  EXPECT_DOUBLE_EQ(o.per_aspect[static_cast<int>(AspectKind::kAngles)].at("b"), 0.5);
}

TEST(JointWeights, RejectsMalformedFiles) {
  const auto dir = testing::scratch_dir("weights_bad");
  const auto expect_error = [&](const std::string& text, const std::string& words) {
    const std::string path = (dir / "w.json").string();
    std::ofstream(path) << text;
    try {
      read_joint_weight_overrides(path);
      FAIL() << "accepted " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expect_error("{", "not valid JSON");
  expect_error("[1, 2]", "expected a JSON object");
  expect_error(R"({"a": -1})", "/a: expected a number in [0, 1000000]");
  expect_error(R"({"a": "heavy"})", "/a: expected a number in [0, 1000000]");
  expect_error(R"({"a": null})", "/a: expected a weight");
  expect_error(R"({"angles": {"a": 1e9}})", "/angles/a: expected a number in [0, 1000000]");
  expect_error(R"({"speed": {"a": 1}})", "/speed: expected a joint weight, or an object named positions");
}

}  // namespace
}  // namespace synopsis
