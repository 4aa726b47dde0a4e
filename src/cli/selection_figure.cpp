#include "cli/selection_figure.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "figures/selection_plot.h"
#include "figures/stick_figures.h"
#include "motion/kinematics.h"

namespace synopsis::cli {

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
  if (name.rfind("Right", 0) == 0 || (a == 'R' && std::isupper(static_cast<unsigned char>(b))) || a == 'r') return 2;
  return 0;
}

// Screen x along the principal horizontal axis of the root's path (pointing from its start to its
// end), y up: the camera looks perpendicular to the motion (paper section 6). A clip that stays in
// place is seen from the side of the body's mean facing direction.
StickView view_of(const Clip& clip, const std::vector<int>& frames) {
  const Motion& m = clip.motion;
  const int first = frames.front(), last = frames.back();
  Eigen::MatrixXd xz(frames.size(), 2);
  for (size_t i = 0; i < frames.size(); ++i) {
    const Eigen::Vector3d& p = m.translation(frames[i], 0);
    xz.row(static_cast<Eigen::Index>(i)) << p.x(), p.z();
  }
  const Eigen::RowVector2d mean = xz.colwise().mean();
  const Eigen::MatrixXd centred = xz.rowwise() - mean;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> pca(centred.transpose() * centred / static_cast<double>(frames.size()));
  Eigen::Vector2d axis = pca.eigenvectors().col(1);
  const double spread = std::sqrt(std::max(0.0, pca.eigenvalues()[1]));
  Eigen::Vector3d right;
  const WorldPose pose = forward_kinematics(clip.skeleton, m, first);
  double low = pose.positions[0].y(), high = low;
  for (const Eigen::Vector3d& p : pose.positions) low = std::min(low, p.y()), high = std::max(high, p.y());
  if (spread > 0.1 * (high - low)) {  // travels more than a tenth of its height
    right = Eigen::Vector3d(axis.x(), 0, axis.y());
    const Eigen::Vector3d travel = m.translation(last, 0) - m.translation(first, 0);
    if (travel.dot(right) < 0) right = -right;
  } else {
    Eigen::Vector3d facing = Eigen::Vector3d::Zero();
    for (int f : frames) facing += m.rotation(f, 0) * Eigen::Vector3d::UnitZ();
    facing.y() = 0;
    right = facing.norm() > 1e-9 ? facing.normalized() : Eigen::Vector3d::UnitX();
  }
  return {right.normalized(), Eigen::Vector3d::UnitY()};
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
    plot.key_moments.push_back({static_cast<double>(f - aspects.frames.front()) / step, tolerance / aspects.frame_time});
  if (first.embedding.dims() >= 2 && first.ranking.smooth_curve.rows() == first.embedding.points.rows()) {
    CurvePanel panel;
    panel.title = std::string("motion curve of ") + key_pose_method_name(rows.front().method) + " and its smoothed curve";
    panel.curve = first.embedding.points;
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
  std::vector<KeyPose> by_time = result.poses;
  std::sort(by_time.begin(), by_time.end(), [](const KeyPose& a, const KeyPose& b) { return a.frame < b.frame; });
  char label[96];
  for (const KeyPose& p : by_time) {
    std::snprintf(label, sizeof label, "rank %d \xc2\xb7 frame %d \xc2\xb7 %.2f s", p.rank, p.frame, p.time);
    sheet.poses.push_back({forward_kinematics(clip.skeleton, clip.motion, p.frame).positions, label, p.rank});
  }
  sheet.view = view_of(clip, result.aspects.frames);
  sheet.columns = std::min<int>(static_cast<int>(by_time.size()), 8);
  sheet.strobe = true;
  write_pose_sheet_png(path, sheet);
}

}  // namespace synopsis::cli
