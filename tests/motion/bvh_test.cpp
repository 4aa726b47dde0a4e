#include "motion/bvh.h"

#include <algorithm>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <numbers>

#include "motion/kinematics.h"
#include "test_paths.h"
#include "util/error.h"
#include "util/limits.h"

namespace synopsis {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Every joint with a different channel order: ZXY with the positions after the rotations on the
// root, XYZ on Chest, and position channels on the non-root Arm. Tests refer to lines by number.
const std::vector<std::string> kLines = {
    "HIERARCHY",                                                                 // 1
    "ROOT Hips",                                                                 // 2
    "{",                                                                         // 3
    "  OFFSET 0 0 0",                                                            // 4
    "  CHANNELS 6 Zrotation Xrotation Yrotation Xposition Yposition Zposition",  // 5
    "  JOINT Chest",                                                             // 6
    "  {",                                                                       // 7
    "    OFFSET 0 10 0",                                                         // 8
    "    CHANNELS 3 Xrotation Yrotation Zrotation",                              // 9
    "    JOINT Arm",                                                             // 10
    "    {",                                                                     // 11
    "      OFFSET 5 0 0",                                                        // 12
    "      CHANNELS 3 Xposition Yposition Zrotation",                            // 13
    "      End Site",                                                            // 14
    "      {",                                                                   // 15
    "        OFFSET 0 -3 0",                                                     // 16
    "      }",                                                                   // 17
    "    }",                                                                     // 18
    "  }",                                                                       // 19
    "}",                                                                         // 20
    "MOTION",                                                                    // 21
    "Frames: 2",                                                                 // 22
    "Frame Time: 0.04",                                                          // 23
    "90.0 90.0 90.0 1.0 2.0 3.0 0.0 90.0 90.0 1.0 2.0 90.0",                     // 24
    "0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0",                           // 25
};

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

const std::string kGood = join(kLines);

// The good file with line `line` (1-based) replaced; the replacement may hold several lines.
std::string with_line(size_t line, const std::string& replacement) {
  std::vector<std::string> lines = kLines;
  lines[line - 1] = replacement;
  return join(lines);
}

std::string first_lines(size_t count) { return join({kLines.begin(), kLines.begin() + static_cast<ptrdiff_t>(count)}); }

std::string parse_error(const std::string& text) {
  try {
    parse_bvh(text, "t.bvh");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

Eigen::Vector3d vector_of(const nlohmann::json& xyz) {
  return {xyz.at(0).get<double>(), xyz.at(1).get<double>(), xyz.at(2).get<double>()};
}

void expect_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance = 1e-12) {
  EXPECT_LT((actual - expected).norm(), tolerance)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

Eigen::Quaterniond quarter_turn(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, axis));
}

// Frame 0 by hand. Hips: Rz Rx Ry (90 degrees each) maps x->-x, y->z, z->y. Chest: Ry Rz maps
// (1,2,0) (Arm's position channels in place of its offset's x and y) to (0,1,2), and Arm's Rz
// then (0,-3,0) to (0,3,0).
TEST(Bvh, ChannelOrdersComposeInListedOrder) {
  const BvhData data = parse_bvh(kGood, "t.bvh");
  ASSERT_EQ(data.skeleton.names, (std::vector<std::string>{"Hips", "Chest", "Arm"}));
  EXPECT_EQ(data.skeleton.parents, (std::vector<int>{-1, 0, 1}));
  ASSERT_EQ(data.motion.frame_count, 2);
  EXPECT_EQ(data.motion.frame_time, 0.04);

  const WorldPose pose = forward_kinematics(data.skeleton, data.motion, 0);
  expect_near(pose.positions[0], {1, 2, 3});
  expect_near(pose.positions[1], {1, 2, 13});
  expect_near(pose.positions[2], {1, 4, 14});
  expect_near(pose.end_sites[0], {1, 4, 17});

  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  EXPECT_LT(data.motion.rotation(0, 0).angularDistance(quarter_turn(z) * quarter_turn(x) * quarter_turn(y)), 1e-12);
  EXPECT_LT(data.motion.rotation(0, 1).angularDistance(quarter_turn(y) * quarter_turn(z)), 1e-12);
  expect_near(data.motion.translation(0, 2), {1, 2, 0});  // the position channels replace the OFFSET's x, y

  // Frame 1: every channel 0, so Arm sits at its parent's origin, not at its offset.
  const WorldPose zero = forward_kinematics(data.skeleton, data.motion, 1);
  expect_near(zero.positions[1], {0, 10, 0});
  expect_near(zero.positions[2], {0, 10, 0});
  expect_near(zero.end_sites[0], {0, 7, 0});
  expect_near(rest_pose(data.skeleton).positions[2], {5, 10, 0});
}

TEST(Bvh, EndSitesHangOffTheirJoint) {
  const BvhData data = parse_bvh(kGood, "t.bvh");
  ASSERT_EQ(data.skeleton.end_sites.size(), 1u);
  EXPECT_EQ(data.skeleton.end_sites[0].joint, 2);
  expect_near(data.skeleton.end_sites[0].offset, {0, -3, 0});
  EXPECT_TRUE(data.skeleton.valid());
}

TEST(Bvh, ScaleMultipliesOffsetsAndPositionChannels) {
  const BvhData plain = parse_bvh(kGood, "t.bvh");
  const BvhData scaled = parse_bvh(kGood, "t.bvh", 2.5);
  expect_near(scaled.skeleton.end_sites[0].offset, {0, -7.5, 0});
  for (int f = 0; f < 2; ++f) {
    const WorldPose a = forward_kinematics(plain.skeleton, plain.motion, f);
    const WorldPose b = forward_kinematics(scaled.skeleton, scaled.motion, f);
    for (int j = 0; j < 3; ++j) {
      expect_near(b.positions[j], 2.5 * a.positions[j]);
      EXPECT_EQ(b.orientations[j].coeffs(), a.orientations[j].coeffs());
    }
    expect_near(b.end_sites[0], 2.5 * a.end_sites[0]);
  }
  EXPECT_THAT(error_of([] { parse_bvh(kGood, "t.bvh", 0.0); }), HasSubstr("expected a positive number"));
  EXPECT_THAT(error_of([] { parse_bvh(kGood, "t.bvh", -1.0); }), HasSubstr("expected a positive number"));
}

TEST(Bvh, CrlfTabsAndExtraBlanksReadTheSame) {
  std::string messy;
  for (const std::string& line : kLines) {
    std::string tabbed = line;
    for (size_t i = 0; i < tabbed.size() && tabbed[i] == ' '; ++i) tabbed[i] = '\t';
    size_t space = 0;
    while ((space = tabbed.find(' ', space)) != std::string::npos) {
      tabbed.replace(space, 1, " \t  ");
      space += 4;
    }
    messy += tabbed + " \t\r\n\r\n";
  }
  const BvhData a = parse_bvh(kGood, "t.bvh");
  const BvhData b = parse_bvh(messy, "t.bvh");
  EXPECT_EQ(b.skeleton.names, a.skeleton.names);
  ASSERT_EQ(b.motion.frame_count, 2);
  for (size_t i = 0; i < a.motion.translations.size(); ++i) {
    EXPECT_EQ(b.motion.translations[i], a.motion.translations[i]);
    EXPECT_EQ(b.motion.rotations[i].coeffs(), a.motion.rotations[i].coeffs());
  }
}

TEST(Bvh, OneFrameIsEnough) {
  const BvhData data = parse_bvh(join({kLines.begin(), kLines.begin() + 21}) + "Frames: 1\nFrame Time: 0.5\n" +
                                     kLines[23],  // no newline after the last line
                                 "t.bvh");
  EXPECT_EQ(data.motion.frame_count, 1);
  EXPECT_EQ(data.motion.frame_time, 0.5);
  EXPECT_EQ(data.motion.joint_count, 3);
}

// --- errors: each names the file, the line and what was expected ---

TEST(BvhErrors, MissingEmptyAndBinaryFiles) {
  const auto dir = testing::scratch_dir("bvh_errors");
  const std::string missing = (dir / "missing.bvh").string();
  EXPECT_EQ(error_of([&] { read_bvh(missing); }), missing + ": no such file");
  const std::string empty = (dir / "empty.bvh").string();
  std::ofstream(empty) << "";
  EXPECT_EQ(error_of([&] { read_bvh(empty); }), empty + ": file is empty");
  const std::string binary = (dir / "binary.bvh").string();
  std::ofstream(binary, std::ios::binary) << std::string("HIERARCHY\0\x7f\x01\x02", 13);
  EXPECT_THAT(error_of([&] { read_bvh(binary); }), HasSubstr(binary + ": binary data"));
  EXPECT_EQ(parse_error(""), "t.bvh:1:1: expected 'HIERARCHY', found the end of the file");
}

TEST(BvhErrors, TruncatedHierarchy) {
  EXPECT_EQ(parse_error(first_lines(1)), "t.bvh:2:1: expected 'ROOT', found the end of the file");
  EXPECT_EQ(parse_error(first_lines(12)), "t.bvh:13:1: expected 'CHANNELS', found the end of the file");
  EXPECT_EQ(parse_error(first_lines(17)),
            "t.bvh:18:1: expected '}' closing joint 'Arm' (line 10), found the end of the file");
  EXPECT_EQ(parse_error(first_lines(20)), "t.bvh:21:1: expected MOTION after the hierarchy, found the end of the file");
}

TEST(BvhErrors, TruncatedMotion) {
  EXPECT_EQ(parse_error(first_lines(21)), "t.bvh:22:1: expected 'Frames:', found the end of the file");
  EXPECT_EQ(parse_error(first_lines(22)), "t.bvh:23:1: expected 'Frame', found the end of the file");
  EXPECT_EQ(parse_error(first_lines(24)),
            "t.bvh:25:1: expected 2 frame lines as 'Frames: 2' (line 22) declares, found 1");
}

TEST(BvhParse, LinesPastTheDeclaredFramesAreIgnoredWithOneWarning) {
  const BvhData one = parse_bvh(with_line(22, "Frames: 1"), "t.bvh");
  EXPECT_EQ(one.motion.frame_count, 1);
  EXPECT_THAT(one.warnings,
              ElementsAre("t.bvh:25: ignored 1 line after the frames that 'Frames: 1' (line 22) declares"));
  EXPECT_TRUE(parse_bvh(kGood, "t.bvh").warnings.empty());
}

TEST(BvhErrors, FrameCountDisagreesWithTheData) {
  EXPECT_EQ(
      parse_error(first_lines(23)),
      "t.bvh:22:9: Frames: 2 disagrees with the data: the rest of the file holds at most 0 frame lines of 12 values");
}

TEST(BvhErrors, AbsurdCountsAreRefusedBeforeAllocating) {
  EXPECT_EQ(parse_error(with_line(22, "Frames: 99999999999")),
            "t.bvh:22:9: expected a frame count between 1 and 2147483647, found '99999999999'");
  EXPECT_EQ(parse_error(with_line(22, "Frames: 2000000000")),
            "t.bvh:22:9: 2000000000 frames of 3 joints are 6000000000 joint poses: the limit is " +
                std::to_string(limit(Limit::kJointPoses)) + " (SYNOPSIS_MAX_JOINT_POSES raises it)");
  EXPECT_THAT(parse_error(with_line(22, "Frames: 2000000")),
              HasSubstr("t.bvh:22:9: Frames: 2000000 disagrees with the data: the rest of the file holds at most 4 "));
  EXPECT_EQ(parse_error(with_line(5, "  CHANNELS 2000000000 Xposition")),
            "t.bvh:5:12: expected a channel count between 1 and 6, found '2000000000'");
  EXPECT_THAT(parse_error(with_line(5, "  CHANNELS 0")),
              HasSubstr("t.bvh:5:12: expected a channel count between 1 and 6"));
  EXPECT_THAT(parse_error(with_line(5, "  CHANNELS 7")),
              HasSubstr("t.bvh:5:12: expected a channel count between 1 and 6"));
}

TEST(BvhErrors, ZeroOrNegativeFrameCount) {
  EXPECT_EQ(parse_error(with_line(22, "Frames: 0")),
            "t.bvh:22:9: expected a frame count between 1 and 2147483647, found '0'");
  EXPECT_EQ(parse_error(with_line(22, "Frames: -2")),
            "t.bvh:22:9: expected a frame count between 1 and 2147483647, found '-2'");
  EXPECT_EQ(parse_error(with_line(22, "Frames: two")), "t.bvh:22:9: expected a frame count (an integer), found 'two'");
}

TEST(BvhErrors, ZeroNegativeOrNonNumericFrameTime) {
  EXPECT_EQ(parse_error(with_line(23, "Frame Time: 0")),
            "t.bvh:23:13: expected a positive frame time in seconds, found '0'");
  EXPECT_EQ(parse_error(with_line(23, "Frame Time: -0.01")),
            "t.bvh:23:13: expected a positive frame time in seconds, found '-0.01'");
  EXPECT_EQ(parse_error(with_line(23, "Frame Time: inf")),
            "t.bvh:23:13: expected the frame time in seconds (a finite number), found 'inf'");
}

TEST(BvhErrors, NonNumericAndNonFiniteValues) {
  EXPECT_EQ(parse_error(with_line(25, "0 0 0 0 abc 0 0 0 0 0 0 0")),
            "t.bvh:25:9: expected a finite number for channel Hips Yposition, found 'abc'");
  EXPECT_EQ(parse_error(with_line(25, "0 0 0 0 0 0 0 0 0 0 0 nan")),
            "t.bvh:25:23: expected a finite number for channel Arm Zrotation, found 'nan'");
  EXPECT_THAT(parse_error(with_line(25, "0 0 0 0 0 0 -inf 0 0 0 0 0")),
              HasSubstr("t.bvh:25:13: expected a finite number for channel Chest Xrotation"));
  EXPECT_THAT(parse_error(with_line(24, "1e999 0 0 0 0 0 0 0 0 0 0 0")),
              HasSubstr("t.bvh:24:1: expected a finite number for channel Hips Zrotation"));
  EXPECT_EQ(parse_error(with_line(16, "        OFFSET 0 nan 0")),
            "t.bvh:16:18: expected the y of OFFSET (a finite number), found 'nan'");
}

TEST(BvhErrors, WrongNumberOfValuesOnAFrameLine) {
  EXPECT_EQ(parse_error(with_line(24, "0 0 0 0 0 0 0 0 0 0 0")),
            "t.bvh:24: expected 12 values on this frame line (one per channel), found 11");
  EXPECT_EQ(parse_error(with_line(25, "0 0 0 0 0 0 0 0 0 0 0 0 0 0")),
            "t.bvh:25: expected 12 values on this frame line (one per channel), found 14");
  // A frame split over two lines is two wrong lines, not one right frame.
  EXPECT_EQ(parse_error(with_line(24, "0 0 0 0 0 0\n0 0 0 0 0 0")),
            "t.bvh:24: expected 12 values on this frame line (one per channel), found 6");
}

TEST(BvhErrors, BadChannels) {
  EXPECT_EQ(parse_error(with_line(9, "    CHANNELS 3 Xrotation Wrotation Zrotation")),
            "t.bvh:9:26: expected a channel name (Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation), "
            "found 'Wrotation'");
  EXPECT_EQ(parse_error(with_line(9, "    CHANNELS 3 Xrotation Yrotation Xrotation")),
            "t.bvh:9:36: channel 'Xrotation' is listed twice; expected each channel once");
  EXPECT_THAT(parse_error(with_line(9, "    CHANNELS 3 Xrotation Yrotation")),
              HasSubstr("t.bvh:10:5: expected a channel name (Xposition"));
}

TEST(BvhErrors, UnbalancedBraces) {
  EXPECT_EQ(parse_error(with_line(20, "}\n}")),
            "t.bvh:21:1: unbalanced '}': the hierarchy of ROOT 'Hips' is already closed; expected MOTION");
  EXPECT_EQ(parse_error(with_line(19, "")),
            "t.bvh:21:1: expected JOINT, End Site or '}' in joint 'Hips' (line 2), found 'MOTION'");
  EXPECT_EQ(parse_error(with_line(7, "")), "t.bvh:8:5: expected '{', found 'OFFSET'");
  // Without the End Site's '}', its parent's brace closes it and every brace after shifts by one.
  EXPECT_EQ(parse_error(with_line(17, "")),
            "t.bvh:21:1: expected JOINT, End Site or '}' in joint 'Hips' (line 2), found 'MOTION'");
}

TEST(BvhErrors, StructureAndKeywords) {
  EXPECT_EQ(parse_error(with_line(10, "    JOINT Chest")),
            "t.bvh:10:11: duplicate joint name 'Chest' (first declared on line 6); expected unique names");
  EXPECT_EQ(parse_error(with_line(20, "}\nROOT Other")),
            "t.bvh:21:1: a second ROOT 'Other'; synopsis reads one skeleton per file");
  EXPECT_EQ(parse_error(with_line(21, "MOTON")), "t.bvh:21:1: expected MOTION after the hierarchy, found 'MOTON'");
  EXPECT_EQ(parse_error(with_line(8, "    OFSET 0 10 0")), "t.bvh:8:5: expected 'OFFSET', found 'OFSET'");
  EXPECT_EQ(parse_error(with_line(6, "  JOINT")), "t.bvh:7:3: expected a joint name after JOINT, found '{'");
  EXPECT_EQ(parse_error(with_line(14, "      End Sight")), "t.bvh:14:11: expected 'Site', found 'Sight'");
  EXPECT_EQ(parse_error(with_line(14, "      Joint Hand")),
            "t.bvh:14:7: expected JOINT, End Site or '}' in joint 'Arm' (line 10), found 'Joint'");
}

// A chain of `depth` joints with one channel each and one frame of zeros.
std::string chain_bvh(int depth) {
  std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int j = 1; j < depth; ++j) text += "JOINT j" + std::to_string(j) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n";
  for (int j = 0; j < depth; ++j) text += "}\n";
  text += "MOTION\nFrames: 1\nFrame Time: 1\n";
  for (int j = 0; j < depth; ++j) text += "0 ";
  return text + "\n";
}

TEST(BvhErrors, TooDeepIsRefusedWithoutRecursion) {
  // Joint k (k >= 1) is declared on line 2 + 4k; joint kDepth + 1 is the first one too deep.
  const int depth = static_cast<int>(limit(Limit::kDepth));
  EXPECT_EQ(parse_error(chain_bvh(100000)), "t.bvh:" + std::to_string(2 + 4 * (depth + 1)) + ":1: a joint " +
                                                std::to_string(depth + 1) + " levels below the root: the limit is " +
                                                std::to_string(depth) + " (SYNOPSIS_MAX_DEPTH raises it)");
  const BvhData deepest = parse_bvh(chain_bvh(depth + 1), "t.bvh");
  ASSERT_EQ(deepest.skeleton.joint_count(), depth + 1);
  expect_near(forward_kinematics(deepest.skeleton, deepest.motion, 0).positions.back(),
              {0, static_cast<double>(depth), 0});
}

// A root with `children` joints below it, one channel each, one frame of zeros.
std::string fan_bvh(int children) {
  std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int j = 1; j <= children; ++j)
    text += "JOINT j" + std::to_string(j) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n}\n";
  text += "}\nMOTION\nFrames: 1\nFrame Time: 1\n";
  for (int j = 0; j <= children; ++j) text += "0 ";
  return text + "\n";
}

TEST(BvhErrors, TooManyJointsAreRefusedAtTheFirstOneTooMany) {
  const int joints = int_limit(Limit::kJoints);
  EXPECT_EQ(parse_bvh(fan_bvh(joints - 1), "t.bvh").skeleton.joint_count(), joints);
  // Child k is declared on line 1 + 5k.
  EXPECT_EQ(parse_error(fan_bvh(100000)), "t.bvh:" + std::to_string(1 + 5 * joints) +
                                              ":1: too many joints: the limit is " + std::to_string(joints) +
                                              " (SYNOPSIS_MAX_JOINTS raises it)");
}

// --- the real cgspeed file ---

TEST(BvhRealFile, CmuWalk) {
  const BvhData data = read_bvh(testing::test_mocap("cmu_02_01_walk.bvh"));
  const std::vector<std::string> names = {
      "Hips",         "LHipJoint",      "LeftUpLeg",      "LeftLeg",         "LeftFoot",
      "LeftToeBase",  "RHipJoint",      "RightUpLeg",     "RightLeg",        "RightFoot",
      "RightToeBase", "LowerBack",      "Spine",          "Spine1",          "Neck",
      "Neck1",        "Head",           "LeftShoulder",   "LeftArm",         "LeftForeArm",
      "LeftHand",     "LeftFingerBase", "LeftHandIndex1", "LThumb",          "RightShoulder",
      "RightArm",     "RightForeArm",   "RightHand",      "RightFingerBase", "RightHandIndex1",
      "RThumb"};
  EXPECT_EQ(data.skeleton.names, names);
  EXPECT_EQ(data.skeleton.joint_count(), 31);
  EXPECT_TRUE(data.skeleton.valid());
  EXPECT_EQ(data.motion.frame_count, 344);
  EXPECT_NEAR(data.motion.frame_time, 1.0 / 120.0, 1e-6);
  EXPECT_EQ(data.skeleton.end_sites.size(), 7u);  // toes, head, hand tips and thumbs

  // The cgspeed T-pose in frame 0 (SOURCES.md): LeftUpLeg is turned -21 degrees about Z.
  const Eigen::Quaterniond left_up_leg(Eigen::AngleAxisd(-21.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()));
  EXPECT_LT(data.motion.rotation(0, data.skeleton.find("LeftUpLeg")).angularDistance(left_up_leg), 1e-12);

  const WorldPose pose = forward_kinematics(data.skeleton, data.motion, 1);
  double lowest_foot = pose.positions[data.skeleton.find("LeftFoot")].y();
  for (const char* foot : {"LeftToeBase", "RightFoot", "RightToeBase"})
    lowest_foot = std::min(lowest_foot, pose.positions[data.skeleton.find(foot)].y());
  const double head_height = pose.positions[data.skeleton.find("Head")].y() - lowest_foot;
  EXPECT_GT(head_height, 23.0);
  EXPECT_LT(head_height, 25.0);
}

TEST(BvhRealFile, EveryDevelopmentClipLoads) {
  const std::vector<std::pair<std::string, int>> clips = {
      {"cmu_01_01_playground_forward_jumps.bvh", 2752},
      {"cmu_01_03_playground_climb_hang_swing.bvh", 4511},
      {"cmu_131_04_start_hop_stop.bvh", 1087},
      {"cmu_49_08_cartwheels.bvh", 576},
      {"cmu_49_03_jump_up_down_hop_one_foot.bvh", 1505},
      {"cmu_55_01_dance_whirl.bvh", 1807},
      {"cmu_09_12_navigate_walk_forward_backward_sideways.bvh", 1919},
      {"cmu_93_06_lindy_hop_dance.bvh", 403},
      {"cmu_02_01_walk.bvh", 344},
  };
  for (const auto& [name, frames] : clips) {
    const BvhData data = read_bvh(testing::test_mocap(name));
    EXPECT_EQ(data.skeleton.joint_count(), 31) << name;
    EXPECT_EQ(data.motion.frame_count, frames) << name;
  }
  EXPECT_EQ(read_bvh(testing::test_mocap("cmu_01_03_playground_climb_hang_swing.bvh")).skeleton.names[22], "LFingers");
}

// World positions from three.js's BVHLoader (tests/data/reference/threejs_bvh_positions.mjs), an
// independent implementation; it keeps keyframes as 32-bit floats, hence the tolerance.
TEST(BvhRealFile, AgreesWithThreeJs) {
  std::ifstream in(testing::source_path("tests/data/reference/threejs_cmu_02_01_walk.json"));
  ASSERT_TRUE(in) << "missing reference fixture";
  const nlohmann::json reference = nlohmann::json::parse(in);
  const BvhData data = read_bvh(testing::test_mocap(reference.at("source").get<std::string>()));
  EXPECT_EQ(reference.at("joint_names").get<std::vector<std::string>>(), data.skeleton.names);
  ASSERT_EQ(reference.at("frames").size(), 3u);
  for (const auto& [frame, expected] : reference.at("frames").items()) {
    const WorldPose pose = forward_kinematics(data.skeleton, data.motion, std::stoi(frame));
    const auto& joints = expected.at("joints");
    const auto& sites = expected.at("end_sites");
    ASSERT_EQ(joints.size(), pose.positions.size());
    ASSERT_EQ(sites.size(), pose.end_sites.size());
    for (size_t j = 0; j < joints.size(); ++j) expect_near(pose.positions[j], vector_of(joints[j]), 1e-4);
    for (size_t e = 0; e < sites.size(); ++e) expect_near(pose.end_sites[e], vector_of(sites[e]), 1e-4);
  }
}

}  // namespace
}  // namespace synopsis
