#include "pipeline/motion_diff.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "aspects/aspects.h"
#include "motion/kinematics.h"
#include "util/error.h"

namespace synopsis {

namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

// The joints both skeletons name, in A's order: (index in A, index in B).
std::vector<std::pair<int, int>> shared_joints(const Clip& a, const Clip& b) {
  std::vector<std::pair<int, int>> shared;
  for (int j = 0; j < a.skeleton.joint_count(); ++j)
    if (const int k = b.skeleton.find(a.skeleton.names[static_cast<size_t>(j)]); k >= 0) shared.emplace_back(j, k);
  if (2 * static_cast<int>(shared.size()) < a.skeleton.joint_count())
    throw InputError(b.path + ": names " + std::to_string(shared.size()) + " of the " +
                     std::to_string(a.skeleton.joint_count()) + " joints of " + a.path +
                     "; diff compares two takes of one skeleton");
  return shared;
}

// The positions aspect's block of a skeleton joint, or -1 where the aspect leaves it out.
int block_of(const Aspects& aspects, int joint) {
  const std::vector<FeatureBlock>& blocks = aspects[AspectKind::kPositions].blocks;
  for (size_t b = 0; b < blocks.size(); ++b)
    if (blocks[b].joint == joint) return static_cast<int>(b);
  return -1;
}

// The body pose of the joints in `joints` (skeleton indices, each analysed), in metres.
Eigen::MatrixXd shared_body_pose(const Aspects& aspects, const std::vector<int>& joints, double metres) {
  Eigen::MatrixXd out(aspects.body_pose.rows(), 3 * static_cast<Eigen::Index>(joints.size()));
  for (size_t k = 0; k < joints.size(); ++k) {
    const int b = block_of(aspects, joints[k]);
    SYNOPSIS_CHECK(b >= 0);
    out.middleCols(3 * static_cast<Eigen::Index>(k), 3) = metres * aspects.body_pose.middleCols(3 * b, 3);
  }
  return out;
}

// The joints both clips analyse (the positions aspect may leave some out), as (A index, B index).
std::vector<std::pair<int, int>> analysed(const std::vector<std::pair<int, int>>& shared, const Aspects& a,
                                          const Aspects& b) {
  std::vector<std::pair<int, int>> out;
  for (const auto& [ja, jb] : shared)
    if (block_of(a, ja) >= 0 && block_of(b, jb) >= 0) out.emplace_back(ja, jb);
  return out;
}

double rotation_degrees(const Eigen::Quaterniond& p, const Eigen::Quaterniond& q) {
  return 2.0 * std::acos(std::min(1.0, std::abs(p.dot(q)))) * kDegrees;
}

PoseDifference measure(const Clip& a, const Clip& b, const KeyPose& key, int b_frame, double b_scale,
                       const std::vector<std::pair<int, int>>& shared, const WorldPose& pa) {
  const WorldPose pb = forward_kinematics(b.skeleton, b.motion, b_frame);
  PoseDifference d;
  d.a = key;
  d.b_frame = b_frame;
  d.b_time = b_frame * b.motion.frame_time;
  d.offset = d.b_time - key.time;
  double squares = 0.0;
  for (const auto& [ja, jb] : shared) {
    JointDifference j;
    j.joint_a = ja;
    j.joint_b = jb;
    j.distance = (pa.positions[static_cast<size_t>(ja)] - b_scale * pb.positions[static_cast<size_t>(jb)]).norm();
    j.rotation = rotation_degrees(a.motion.rotation(key.frame, ja), b.motion.rotation(b_frame, jb));
    squares += j.distance * j.distance;
    d.joints.push_back(j);
  }
  for (size_t k = 0; k < d.joints.size(); ++k) {
    if (d.joints[k].distance > d.joints[static_cast<size_t>(d.worst)].distance) d.worst = static_cast<int>(k);
    if (d.joints[k].rotation > d.joints[static_cast<size_t>(d.most_rotated)].rotation)
      d.most_rotated = static_cast<int>(k);
  }
  d.max_distance = d.joints[static_cast<size_t>(d.worst)].distance;
  d.rms_distance = std::sqrt(squares / static_cast<double>(d.joints.size()));
  return d;
}

// How well a B frame fits A's pose: the median joint distance, so that a changed limb does not
// pull the match to another frame where that limb happens to be nearer (the rest of the body
// says which moment it is).
double median_distance(const PoseDifference& d) {
  std::vector<double> distances;
  for (const JointDifference& j : d.joints) distances.push_back(j.distance);
  const auto middle = distances.begin() + static_cast<std::ptrdiff_t>(distances.size() / 2);
  std::nth_element(distances.begin(), middle, distances.end());
  return *middle;
}

}  // namespace

bool MotionDiff::differs() const {
  return std::any_of(poses.begin(), poses.end(), [](const PoseDifference& p) { return p.differs; });
}

MotionDiff diff_motions(const Clip& a, const Clip& b, const MotionDiffOptions& options) {
  if (!std::isfinite(options.tolerance) || options.tolerance < 0.0)
    throw InputError("diff: the tolerance must be a finite number of metres >= 0");
  if (!std::isfinite(options.time_tolerance) || options.time_tolerance < 0.0)
    throw InputError("diff: the time tolerance must be a finite number of seconds >= 0");
  const std::vector<std::pair<int, int>> shared = shared_joints(a, b);

  MotionDiff out;
  out.a_key_poses = find_key_poses(a, options.key_poses);
  const Aspects& aa = out.a_key_poses.aspects;
  const Aspects ab = compute_aspects(b.skeleton, b.motion, options.key_poses.aspects);
  out.a_frames = aa.frames;
  out.b_frames = ab.frames;
  out.metres_per_unit = a.convention.metres_per_unit;
  const double b_metres = b.convention.metres_per_unit;
  out.b_scale = b_metres / out.metres_per_unit;  // B's lengths in A's units
  const double b_scale = out.b_scale;

  const std::vector<std::pair<int, int>> curve_joints = analysed(shared, aa, ab);
  std::vector<int> ja, jb;
  for (const auto& [x, y] : curve_joints) ja.push_back(x), jb.push_back(y);
  out.warp = warp_into(shared_body_pose(aa, ja, out.metres_per_unit), shared_body_pose(ab, jb, b_metres));

  const int last = static_cast<int>(ab.frames.size()) - 1;
  for (const KeyPose& key : out.a_key_poses.poses) {
    const int j = out.warp.match[static_cast<size_t>(key.index)];
    const WorldPose pa = forward_kinematics(a.skeleton, a.motion, key.frame);
    // B's file frames from the analysis frame before the match to the one after.
    const int from = ab.frames[static_cast<size_t>(std::max(0, j - 1))];
    const int to = ab.frames[static_cast<size_t>(std::min(last, j + 1))];
    PoseDifference best;
    double best_fit = std::numeric_limits<double>::infinity();
    for (int f = from; f <= to; ++f) {
      PoseDifference d = measure(a, b, key, f, b_scale, shared, pa);
      if (const double fit = median_distance(d); fit < best_fit) best_fit = fit, best = std::move(d);
    }
    best.at_b_end = j == 0 || j == last;
    best.differs = best.max_distance * out.metres_per_unit > options.tolerance ||
                   (options.time_tolerance > 0.0 && std::abs(best.offset) > options.time_tolerance);
    out.poses.push_back(std::move(best));
  }
  return out;
}

}  // namespace synopsis
