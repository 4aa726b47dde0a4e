// convention.h — which way is up, what the lengths are in, and whether the rest pose is a body.
//
// Motion files do not say. load_clip() settles all three (settle_convention()), so that every
// later stage may assume a Y-up clip whose rest pose is a standing body; what it found is kept in
// Clip::convention for `info` and the reports.
//
// Up. BVH and ASF are Y-up by custom, but Blender and MakeHuman exports are Z-up. Up is read from
// the motion, not the names: at the first joint where the hierarchy branches (the hips, or a root
// above them) the child with the most joints under it is the upper body (spine, arms and head
// always outnumber one leg), and over the clip's frames the mean direction from the other
// branches' joints to the upper body's is up. The world axis nearest it is taken (X, Y or Z, either
// sign). A clip whose up is not +Y is turned so it is, by one rotation Q of every joint's frame
// (offsets and translations Q t, rotations Q q Q^-1): every world position is rotated by Q, so
// distances, and angles between frames, are what they were.
//
// Units. The standing height H is the 90th percentile over frames of the vertical extent of the
// joints and end sites (the rest pose may be no body, and a T-pose is taller than a stance only by
// the wrists' lift). guess_units(H) names the unit an adult (1.2-2.3 m) would be measured in;
// where none fits (AnimatedDrawings draws a 45-unit figure) the clip is taken to show a person
// 1.75 m tall.
//
// Rest pose. The mannequin is built in the rest pose (every rotation zero). Some exporters' rest
// pose is not a body: Rokoko lays every bone along its parent's +X, a zig-zag. A rest pose less
// than 0.8 H tall is replaced by a posed frame: of the frames at least 0.9 H tall, the one whose
// joints keep closest to the vertical line through the root (upright, arms down). Rebasing on
// frame b sets each offset to G_p(b) t and each rotation to G_p(b) q G_j(b)^-1 (G = world
// rotations, p = the parent), so the rest pose is frame b's shape and every frame's world pose is
// unchanged.
//
// Frames: the estimates look at up to kConventionFrames frames spread evenly over the clip.
#pragma once

#include <string>
#include <string_view>

#include <Eigen/Core>

#include "motion/motion.h"
#include "motion/skeleton.h"

namespace synopsis {

constexpr int kConventionFrames = 400;

// What the loader is told; kAuto detects.
enum class UpAxis { kAuto, kY, kZ };

// "auto", "y", "z": the names flags and scene files use. InputError for any other.
UpAxis up_axis_named(std::string_view name);

// What a clip's length unit probably is, judged from a standing height.
struct UnitsGuess {
  std::string name;              // "metres", "centimetres", "CMU ASF units", ... or "unknown"
  double metres_per_unit = 0.0;  // 0 when unknown
};

// Metres (1.2-2.3), CMU ASF units (x0.05644 m; 21-41), inches (47-91), centimetres (120-230),
// millimetres (1200-2300), decimetres (12-23).
UnitsGuess guess_units(double standing_height);

struct Convention {
  Eigen::Vector3d file_up = Eigen::Vector3d::UnitY();  // up in the file's own axes
  bool up_detected = true;                             // false: given by the caller
  double standing_height = 0.0;                        // H, in clip units
  UnitsGuess units;                                    // guess_units(H)
  double metres_per_unit = 0.0;                        // the guess's, or 1.75 / H when unknown
  int rest_frame = -1;                                 // the frame the rest pose was rebased on; -1 = the file's
};

// The file's up: the axis nearest the upper body's mean direction (see above); +Y when the
// skeleton never branches or the motion never leaves one point.
Eigen::Vector3d detect_up(const Skeleton& skeleton, const Motion& motion);

// Turns `skeleton` and `motion` so that `file_up` (a unit axis) becomes +Y, detecting it for
// kAuto, then measures the units and rebases a rest pose that is not a body. Returns what it did.
Convention settle_convention(UpAxis up, Skeleton* skeleton, Motion* motion);

// The height the feet stand at: the 10th percentile over the frames of each frame's lowest joint
// (end sites left out: a toe tip may pierce the floor). A kneeling frame whose toe dips, or a fall,
// does not lift every other pose off the floor, and a clip in the air most of the time (hops)
// still has its contact frames in its lowest tenth. Y-up; 0 for a clip without frames.
double floor_height(const Skeleton& skeleton, const Motion& motion);

// The pieces, for tests: world positions turned by `turn`; the rest pose replaced by `frame`'s.
void turn_clip(const Eigen::Quaterniond& turn, Skeleton* skeleton, Motion* motion);
void rebase_rest_pose(int frame, Skeleton* skeleton, Motion* motion);

}  // namespace synopsis
