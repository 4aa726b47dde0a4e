// motion_diff.h — where two takes of one motion differ, key pose by key pose (`synopsis diff`).
//
// A studio re-runs a retargeting step or a clean-up and wants to know whether the motion changed
// where it matters: at its key poses. diff_motions(a, b):
//   1. picks A's K key poses as `synopsis select` does (find_key_poses);
//   2. finds the same moments in B by time warping (time_warp.h) A's curve into B's. The curve
//      is the body pose (aspects.h body_pose: every joint in the body's own frame) of the joints
//      both skeletons name, in metres. It is the part of the default method's motion curve
//      (pose_curve.h) that lies in one space for both clips: an embedding is fixed only up to a
//      rotation, so two clips' embedded curves cannot be compared point by point. Positions,
//      not speeds, so a retimed B warps onto A exactly;
//   3. refines each match at B's file rate: of B's file frames from the analysis frame before
//      the match to the one after, the one of least median joint distance from A's key pose (the
//      median, so that one changed limb does not pull the match to another moment);
//   4. measures each pair: per shared joint the world position distance (in A's units; B's
//      lengths are converted through both clips' metres per unit) and the angle between the
//      joints' local rotations. The pose differs when a joint is farther than `tolerance` metres,
//      or, with time_tolerance > 0, when B has the moment farther away in time than that.
// The joint a change was made at is the one whose rotation changed most (`most_rotated`); the one
// that moved most (`worst`) is usually at the end of its chain, a hand or a foot.
//
// Errors (InputError): what find_key_poses and compute_aspects refuse; B naming fewer than half
// of A's joints (a diff compares takes of one skeleton); a time warp over the limit.
#pragma once

#include <string>
#include <vector>

#include "motion/clip.h"
#include "pipeline/key_poses.h"
#include "pipeline/time_warp.h"

namespace synopsis {

struct MotionDiffOptions {
  KeyPoseOptions key_poses;     // A's selection (poses = K) and the analysis of both clips
  double tolerance = 0.02;      // metres: a shared joint farther than this makes a pose differ
  double time_tolerance = 0.0;  // seconds; > 0: a moment found farther in time differs too
};

struct JointDifference {
  int joint_a = -1, joint_b = -1;  // skeleton indices of the shared joint in A and in B
  double distance = 0.0;           // world position distance, A's units
  double rotation = 0.0;           // angle between the local rotations, degrees
};

struct PoseDifference {
  KeyPose a;                                      // A's key pose
  int b_frame = 0;                                // B's file frame for the same moment
  double b_time = 0.0;                            // seconds
  double offset = 0.0;                            // b_time - a.time
  bool at_b_end = false;                          // paired with B's first or last analysis frame: B may not have it
  std::vector<JointDifference> joints;            // one per shared joint, in A's joint order
  double max_distance = 0.0, rms_distance = 0.0;  // over the shared joints, A's units
  int worst = 0;                                  // index into joints: the largest distance
  int most_rotated = 0;                           // index into joints: the largest rotation
  bool differs = false;
};

struct MotionDiff {
  KeyPoseResult a_key_poses;
  double metres_per_unit = 1.0;         // A's units
  double b_scale = 1.0;                 // B's lengths in A's units
  std::vector<int> a_frames, b_frames;  // analysis frame -> file frame, per clip
  TimeWarp warp;                        // over the analysis frames
  std::vector<PoseDifference> poses;    // by A's rank
  bool differs() const;
};

MotionDiff diff_motions(const Clip& a, const Clip& b, const MotionDiffOptions& options);

}  // namespace synopsis
