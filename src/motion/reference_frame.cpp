// The rule. The pose change between frames f and f+1 is the root mean square, over every joint and
// end site, of the distance its world position moves, divided by the body size (the diagonal of
// the bounding box of the rest pose: every rotation identity, no position channels). Frame 0 is a
// reference frame when the clip has at least 3 frames and the change from frame 0 to 1 is both
//   - larger than kMinJump (5% of the body size), and
//   - more than kMinRatio (8) times the 90th percentile of the changes between consecutive frames
//     among frames 1 .. min(N-1, kWindow + 1) (kWindow = 240, two seconds at 120 fps).
//
// Why positions and not joint angles: the CMU clips have single-frame flips of up to 180 degrees in
// the short hand bones (thumbs, finger bases, under 1 unit long), which barely move any point but
// would dominate an angle measure.
// Why an RMS over joints: a reference pose moves most of the body at once, while a glitch or a fast
// hand moves one limb. Why a percentile: a rare glitch inside the window must not hide the jump.
// On the development clips the ratio is 14-61 with the T-pose in frame 0, and under 1 without it.
#include "motion/reference_frame.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "motion/kinematics.h"

namespace synopsis {
namespace {

constexpr double kMinJump = 0.05;
constexpr double kMinRatio = 8.0;
constexpr int kWindow = 240;

double rest_pose_size(const Skeleton& skeleton) {
  const WorldPose pose = rest_pose(skeleton);
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : pose.positions) box.extend(p);
  for (const Eigen::Vector3d& p : pose.end_sites) box.extend(p);
  return box.diagonal().norm();
}

double rms_distance(const WorldPose& a, const WorldPose& b) {
  double sum = 0.0;
  for (size_t j = 0; j < a.positions.size(); ++j) sum += (a.positions[j] - b.positions[j]).squaredNorm();
  for (size_t e = 0; e < a.end_sites.size(); ++e) sum += (a.end_sites[e] - b.end_sites[e]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.positions.size() + a.end_sites.size()));
}

}  // namespace

std::optional<int> detect_reference_frame(const Skeleton& skeleton, const Motion& motion) {
  if (motion.frame_count < 3 || skeleton.joint_count() == 0) return std::nullopt;
  const double size = rest_pose_size(skeleton);
  if (!(size > 0.0)) return std::nullopt;

  const int last = std::min(motion.frame_count - 1, kWindow + 1);
  std::vector<double> changes;  // changes[f] is the change from frame f to f + 1
  WorldPose previous = forward_kinematics(skeleton, motion, 0), current;
  for (int f = 1; f <= last; ++f) {
    forward_kinematics(skeleton, motion, f, &current);
    changes.push_back(rms_distance(previous, current) / size);
    std::swap(previous, current);
  }
  const double jump = changes[0];
  const auto percentile = changes.begin() + 1 + static_cast<ptrdiff_t>((changes.size() - 2) * 9 / 10);
  std::nth_element(changes.begin() + 1, percentile, changes.end());
  if (jump > kMinJump && jump > kMinRatio * *percentile) return 0;
  return std::nullopt;
}

}  // namespace synopsis
