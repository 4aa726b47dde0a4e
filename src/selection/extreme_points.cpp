// The paper's greedy picks (Eq. 7-8) and the automatic gamma; Eq. 6 and the automatic delta are in
// smooth_curve.cpp. The rules are in selection.h.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "selection/detail.h"
#include "selection/selection.h"
#include "selection/smooth_curve.h"
#include "util/error.h"

namespace synopsis {

namespace {

using selection_detail::check_curve;

// Past 6.5 gamma, a < 2^-54 and 1 - a rounds to exactly 1: Eq. 8 cut there is Eq. 8 everywhere.
constexpr double kPullReach = 6.5;
constexpr double kGammaFloorSeconds = 0.1;

void check_window(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0)
    throw InputError(std::string("pose selection: ") + name + " must be a finite number >= 0 (0 = automatic)");
}

void check_options(const SelectionOptions& o, int n) {
  if (o.poses < 0) throw InputError("pose selection: the number of poses must be >= 0");
  if (o.poses > n)
    throw InputError("pose selection: asked for " + std::to_string(o.poses) + " poses of a " + std::to_string(n) +
                     "-frame curve");
  if (!std::isfinite(o.threshold) || o.threshold < 0.0)
    throw InputError("pose selection: the threshold must be a finite number >= 0");
  if (o.poses == 0 && o.threshold == 0.0)
    throw InputError("pose selection: give a number of poses or a threshold (--poses or --threshold)");
  check_window(o.delta, "delta");
  check_window(o.gamma, "gamma");
  selection_detail::check_frame_time(o.frame_time);
  if (o.poses > 0 && static_cast<int>(o.priors.size()) > o.poses)
    throw InputError("pose selection: " + std::to_string(o.priors.size()) + " priors but only " +
                     std::to_string(o.poses) + " poses");
  std::vector<bool> seen(static_cast<size_t>(n), false);
  for (int p : o.priors) {
    if (p < 0 || p >= n)
      throw InputError("pose selection: prior frame " + std::to_string(p) + " is outside the curve's frames 0.." +
                       std::to_string(n - 1));
    if (seen[static_cast<size_t>(p)])
      throw InputError("pose selection: prior frame " + std::to_string(p) + " is given twice");
    seen[static_cast<size_t>(p)] = true;
  }
  if (!o.segment_weights.empty()) {
    if (static_cast<int>(o.segment_weights.size()) != n)
      throw InputError("pose selection: " + std::to_string(o.segment_weights.size()) + " segment weights for " +
                       std::to_string(n) + " frames (need one per frame)");
    for (double w : o.segment_weights)
      if (!std::isfinite(w) || w < 0.0) throw InputError("pose selection: segment weights must be finite and >= 0");
  }
}

// The greedy loop of section 5 over r (Eq. 8 applied in place) and the segment weights.
class Picker {
 public:
  Picker(std::vector<double> r, const std::vector<double>& weights, double gamma)
      : r_(std::move(r)), weights_(weights), gamma_(gamma), picked_(r_.size(), false) {}

  double score(int i) const { return weights_.empty() ? r_[i] : weights_[i] * r_[i]; }

  // The unpicked frame with the largest score (earliest on ties), or -1 when all are picked.
  int best() const {
    int best = -1;
    for (int i = 0; i < frames(); ++i)
      if (!picked_[i] && (best < 0 || score(i) > score(best))) best = i;
    return best;
  }

  // The unpicked frame farthest in time from every pick (earliest on ties): where no score is left.
  int farthest() const {
    int best = -1, best_gap = -1;
    for (int i = 0; i < frames(); ++i) {
      if (picked_[i]) continue;
      int gap = std::numeric_limits<int>::max();
      for (const RankedPose& p : poses_) gap = std::min(gap, std::abs(i - p.index));
      if (gap > best_gap) best = i, best_gap = gap;
    }
    return best;
  }

  void pick(int p) {
    SYNOPSIS_CHECK(p >= 0 && p < frames() && !picked_[p]);
    poses_.push_back({static_cast<int>(poses_.size()) + 1, p, score(p)});
    picked_[p] = true;
    const int g = selection_detail::reach(gamma_, kPullReach, frames());
    for (int i = std::max(0, p - g); i <= std::min(frames() - 1, p + g); ++i)
      r_[i] *= 1.0 - selection_detail::gaussian(i - p, gamma_);  // Eq. 8: C - C-bar scales by 1 - a
  }

  int picks() const { return static_cast<int>(poses_.size()); }
  std::vector<RankedPose> take() { return std::move(poses_); }

 private:
  int frames() const { return static_cast<int>(r_.size()); }

  std::vector<double> r_;
  const std::vector<double>& weights_;
  double gamma_;
  std::vector<bool> picked_;
  std::vector<RankedPose> poses_;
};

}  // namespace

double automatic_gamma(double delta, double frame_time) {
  selection_detail::check_frame_time(frame_time);
  if (!std::isfinite(delta) || delta < 0.0)
    throw InputError("pose selection: automatic gamma needs a finite delta >= 0");
  return std::max(delta, kGammaFloorSeconds / frame_time);
}

Ranking select_key_poses(const Eigen::MatrixXd& curve, const SelectionOptions& options) {
  check_curve(curve);
  const int n = static_cast<int>(curve.rows());
  check_options(options, n);

  Ranking ranking;
  ranking.delta = options.delta > 0.0 ? options.delta : automatic_delta(curve, options.frame_time);
  ranking.gamma = options.gamma > 0.0 ? options.gamma : automatic_gamma(ranking.delta, options.frame_time);
  const Eigen::MatrixXd e = selection_detail::SmoothCurve(curve, ranking.delta).residual();
  ranking.smooth_curve = curve - e;
  ranking.initial_r.resize(static_cast<size_t>(n));
  for (int p = 0; p < n; ++p) ranking.initial_r[p] = e.row(p).norm();

  Picker picker(ranking.initial_r, options.segment_weights, ranking.gamma);
  for (int p : options.priors) picker.pick(p);
  while (options.poses == 0 || picker.picks() < options.poses) {
    const int p = picker.best();
    if (p < 0 || picker.score(p) < options.threshold) break;
    picker.pick(picker.score(p) > 0.0 ? p : picker.farthest());
  }
  ranking.poses = picker.take();
  return ranking;
}

}  // namespace synopsis
