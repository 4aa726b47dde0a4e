#include "motion/asf_amc.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <map>
#include <numbers>

#include "motion/bvh.h"
#include "motion/kinematics.h"
#include "test_paths.h"
#include "util/error.h"
#include "util/limits.h"

namespace synopsis {
namespace {

using ::testing::StartsWith;

constexpr double kDeg = std::numbers::pi / 180.0;

// root ── hip ── thigh (axis rotated 90° about z, so its rx turns about world y)
//     └─ spine
constexpr std::string_view kAsf = R"(# a three-bone skeleton
:version 1.10
:name test
:units
  mass 1.0
  length 0.45
  angle deg
:documentation
   free text: with a colon
:root
   order TX TY TZ RX RY RZ
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name hip
     direction 1 0 0
     length 2
     axis 0 0 0 XYZ
  end
  begin
     id 2
     name thigh
     direction 0 0 1
     length 3
     axis 0 0 90 XYZ
    dof rx ry rz
    limits (-160.0 20.0)
           (-70.0 70.0)
           (-60.0 70.0)
  end
  begin
     id 3
     name spine
     direction 0 1 0
     length 1
     axis 0 0 0 XYZ
    dof rx
    limits (-10.0 10.0)
  end
:hierarchy
  begin
    root hip spine
    hip thigh
  end
)";

constexpr std::string_view kAmc = R"(#!OML:ASF test.asf
:FULLY-SPECIFIED
:DEGREES
1
root 1 2 3 0 0 90
thigh 90 0 0
spine 0
2
root 1 2 4 0 0 0
thigh 0 0 0
spine 30
)";

std::string replaced(std::string_view text, std::string_view from, std::string_view to) {
  std::string s(text);
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

// "file:line:column" of byte `pos` of `text`, as the scanner reports it.
std::string where(const std::string& file, std::string_view text, size_t pos) {
  const size_t newline = pos == 0 ? std::string_view::npos : text.rfind('\n', pos - 1);
  const size_t line_start = newline == std::string_view::npos ? 0 : newline + 1;
  const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n');
  return file + ":" + std::to_string(line) + ":" + std::to_string(pos - line_start + 1);
}

// Where the first (or last) `needle` is.
std::string at(const std::string& file, std::string_view text, std::string_view needle, bool last = false) {
  const size_t pos = last ? text.rfind(needle) : text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return where(file, text, pos == std::string::npos ? 0 : pos);
}

std::string end_of(const std::string& file, std::string_view text) { return where(file, text, text.size()); }

long line_of(std::string_view text, std::string_view needle) {
  return 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find(needle)), '\n');
}

std::string error_of(std::string_view asf, std::string_view amc, double scale = 1.0) {
  try {
    parse_asf_amc(asf, "t.asf", amc, "t.amc", scale);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

Eigen::Quaterniond rotation(double degrees, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * kDeg, axis));
}

void expect_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected) {
  EXPECT_LT((actual - expected).norm(), 1e-12) << actual.transpose() << " vs " << expected.transpose();
}

void expect_near(const Eigen::Quaterniond& actual, const Eigen::Quaterniond& expected) {
  EXPECT_LT(actual.angularDistance(expected), 1e-12)
      << actual.coeffs().transpose() << " vs " << expected.coeffs().transpose();
}

TEST(AsfAmc, BonesBecomeJointsAtTheirStartDepthFirst) {
  const AsfAmcData data = parse_asf_amc(kAsf, "t.asf", kAmc, "t.amc");
  const Skeleton& s = data.skeleton;
  EXPECT_EQ(s.names, (std::vector<std::string>{"root", "hip", "thigh", "spine"}));
  EXPECT_EQ(s.parents, (std::vector<int>{-1, 0, 1, 0}));
  expect_near(s.offsets[1], Eigen::Vector3d::Zero());   // the root has no length
  expect_near(s.offsets[2], Eigen::Vector3d(2, 0, 0));  // hip's direction * length
  ASSERT_EQ(s.end_sites.size(), 2u);                    // the leaves: thigh and spine
  EXPECT_EQ(s.end_sites[0].joint, 2);
  expect_near(s.end_sites[0].offset, Eigen::Vector3d(0, 0, 3));
  EXPECT_EQ(s.end_sites[1].joint, 3);
  expect_near(s.end_sites[1].offset, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(data.motion.frame_count, 2);
  EXPECT_EQ(data.motion.joint_count, 4);
  EXPECT_DOUBLE_EQ(data.motion.frame_time, 1.0 / 120.0);
}

TEST(AsfAmc, RotationIsDofsConjugatedByTheBoneAxis) {
  const AsfAmcData data = parse_asf_amc(kAsf, "t.asf", kAmc, "t.amc");
  // thigh: C = Rz(90), M = Rx(90), so C M C^-1 turns 90° about C x = y.
  expect_near(data.motion.rotation(0, 2), rotation(90, Eigen::Vector3d::UnitY()));
  expect_near(data.motion.rotation(1, 3), rotation(30, Eigen::Vector3d::UnitX()));
  expect_near(data.motion.rotation(0, 1), Eigen::Quaterniond::Identity());  // hip has no dofs

  const WorldPose f1 = forward_kinematics(data.skeleton, data.motion, 0);
  expect_near(f1.positions[0], Eigen::Vector3d(1, 2, 3));
  expect_near(f1.positions[2], Eigen::Vector3d(1, 4, 3));  // root turned 90° about z: hip points +y
  expect_near(f1.end_sites[0], Eigen::Vector3d(1, 7, 3));  // Rz(90) Ry(90) (0 0 3)
  expect_near(f1.end_sites[1], Eigen::Vector3d(0, 2, 3));  // Rz(90) (0 1 0)
  const WorldPose f2 = forward_kinematics(data.skeleton, data.motion, 1);
  expect_near(f2.end_sites[0], Eigen::Vector3d(3, 2, 7));
  expect_near(f2.end_sites[1], Eigen::Vector3d(1, 2 + std::cos(30 * kDeg), 4 + std::sin(30 * kDeg)));
}

TEST(AsfAmc, DofsComposeInTheirListedOrder) {
  const std::string asf = replaced(kAsf, "dof rx ry rz", "dof rz rx");
  const std::string amc = replaced(replaced(kAmc, "thigh 90 0 0", "thigh 90 40"), "thigh 0 0 0", "thigh 0 0");
  const AsfAmcData data = parse_asf_amc(asf, "t.asf", amc, "t.amc");
  const Eigen::Quaterniond c = rotation(90, Eigen::Vector3d::UnitZ());
  const Eigen::Quaterniond m = rotation(40, Eigen::Vector3d::UnitX()) * rotation(90, Eigen::Vector3d::UnitZ());
  expect_near(data.motion.rotation(0, 2), c * m * c.conjugate());
}

TEST(AsfAmc, AxisOrderComposesLikeDofs) {
  // axis 90 0 90 ZYX applies z first: C = Rx(90) Rz(90); a dof rz then turns about C z = -y.
  const std::string asf = replaced(replaced(kAsf, "axis 0 0 90 XYZ", "axis 90 0 90 ZYX"), "dof rx ry rz", "dof rz");
  const std::string amc = replaced(replaced(kAmc, "thigh 90 0 0", "thigh 30"), "thigh 0 0 0", "thigh 0");
  const AsfAmcData data = parse_asf_amc(asf, "t.asf", amc, "t.amc");
  expect_near(data.motion.rotation(0, 2), rotation(-30, Eigen::Vector3d::UnitY()));
}

TEST(AsfAmc, RootChannelsFollowItsOrderAndAddToItsPosition) {
  const std::string asf = replaced(replaced(kAsf, "order TX TY TZ RX RY RZ", "order RX TX RY TY RZ TZ"),
                                   "position 0 0 0", "position 10 20 30");
  const std::string amc = replaced(kAmc, "root 1 2 3 0 0 90", "root 90 1 90 2 0 3");
  const AsfAmcData data = parse_asf_amc(asf, "t.asf", amc, "t.amc");
  expect_near(data.motion.translation(0, 0), Eigen::Vector3d(11, 22, 33));
  expect_near(data.motion.rotation(0, 0),
              rotation(90, Eigen::Vector3d::UnitY()) * rotation(90, Eigen::Vector3d::UnitX()));
  expect_near(data.skeleton.offsets[0], Eigen::Vector3d(10, 20, 30));
}

TEST(AsfAmc, ScaleMultipliesEveryLength) {
  const std::string asf = replaced(kAsf, "position 0 0 0", "position 0 0 1");
  const AsfAmcData data = parse_asf_amc(asf, "t.asf", kAmc, "t.amc", 0.5);
  expect_near(data.skeleton.offsets[2], Eigen::Vector3d(1, 0, 0));
  expect_near(data.skeleton.end_sites[0].offset, Eigen::Vector3d(0, 0, 1.5));
  expect_near(data.motion.translation(0, 0), Eigen::Vector3d(0.5, 1, 2));
  expect_near(data.motion.translation(0, 2), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(error_of(kAsf, kAmc, 0.0), "the length scale must be a positive finite number");
}

TEST(AsfAmc, AngleUnits) {
  const std::string asf =
      replaced(replaced(kAsf, "angle deg", "angle rad"), "axis 0 0 90 XYZ", "axis 0 0 1.5707963267948966 XYZ");
  // The AMC header's unit wins over the ASF's...
  expect_near(parse_asf_amc(asf, "t.asf", kAmc, "t.amc").motion.rotation(0, 2), rotation(90, Eigen::Vector3d::UnitY()));
  // ...which applies when the AMC does not say.
  const std::string amc = replaced(replaced(kAmc, ":DEGREES\n", ""), "spine 30", "spine 0.5");
  expect_near(parse_asf_amc(asf, "t.asf", amc, "t.amc").motion.rotation(1, 3),
              Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX())));
  const std::string radians = replaced(kAmc, ":DEGREES", ":RADIANS");
  expect_near(parse_asf_amc(kAsf, "t.asf", radians, "t.amc").motion.rotation(1, 3),
              Eigen::Quaterniond(Eigen::AngleAxisd(30, Eigen::Vector3d::UnitX())));
}

TEST(AsfAmc, BoneTranslationDofsMoveAlongTheAxisFrame) {
  const std::string asf = replaced(kAsf, "dof rx ry rz", "dof tx ty rx");
  const std::string amc = replaced(kAmc, "thigh 90 0 0", "thigh 1 0 0");
  const AsfAmcData data = parse_asf_amc(asf, "t.asf", amc, "t.amc");
  expect_near(data.motion.translation(0, 2), Eigen::Vector3d(2, 1, 0));  // offset + Rz(90) (1 0 0)
  expect_near(data.motion.translation(0, 3), Eigen::Vector3d::Zero());
}

TEST(AsfAmc, BonesWithoutDofsMayBeListedOrNot) {
  const std::string amc = replaced(kAmc, "spine 30", "hip\nspine 30");
  EXPECT_EQ(parse_asf_amc(kAsf, "t.asf", amc, "t.amc").motion.frame_count, 2);
}

TEST(AsfAmc, HierarchyMayNameAChildBeforeItsParentsLine) {
  const std::string asf = replaced(kAsf, "    root hip spine\n    hip thigh\n", "    hip thigh\n    root spine hip\n");
  const Skeleton s = parse_asf_amc(asf, "t.asf", kAmc, "t.amc").skeleton;
  EXPECT_EQ(s.names, (std::vector<std::string>{"root", "spine", "hip", "thigh"}));
  EXPECT_EQ(s.parents, (std::vector<int>{-1, 0, 0, 2}));
  EXPECT_TRUE(s.valid());
}

// `bones` bones below the root: a chain (each the child of the one before) or a fan (all children
// of the root), every bone 1 long along +Y.
std::string many_bones_asf(int bones, bool chain) {
  std::string asf = ":root\n order TX TY TZ RX RY RZ\n axis XYZ\n:bonedata\n";
  std::string hierarchy = ":hierarchy\nbegin\n";
  for (int b = 1; b <= bones; ++b) {
    const std::string bone = "bone" + std::to_string(b);
    asf += "begin\nname " + bone + "\ndirection 0 1 0\nlength 1\naxis 0 0 0 XYZ\nend\n";
    hierarchy += (chain && b > 1 ? "bone" + std::to_string(b - 1) : std::string("root")) + " " + bone + "\n";
  }
  return asf + hierarchy + "end\n";
}

// A chain as deep as the depth limit allows: nothing may recurse per level.
TEST(AsfAmc, DeepChain) {
  const int bones = static_cast<int>(limit(Limit::kDepth));
  const AsfAmcData data = parse_asf_amc(many_bones_asf(bones, true), "t.asf", "1\nroot 0 0 0 0 0 0\n", "t.amc");
  ASSERT_EQ(data.skeleton.joint_count(), bones + 1);
  EXPECT_EQ(data.skeleton.parents.back(), bones - 1);
  expect_near(forward_kinematics(data.skeleton, data.motion, 0).end_sites.at(0), Eigen::Vector3d(0, bones, 0));

  const std::string too_deep = many_bones_asf(bones + 1, true);
  EXPECT_EQ(error_of(too_deep, "1\n"), "t.asf:" + std::to_string(line_of(too_deep, ":hierarchy") + 1) + ": bone 'bone" +
                                           std::to_string(bones + 1) + "' is " + std::to_string(bones + 1) +
                                           " levels below the root: the limit is " + std::to_string(bones) +
                                           " (SYNOPSIS_MAX_DEPTH raises it)");
}

TEST(AsfAmc, TooManyBonesAreRefusedAtTheFirstOneTooMany) {
  const int joints = int_limit(Limit::kJoints);
  EXPECT_EQ(parse_asf_amc(many_bones_asf(joints - 1, false), "t.asf", "1\nroot 0 0 0 0 0 0\n", "t.amc")
                .skeleton.joint_count(),
            joints);
  const std::string too_many = many_bones_asf(joints, false);
  EXPECT_EQ(error_of(too_many, "1\n"), at("t.asf", too_many, "begin\nname bone" + std::to_string(joints) + "\n") +
                                           ": too many bones (with the root): the limit is " + std::to_string(joints) +
                                           " (SYNOPSIS_MAX_JOINTS raises it)");
}

// An AMC's frames are counted before any is stored: an endless clip is refused up front.
TEST(AsfAmc, TooManyFramesAreRefusedBeforeReading) {
  const std::string asf = many_bones_asf(1023, false);  // 1024 joints, only the root moves
  const std::int64_t frames = limit(Limit::kJointPoses) / 1024 + 1;
  std::string amc;
  for (std::int64_t f = 1; f <= frames; ++f) amc += std::to_string(f) + "\nroot 0 0 0 0 0 0\n";
  EXPECT_EQ(error_of(asf, amc), "t.amc: too many frames: " + std::to_string(frames) + " frames of 1024 joints are " +
                                    std::to_string(frames * 1024) + " joint poses: the limit is " +
                                    std::to_string(limit(Limit::kJointPoses)) +
                                    " (SYNOPSIS_MAX_JOINT_POSES raises it)");
}

TEST(AsfAmc, TruncatedAsf) {
  const std::string bone = std::string(kAsf.substr(0, kAsf.find("    dof rx ry rz")));
  EXPECT_EQ(error_of(bone, kAmc), end_of("t.asf", bone) + ": expected 'end' closing the bone begun at line " +
                                      std::to_string(line_of(kAsf, "name thigh") - 2) + ", found the end of the file");
  const std::string hierarchy = std::string(kAsf.substr(0, kAsf.rfind("  end")));
  EXPECT_EQ(error_of(hierarchy, kAmc),
            end_of("t.asf", hierarchy) + ": expected 'end' closing the :hierarchy begun at line " +
                std::to_string(line_of(kAsf, "root hip") - 1) + ", found the end of the file");
  const std::string limits = std::string(kAsf.substr(0, kAsf.find("70.0)\n  end")));
  EXPECT_EQ(error_of(limits, kAmc),
            end_of("t.asf", limits) + ": expected ')' closing the limit interval, found the end of the file");
  EXPECT_EQ(error_of("", kAmc), "t.asf:1:1: expected a :root section, found the end of the file");
}

TEST(AsfAmc, TruncatedAmc) {
  const std::string lines = std::string(kAmc.substr(0, kAmc.rfind("spine")));
  EXPECT_EQ(error_of(kAsf, lines),
            end_of("t.amc", lines) + ": expected a line for bone 'spine' in frame 2, found the end of the file");
  const std::string mid_line = std::string(kAmc.substr(0, kAmc.rfind(" 0\nspine")));
  EXPECT_EQ(error_of(kAsf, mid_line),
            at("t.amc", mid_line, "thigh", true) + ": expected 3 values for bone 'thigh' (rx ry rz), found 2");
  const std::string frame = replaced(kAmc, "thigh 90 0 0\n", "");
  EXPECT_EQ(error_of(kAsf, frame),
            at("t.amc", frame, "2\n") + ": expected a line for bone 'thigh' in frame 1, found '2'");
  const std::string header_only = std::string(kAmc.substr(0, kAmc.find("1\n")));
  EXPECT_EQ(error_of(kAsf, header_only), "t.amc:4:1: expected frame number 1, found the end of the file");
  EXPECT_EQ(error_of(kAsf, ""), "t.amc:1:1: expected frame number 1, found the end of the file");
}

TEST(AsfAmc, AmcLineErrors) {
  struct Case {
    std::string from, to, where, message;
  };
  const std::vector<Case> cases = {
      {"spine 0\n", "neck 0\n", "neck", "unknown bone 'neck': expected a bone of t.asf or a frame number"},
      {"thigh 90 0 0", "thigh 90 0 0 5", "5\n", "expected 3 values for bone 'thigh' (rx ry rz), found more: '5'"},
      {"thigh 90 0 0", "thigh 90", "thigh", "expected 3 values for bone 'thigh' (rx ry rz), found 1"},
      {"thigh 90 0 0", "thigh 90 abc 0", "abc",
       "expected thigh ry (a finite number of magnitude at most 1e6), found 'abc'"},
      {"thigh 90 0 0", "thigh 90 nan 0", "nan",
       "expected thigh ry (a finite number of magnitude at most 1e6), found 'nan'"},
      {"thigh 90 0 0", "thigh 90 0 -inf", "-inf",
       "expected thigh rz (a finite number of magnitude at most 1e6), found '-inf'"},
      {"thigh 90 0 0", "thigh 1e400 0 0", "1e400",
       "expected thigh rx (a finite number of magnitude at most 1e6), found '1e400'"},
      {"root 1 2 3", "root 1e9 2 3", "1e9", "expected root tx (a finite number of magnitude at most 1e6), found '1e9'"},
      {"spine 0\n", "spine 0\nspine 0\n", "spine 0\n2", "bone 'spine' appears twice in frame 1"},
      {"\n1\n", "\n0\n", "0\n", "expected frame number 1, found '0'"},
      {"\n2\n", "\n3\n", "3\n", "expected frame number 2, found '3'"},
      {"\n2\n", "\n2.0\n", "2.0", "expected frame number 2, found '2.0'"},
      {"\n2\n", "\n2 x\n", "x\n", "expected only the frame number on its line, found 'x'"},
      {"\n1\n", "\n", "root", "expected frame number 1, found 'root'"},
  };
  for (const Case& c : cases) {
    const std::string amc = replaced(kAmc, c.from, c.to);
    EXPECT_EQ(error_of(kAsf, amc), at("t.amc", amc, c.where) + ": " + c.message) << c.to;
  }
}

TEST(AsfAmc, AsfErrors) {
  struct Case {
    std::string from, to, where, message;
  };
  const std::vector<Case> cases = {
      {"name spine", "name thigh", "thigh\n     direction 0 1",
       "bone name 'thigh' is used twice (first at line " + std::to_string(line_of(kAsf, "name thigh") - 2) + ")"},
      {"name spine", "name root", "root\n     direction", "the bone name 'root' is reserved for the root"},
      {"length 3", "length 1e300", "1e300", "expected the bone length of magnitude at most 1e6, found '1e300'"},
      {"length 3", "length -3", "-3", "expected a bone length >= 0, found '-3'"},
      {"direction 0 0 1", "direction 0 0 nan", "nan",
       "expected the z of the bone direction (a finite number), found 'nan'"},
      {"     length 1\n", "", "end\n:hierarchy",
       "expected 'length' in the bone begun at line " + std::to_string(line_of(kAsf, "name spine") - 2)},
      {"dof rx ry rz", "dof rx l", "l\n    limits",
       "dof 'l' (bone stretching) is not supported; expected rx, ry, rz, tx, ty or tz"},
      {"dof rx ry rz", "dof rx rw", "rw", "expected a dof rx, ry, rz, tx, ty or tz, found 'rw'"},
      {"dof rx ry rz", "dof rx ry rx", "rx\n", "dof 'rx' is listed twice"},
      {"axis 0 0 90 XYZ", "axis 0 0 90 XXY", "XXY", "expected a rotation order of X, Y and Z like XYZ, found 'XXY'"},
      {"     id 3\n", "     colour red\n", "colour",
       "expected a bone field (id, name, direction, length, axis, dof, limits) or 'end', found 'colour'"},
      {"(-10.0 10.0)", "-10.0 10.0", "-10.0 10.0", "expected a limit interval '(', found '-10.0'"},
      {"(-10.0 10.0)", "((-10.0 10.0)", "((", "unbalanced parentheses in limits: '((-10.0'"},
      {"angle deg", "angle grad", "grad", "expected the angle unit deg or rad, found 'grad'"},
      {"axis XYZ", "axes XYZ", "axes", "expected order, axis, position or orientation in :root, found 'axes'"},
      {"# a three", "a three", "a three", "expected an ASF section like ':root' or ':bonedata', found 'a'"},
      {"hip thigh", "hip thigh knee", "knee", "unknown bone 'knee' in :hierarchy"},
      {"hip thigh", "hip thigh\n spine thigh", "thigh\n  end", "bone 'thigh' already has the parent 'hip'"},
      {"hip thigh", "hip hip", "hip\n  end", "bone 'hip' cannot be its own parent"},
      {"hip thigh", "hip root", "root\n  end", "the root cannot be a child in :hierarchy"},
  };
  for (const Case& c : cases) {
    const std::string asf = replaced(kAsf, c.from, c.to);
    EXPECT_EQ(error_of(asf, kAmc), at("t.asf", asf, c.where) + ": " + c.message) << c.to;
  }
}

TEST(AsfAmc, EveryBoneMustHangFromTheRoot) {
  const long line = line_of(kAsf, ":hierarchy") + 1;
  const std::string orphan = replaced(kAsf, "root hip spine", "root spine");
  EXPECT_EQ(error_of(orphan, kAmc), "t.asf:" + std::to_string(line) +
                                        ": bone 'hip' is not connected to the root: it has no parent in :hierarchy");
  const std::string cycle = replaced(orphan, "hip thigh", "hip thigh\n    thigh hip");
  EXPECT_EQ(error_of(cycle, kAmc),
            "t.asf:" + std::to_string(line) +
                ": bone 'hip' is not connected to the root: its ancestors form a cycle in :hierarchy");
  const std::string ancestor = replaced(orphan, "hip thigh", "thigh hip");
  EXPECT_EQ(error_of(ancestor, kAmc),
            "t.asf:" + std::to_string(line) +
                ": bone 'hip' is not connected to the root: its ancestor 'thigh' has no parent in :hierarchy");
  const std::string no_hierarchy = std::string(kAsf.substr(0, kAsf.find(":hierarchy")));
  EXPECT_EQ(error_of(no_hierarchy, kAmc),
            "t.asf: bone 'hip' is not connected to the root: it has no parent (there is no :hierarchy section)");
}

TEST(AsfAmc, UnreadableFiles) {
  const auto dir = testing::scratch_dir("asf_amc_files");
  const std::string empty = (dir / "empty.asf").string(), binary = (dir / "binary.asf").string();
  const std::string amc = (dir / "t.amc").string();
  std::ofstream(empty) << "  \n";
  std::ofstream(binary, std::ios::binary) << std::string(
      "\x7f"
      "ELF\x02\x01\x01\x00\x00",
      9);
  std::ofstream(amc) << kAmc;
  const auto read_error = [&](const std::string& asf) -> std::string {
    try {
      read_asf_amc(asf, amc);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(read_error(empty), empty + ": file is empty");
  EXPECT_EQ(read_error(binary), binary + ": binary data (a NUL byte at offset 7), expected text");
  EXPECT_EQ(read_error((dir / "missing.asf").string()), (dir / "missing.asf").string() + ": no such file");
  // Garbage that passes as text still fails on its first token.
  EXPECT_THAT(error_of("\x7f\xfe\xff garbage", kAmc), StartsWith("t.asf:1:1: expected an ASF section"));
  EXPECT_THAT(error_of(kAsf, "\x7f\xfe\xff garbage"), StartsWith("t.amc:1:1: expected frame number 1"));
}

// The same CMU trial as ASF/AMC and as our cgspeed-format BVH conversion (SOURCES.md): BVH frame
// k is AMC frame k, i.e. Motion frame k - 1 here (the BVH's frame 0 is cgspeed's T-pose).
class AsfAmcVsBvh : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    asf_ = new AsfAmcData(
        read_asf_amc(testing::test_mocap("cmu_131.asf"), testing::test_mocap("cmu_131_04_start_hop_stop.amc")));
    bvh_ = new BvhData(read_bvh(testing::test_mocap("cmu_131_04_start_hop_stop.bvh")));
  }
  static void TearDownTestSuite() {
    delete asf_;
    delete bvh_;
  }
  // The BVH joint that carries each ASF bone's rotation and sits at the bone's start.
  static inline const std::map<std::string, std::string> kBvhName = {{"root", "Hips"},
                                                                     {"lhipjoint", "LHipJoint"},
                                                                     {"lfemur", "LeftUpLeg"},
                                                                     {"ltibia", "LeftLeg"},
                                                                     {"lfoot", "LeftFoot"},
                                                                     {"ltoes", "LeftToeBase"},
                                                                     {"rhipjoint", "RHipJoint"},
                                                                     {"rfemur", "RightUpLeg"},
                                                                     {"rtibia", "RightLeg"},
                                                                     {"rfoot", "RightFoot"},
                                                                     {"rtoes", "RightToeBase"},
                                                                     {"lowerback", "LowerBack"},
                                                                     {"upperback", "Spine"},
                                                                     {"thorax", "Spine1"},
                                                                     {"lowerneck", "Neck"},
                                                                     {"upperneck", "Neck1"},
                                                                     {"head", "Head"},
                                                                     {"lclavicle", "LeftShoulder"},
                                                                     {"lhumerus", "LeftArm"},
                                                                     {"lradius", "LeftForeArm"},
                                                                     {"lwrist", "LeftHand"},
                                                                     {"lhand", "LeftFingerBase"},
                                                                     {"lfingers", "LeftHandIndex1"},
                                                                     {"lthumb", "LThumb"},
                                                                     {"rclavicle", "RightShoulder"},
                                                                     {"rhumerus", "RightArm"},
                                                                     {"rradius", "RightForeArm"},
                                                                     {"rwrist", "RightHand"},
                                                                     {"rhand", "RightFingerBase"},
                                                                     {"rfingers", "RightHandIndex1"},
                                                                     {"rthumb", "RThumb"}};
  static inline const std::vector<std::string> kLowerBody = {"root",  "lhipjoint", "lfemur",    "ltibia", "lfoot",
                                                             "ltoes", "rhipjoint", "rfemur",    "rtibia", "rfoot",
                                                             "rtoes", "lowerback", "upperback", "thorax"};
  // Below the thorax's several children, cgspeed's zero offsets drop the thorax vector.
  static inline const std::vector<std::string> kShifted = {"lowerneck", "upperneck", "head",   "lclavicle",
                                                           "lhumerus",  "lradius",   "lwrist", "rclavicle",
                                                           "rhumerus",  "rradius",   "rwrist"};

  static int bvh_joint(const std::string& bone) { return bvh_->skeleton.find(kBvhName.at(bone)); }
  static int asf_joint(const std::string& bone) { return asf_->skeleton.find(bone); }

  static inline AsfAmcData* asf_ = nullptr;
  static inline BvhData* bvh_ = nullptr;
};

TEST_F(AsfAmcVsBvh, SameJointsInTheSameOrder) {
  ASSERT_EQ(asf_->motion.frame_count, 1086);
  ASSERT_EQ(bvh_->motion.frame_count, 1087);
  ASSERT_EQ(asf_->skeleton.joint_count(), 31);
  ASSERT_EQ(bvh_->skeleton.joint_count(), 31);
  for (int j = 0; j < 31; ++j) {
    EXPECT_EQ(bvh_->skeleton.names[j], kBvhName.at(asf_->skeleton.names[j]));
    EXPECT_EQ(bvh_->skeleton.parents[j], asf_->skeleton.parents[j]);
  }
  EXPECT_NEAR(asf_->motion.frame_time, bvh_->motion.frame_time, 1e-7);  // 120 fps; the BVH says .0083333
}

TEST_F(AsfAmcVsBvh, LocalRotationsAgree) {
  double worst = 0.0;
  for (int f = 0; f < asf_->motion.frame_count; ++f)
    for (const auto& [bone, name] : kBvhName)
      worst = std::max(
          worst,
          asf_->motion.rotation(f, asf_joint(bone)).angularDistance(bvh_->motion.rotation(f + 1, bvh_joint(bone))));
  std::printf("max local rotation difference ASF/AMC vs BVH, all joints, all frames: %.3g deg\n", worst / kDeg);
  EXPECT_LT(worst / kDeg, 1e-3);
}

TEST_F(AsfAmcVsBvh, LegsPelvisAndSpinePositionsAgree) {
  double worst = 0.0;
  WorldPose a, b;
  for (int f = 0; f < asf_->motion.frame_count; ++f) {
    forward_kinematics(asf_->skeleton, asf_->motion, f, &a);
    forward_kinematics(bvh_->skeleton, bvh_->motion, f + 1, &b);
    for (const std::string& bone : kLowerBody)
      worst = std::max(worst, (a.positions[asf_joint(bone)] - b.positions[bvh_joint(bone)]).norm());
    for (const int toe : {asf_joint("ltoes"), asf_joint("rtoes")}) {  // same index in both
      const auto site = [&](const Skeleton& s, const WorldPose& p) {
        for (size_t e = 0; e < s.end_sites.size(); ++e)
          if (s.end_sites[e].joint == toe) return p.end_sites[e];
        ADD_FAILURE() << "no end site on joint " << toe;
        return Eigen::Vector3d(Eigen::Vector3d::Zero());
      };
      worst = std::max(worst, (site(asf_->skeleton, a) - site(bvh_->skeleton, b)).norm());
    }
  }
  std::printf("max leg/pelvis/spine position difference ASF/AMC vs BVH, all frames: %.3g units\n", worst);
  EXPECT_LT(worst, 1e-3);
}

// cgspeed's quirk (SOURCES.md), shown rather than hidden: the BVH puts Neck and both shoulders at
// Spine1, the thorax's start, where the ASF puts them at its end. So the whole neck, head and arm
// chain is displaced by the thorax bone, 1.98 units, and the fingers by the wrist bone as well.
TEST_F(AsfAmcVsBvh, UpperBodyIsShiftedByTheThorax) {
  const double thorax_length = 1.98337;
  double worst = 0.0, neck_min = 1e9, neck_max = 0.0;
  WorldPose a, b;
  for (int f = 0; f < asf_->motion.frame_count; f += 5) {
    forward_kinematics(asf_->skeleton, asf_->motion, f, &a);
    forward_kinematics(bvh_->skeleton, bvh_->motion, f + 1, &b);
    const Eigen::Vector3d thorax = a.positions[asf_joint("lowerneck")] - a.positions[asf_joint("thorax")];
    const double neck = (a.positions[asf_joint("lowerneck")] - b.positions[bvh_joint("lowerneck")]).norm();
    neck_min = std::min(neck_min, neck);
    neck_max = std::max(neck_max, neck);
    for (const std::string& bone : kShifted)
      worst = std::max(worst, (a.positions[asf_joint(bone)] - b.positions[bvh_joint(bone)] - thorax).norm());
  }
  std::printf("neck offset ASF/AMC vs BVH: %.5f..%.5f units; after removing the thorax vector: %.3g\n", neck_min,
              neck_max, worst);
  EXPECT_NEAR(neck_min, thorax_length, 1e-3);
  EXPECT_NEAR(neck_max, thorax_length, 1e-3);
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace synopsis
