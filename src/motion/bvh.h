// bvh.h — the Biovision Hierarchy reader.
//
// Accepts any hierarchy and any channel order per joint: rotation order can differ joint to joint,
// position channels may come before or after rotations and non-root joints may carry them. The
// channels of a joint compose in the order listed: "Zrotation Yrotation Xrotation" is Rz*Ry*Rx.
// A position channel replaces that coordinate of the joint's OFFSET, as three.js and Blender read
// it: files that give the root (or every joint, Perception Neuron) both an OFFSET and position
// channels write absolute values there, and adding would double the hip height and every bone.
// One ROOT per file; a second one is an error.
// Limits that keep hostile files from exhausting memory (util/limits.h): at most kJoints joints,
// kDepth deep, kJointPoses frames x joints, 3 position and 3 rotation channels per joint; the
// declared frames must all be there. All are checked before the motion is allocated. Lines after
// the declared frames are ignored with a warning.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "motion/motion.h"
#include "motion/skeleton.h"

namespace synopsis {

struct BvhData {
  Skeleton skeleton;
  Motion motion;
  std::vector<std::string> warnings;  // "file:line: what was ignored", one line each
};

// `file` names the source in error messages. Throws InputError.
BvhData parse_bvh(std::string_view text, const std::string& file, double scale = 1.0);
BvhData read_bvh(const std::string& path, double scale = 1.0);

}  // namespace synopsis
