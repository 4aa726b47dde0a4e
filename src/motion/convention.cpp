#include "motion/convention.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "motion/kinematics.h"
#include "util/error.h"
#include "util/quantile.h"

namespace synopsis {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kAssumedHeightMetres = 1.75;

// Up to kConventionFrames frames, evenly spread, first and last included.
std::vector<int> sample_frames(const Motion& motion) {
  const int n = motion.frame_count, m = std::min(n, kConventionFrames);
  std::vector<int> frames;
  for (int i = 0; i < m; ++i)
    frames.push_back(m == 1 ? 0 : static_cast<int>((static_cast<long long>(i) * (n - 1)) / (m - 1)));
  return frames;
}

// The largest distance of a joint from the vertical line through the root.
double spread(const WorldPose& pose) {
  double most = 0.0;
  const Vector3d root = pose.positions[0];
  for (const Vector3d& p : pose.positions) most = std::max(most, std::hypot(p.x() - root.x(), p.z() - root.z()));
  return most;
}

}  // namespace

UpAxis up_axis_named(std::string_view name) {
  if (name == "auto") return UpAxis::kAuto;
  if (name == "y") return UpAxis::kY;
  if (name == "z") return UpAxis::kZ;
  throw InputError("up axis '" + std::string(name) + "': expected auto, y or z");
}

UnitsGuess guess_units(double h) {
  struct Range {
    double low, high;
    const char* name;
    double metres;
  };
  // CMU's ASF length unit is 1/0.45 inch (`:units length 0.45`): metres = value * 0.0254 / 0.45.
  static const std::array<Range, 6> ranges = {{{1.2, 2.3, "metres", 1.0},
                                               {12, 23, "decimetres", 0.1},
                                               {21, 41, "CMU ASF units (1/0.45 inch)", 0.0254 / 0.45},
                                               {47, 91, "inches", 0.0254},
                                               {120, 230, "centimetres", 0.01},
                                               {1200, 2300, "millimetres", 0.001}}};
  // Decimetres and CMU units overlap at 21-23; a CMU skeleton is ~30 units tall, so prefer CMU there.
  for (auto it = ranges.rbegin(); it != ranges.rend(); ++it)
    if (h >= it->low && h <= it->high) return {it->name, it->metres};
  return {"unknown", 0.0};
}

Vector3d detect_up(const Skeleton& skeleton, const Motion& motion) {
  const std::vector<std::vector<int>> children = skeleton.children();
  int branch = 0;
  while (children[branch].size() == 1) branch = children[branch][0];
  if (children[branch].size() < 2) return Vector3d::UnitY();

  // Which branch each joint hangs from (-1: none), and the largest branch.
  std::vector<int> owner(skeleton.joint_count(), -1);
  std::vector<int> size(children[branch].size(), 0);
  for (size_t c = 0; c < children[branch].size(); ++c) owner[children[branch][c]] = static_cast<int>(c);
  for (int j = branch + 1; j < skeleton.joint_count(); ++j)
    if (owner[j] < 0 && skeleton.parents[j] >= 0) owner[j] = owner[skeleton.parents[j]];
  for (int j = 0; j < skeleton.joint_count(); ++j)
    if (owner[j] >= 0) ++size[owner[j]];
  const int upper = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  const int upper_count = size[upper];
  int lower_count = 0;
  for (int s : size) lower_count += s;
  lower_count -= upper_count;

  Vector3d sum = Vector3d::Zero();
  WorldPose pose;
  for (int f : sample_frames(motion)) {
    forward_kinematics(skeleton, motion, f, &pose);
    Vector3d up_mean = Vector3d::Zero(), down_mean = Vector3d::Zero();
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      if (owner[j] == upper) up_mean += pose.positions[j];
      else if (owner[j] >= 0) down_mean += pose.positions[j];
    }
    sum += up_mean / upper_count - down_mean / lower_count;
  }
  int axis = 0;
  sum.cwiseAbs().maxCoeff(&axis);
  if (!(std::abs(sum[axis]) > 0)) return Vector3d::UnitY();
  return (sum[axis] > 0 ? 1.0 : -1.0) * Vector3d::Unit(axis);
}

double floor_height(const Skeleton& skeleton, const Motion& motion) {
  if (motion.frame_count == 0) return 0.0;
  const std::vector<Vector3d> joints = joint_positions(skeleton, motion);
  const size_t n = static_cast<size_t>(skeleton.joint_count());
  std::vector<double> lowest(static_cast<size_t>(motion.frame_count), std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < joints.size(); ++i) lowest[i / n] = std::min(lowest[i / n], joints[i].y());
  return quantile(std::move(lowest), 0.1);
}

void turn_clip(const Quaterniond& turn, Skeleton* skeleton, Motion* motion) {
  for (Vector3d& o : skeleton->offsets) o = turn * o;
  for (EndSite& e : skeleton->end_sites) e.offset = turn * e.offset;
  const Quaterniond back = turn.conjugate();
  for (Vector3d& t : motion->translations) t = turn * t;
  for (Quaterniond& q : motion->rotations) q = (turn * q * back).normalized();
}

void rebase_rest_pose(int frame, Skeleton* skeleton, Motion* motion) {
  SYNOPSIS_CHECK(frame >= 0 && frame < motion->frame_count);
  const WorldPose bind = forward_kinematics(*skeleton, *motion, frame);
  const int joints = skeleton->joint_count();
  // G_p(b) per joint: the parent's world rotation at the bind frame (identity above the root).
  std::vector<Quaterniond> parent(joints, Quaterniond::Identity());
  for (int j = 1; j < joints; ++j) parent[j] = bind.orientations[skeleton->parents[j]];
  for (int j = 0; j < joints; ++j) skeleton->offsets[j] = parent[j] * skeleton->offsets[j];
  for (EndSite& e : skeleton->end_sites) e.offset = bind.orientations[e.joint] * e.offset;
  for (int f = 0; f < motion->frame_count; ++f)
    for (int j = 0; j < joints; ++j) {
      motion->translation(f, j) = parent[j] * motion->translation(f, j);
      Quaterniond& q = motion->rotation(f, j);
      q = (parent[j] * q * bind.orientations[j].conjugate()).normalized();
    }
}

Convention settle_convention(UpAxis up, Skeleton* skeleton, Motion* motion) {
  Convention c;
  c.up_detected = up == UpAxis::kAuto;
  c.file_up = up == UpAxis::kAuto ? detect_up(*skeleton, *motion)
              : up == UpAxis::kZ  ? Vector3d::UnitZ()
                                  : Vector3d::UnitY();
  if (c.file_up != Vector3d::UnitY())
    turn_clip(Quaterniond::FromTwoVectors(c.file_up, Vector3d::UnitY()), skeleton, motion);

  const std::vector<int> frames = sample_frames(*motion);
  std::vector<double> heights;
  std::vector<double> spreads;
  WorldPose pose;
  for (int f : frames) {
    forward_kinematics(*skeleton, *motion, f, &pose);
    heights.push_back(vertical_extent(pose));
    spreads.push_back(spread(pose));
  }
  c.standing_height = quantile(heights, 0.9);
  c.units = guess_units(c.standing_height);
  c.metres_per_unit = c.units.metres_per_unit > 0 ? c.units.metres_per_unit
                      : c.standing_height > 0     ? kAssumedHeightMetres / c.standing_height
                                                  : 1.0;

  if (rest_height(*skeleton) < 0.8 * c.standing_height) {
    size_t best = frames.size();
    for (size_t i = 0; i < frames.size(); ++i)
      if (heights[i] >= 0.9 * c.standing_height && (best == frames.size() || spreads[i] < spreads[best])) best = i;
    c.rest_frame = frames[best];  // the 90th percentile frame itself qualifies, so there is one
    rebase_rest_pose(c.rest_frame, skeleton, motion);
  }
  return c;
}

}  // namespace synopsis
