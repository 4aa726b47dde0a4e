// joint_weights.h — b_j of Eq. 1: how much each joint counts in each aspect.
//
// The default rule comes from the skeleton alone (names are never looked at, so it fits any rig):
//   positions, velocities: the length of the bone that ends at the joint, relative to the median
//     bone length, capped at 1. A joint at (or near) its parent repeats its parent's position and
//     adds nothing; short bones (fingers, toes, collar joints) add little but noise.
//   angles, angular speeds: the joint's reach — the longest chain of bones below it — relative to
//     the largest reach. Turning a joint by an angle moves its farthest descendant by reach x angle,
//     so a hip or shoulder counts more than a wrist, and a rotation that moves nothing counts 0.
// Overrides (from a scene or a weights file) replace the rule for named joints.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "motion/skeleton.h"

namespace synopsis {

enum class AspectKind { kPositions = 0, kAngles = 1, kVelocities = 2, kAngularSpeeds = 3 };
inline constexpr int kAspectCount = 4;
inline constexpr std::array<AspectKind, kAspectCount> kAllAspects = {
    AspectKind::kPositions, AspectKind::kAngles, AspectKind::kVelocities, AspectKind::kAngularSpeeds};
const char* aspect_name(AspectKind kind);  // "positions", "angles", "velocities", "angular_speeds"

// Joint name -> weight, per aspect. A joint named in `all` applies to every aspect; a per-aspect
// entry wins over `all`. The name "*" stands for every joint (named entries beside it win), so
// {"velocities": {"*": 0}} leaves the velocity aspect out of the analysis.
struct JointWeightOverrides {
  std::map<std::string, double> all;
  std::array<std::map<std::string, double>, kAspectCount> per_aspect;
  bool empty() const;
};

// Parses {"Head": 2, "angles": {"LeftHand": 0}} (top-level numbers apply to all aspects, objects
// named after an aspect to that one; weights in [0, 10^6]). Throws InputError naming the file and
// the JSON Pointer of the field on anything else.
JointWeightOverrides read_joint_weight_overrides(const std::string& path);
JointWeightOverrides parse_joint_weight_overrides(const std::string& file,
                                                  const std::string& text);  // file: for messages

struct JointWeights {
  std::array<std::vector<double>, kAspectCount> per_aspect;  // [aspect][joint]
  const std::vector<double>& operator[](AspectKind kind) const { return per_aspect[static_cast<int>(kind)]; }
};

// The default rule, then the overrides. Throws InputError if an override names no joint or is
// negative or not finite.
JointWeights joint_weights(const Skeleton& skeleton, const JointWeightOverrides& overrides = {});

}  // namespace synopsis
