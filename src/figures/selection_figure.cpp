#include "figures/selection_figure.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>

#include "figures/selection_plot.h"
#include "figures/stick_figures.h"
#include "motion/kinematics.h"
#include "render/framing.h"

namespace synopsis {

namespace {

std::string clip_name(const Clip& clip) { return std::filesystem::path(clip.path).filename().string(); }

std::vector<int> pick_indices(const KeyPoseResult& r) {
  std::vector<int> out;
  for (const KeyPose& p : r.poses) out.push_back(p.index);
  return out;
}

// 0 centre, 1 left, 2 right, from the name: cgspeed's Left*/L* and ASF's l*/r* bones.
int side_of(const std::string& name) {
  if (name.size() < 2) return 0;
  const char a = name[0], b = name[1];
  if (name.rfind("Left", 0) == 0 || (a == 'L' && std::isupper(static_cast<unsigned char>(b))) || (a == 'l' && b != 'o'))
    return 1;
  if (name.rfind("Right", 0) == 0 || (a == 'R' && std::isupper(static_cast<unsigned char>(b))) ||
      (a == 'r' && b != 'o'))
    return 2;
  return 0;
}

// The head, without reading names: the highest centre joint with no child in the rest pose
// (which the clip's convention keeps upright, motion/convention.h); -1 for a skeleton without one.
int head_of(const Skeleton& skeleton, const std::vector<int>& sides) {
  std::vector<bool> parent(skeleton.parents.size(), false);
  for (const int p : skeleton.parents)
    if (p >= 0) parent[static_cast<size_t>(p)] = true;
  const WorldPose rest = rest_pose(skeleton);
  int head = -1;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    if (parent[static_cast<size_t>(j)] || sides[static_cast<size_t>(j)] != 0 || skeleton.parents[j] < 0) continue;
    if (head < 0 || rest.positions[static_cast<size_t>(j)].y() > rest.positions[static_cast<size_t>(head)].y())
      head = j;
  }
  return head;
}

// The render's view (strobe.h, framing.h's motion_axis): x along the principal floor axis of the
// root's path from the first key pose to the last, pointing the way it goes, y up, so the poses
// read left to right as in a render. A clip that stays in place is seen from the side of the
// body's mean facing direction over that span.
StickView view_of(const Clip& clip, const std::vector<KeyPose>& poses) {
  const Motion& m = clip.motion;
  int first = poses.front().frame, last = first;
  for (const KeyPose& p : poses) first = std::min(first, p.frame), last = std::max(last, p.frame);
  const RootSpan span = root_span(m, first, last);
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const KeyPose& p : poses)
    for (const Eigen::Vector3d& q : forward_kinematics(clip.skeleton, m, p.frame).positions)
      low = std::min(low, q.y()), high = std::max(high, q.y());
  const double min_travel = FramingRequest{}.min_travel * (high - low);
  const MotionAxis axis = motion_axis(span.path, Eigen::Vector3d::UnitY(), span.facing, min_travel);
  return {axis.axis, Eigen::Vector3d::UnitY()};
}

}  // namespace

void write_selection_figure(const std::string& path, const Clip& clip, const std::vector<MethodResult>& rows,
                            const std::vector<int>& moment_frames, double tolerance) {
  const KeyPoseResult& first = *rows.front().result;
  const Aspects& aspects = first.aspects;
  const int step = aspects.frame_count() > 1 ? aspects.frames[1] - aspects.frames[0] : 1;
  SelectionPlot plot;
  plot.title = clip_name(clip);
  plot.time = {aspects.frame_time, aspects.frames.front(), step};
  for (const MethodResult& m : rows) {
    const KeyPoseResult& r = *m.result;
    SelectionPlotRow row;
    row.method = key_pose_method_name(m.method);
    row.dimensions = r.embedding.dims();
    row.stress = r.embedding.stress.overall;
    row.r = !r.ranking.initial_r.empty() ? r.ranking.initial_r : first.ranking.initial_r;
    if (row.r.empty()) row.r.assign(static_cast<size_t>(aspects.frame_count()), 0.0);
    row.picks = pick_indices(r);
    plot.rows.push_back(std::move(row));
  }
  for (int f : moment_frames)
    plot.key_moments.push_back(
        {static_cast<double>(f - aspects.frames.front()) / step, tolerance / aspects.frame_time});
  if (first.curve.cols() >= 2 && first.ranking.smooth_curve.rows() == first.curve.rows()) {
    CurvePanel panel;
    panel.title =
        std::string("motion curve of ") + key_pose_method_name(rows.front().method) + " and its smoothed curve";
    panel.curve = first.curve;
    panel.smooth = first.ranking.smooth_curve;
    panel.picks = pick_indices(first);
    plot.curve = std::move(panel);
  }
  write_selection_plot_png(path, plot);
}

void write_pose_sheet(const std::string& path, const Clip& clip, const KeyPoseResult& result) {
  PoseSheet sheet;
  sheet.title = clip_name(clip) + " — " + std::to_string(result.poses.size()) + " key poses in time order";
  sheet.skeleton.parents = clip.skeleton.parents;
  for (const std::string& name : clip.skeleton.names) sheet.skeleton.sides.push_back(side_of(name));
  sheet.skeleton.head = head_of(clip.skeleton, sheet.skeleton.sides);
  std::vector<KeyPose> by_time = result.poses;
  std::sort(by_time.begin(), by_time.end(), [](const KeyPose& a, const KeyPose& b) { return a.frame < b.frame; });
  char label[96];
  for (const KeyPose& p : by_time) {
    std::snprintf(label, sizeof label, "rank %d \xc2\xb7 frame %d \xc2\xb7 %.2f s", p.rank, p.frame, p.time);
    sheet.poses.push_back({forward_kinematics(clip.skeleton, clip.motion, p.frame).positions, label, p.rank});
  }
  sheet.view = view_of(clip, result.poses);
  sheet.columns = std::min<int>(static_cast<int>(by_time.size()), 8);
  sheet.strobe = true;
  write_pose_sheet_png(path, sheet);
}

}  // namespace synopsis
