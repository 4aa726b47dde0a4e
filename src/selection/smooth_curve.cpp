#include "selection/smooth_curve.h"

#include <algorithm>
#include <cmath>

#include "selection/detail.h"
#include "selection/selection.h"
#include "util/parallel.h"

namespace synopsis {

namespace selection_detail {

namespace {
constexpr double kReach = 3.0;  // Eq. 6 sums |p - i| <= 3 delta: the weights past it are < 1.2e-4
}

SmoothCurve::SmoothCurve(const Eigen::MatrixXd& curve, double delta)
    : curve_(curve), reach_(reach(delta, kReach, static_cast<int>(curve.rows()))), kernel_(2 * reach_ + 1) {
  for (int k = -reach_; k <= reach_; ++k) kernel_[k + reach_] = gaussian(k, delta);
  total_ = kernel_.sum();
  const Eigen::Index n = curve.rows(), r = reach_;
  extended_.resize(n + 2 * r, curve.cols());
  extended_.middleRows(r, n) = curve;
  for (Eigen::Index k = 1; k <= r; ++k) {
    extended_.row(r - k) = 2.0 * curve.row(0) - curve.row(k);
    extended_.row(r + n - 1 + k) = 2.0 * curve.row(n - 1) - curve.row(n - 1 - k);
  }
}

Eigen::RowVectorXd SmoothCurve::offset(int p) const {
  Eigen::RowVectorXd out(curve_.cols());
  for (Eigen::Index c = 0; c < curve_.cols(); ++c)  // extended_ row p + k is frame p + k - reach
    out[c] = (kernel_ * (extended_.col(c).segment(p, kernel_.size()).array() - curve_(p, c))).sum() / total_;
  return out;
}

Eigen::MatrixXd SmoothCurve::residual() const {
  Eigen::MatrixXd e(curve_.rows(), curve_.cols());
  parallel_for(static_cast<int>(curve_.rows()), [&](int begin, int end) {
    for (int p = begin; p < end; ++p) e.row(p) = -offset(p);
  });
  return e;
}

double SmoothCurve::arc_length(int step) const {
  const int last = static_cast<int>(curve_.rows()) - 1;
  double length = 0.0;
  Eigen::RowVectorXd prev = curve_.row(0) + offset(0);
  for (int p = 0; p < last;) {
    p = std::min(p + step, last);
    const Eigen::RowVectorXd next = curve_.row(p) + offset(p);
    length += (next - prev).norm();
    prev = next;
  }
  return length;
}

double arc_length(const Eigen::MatrixXd& curve) {
  double length = 0.0;
  for (Eigen::Index f = 1; f < curve.rows(); ++f) length += (curve.row(f) - curve.row(f - 1)).norm();
  return length;
}

}  // namespace selection_detail

namespace {
constexpr double kFirstSeconds = 0.1;
constexpr double kSpan = 20.0;  // the last candidate is 2 s
constexpr int kSteps = 16;
constexpr double kArcRatio = 0.5;
}  // namespace

double automatic_delta(const Eigen::MatrixXd& curve, double frame_time) {
  selection_detail::check_curve(curve);
  selection_detail::check_frame_time(frame_time);
  const double first = kFirstSeconds / frame_time;
  const double arc = selection_detail::arc_length(curve);
  if (arc == 0.0) return first;
  double delta = first;
  for (int k = 0; k <= kSteps; ++k) {
    delta = first * std::pow(kSpan, static_cast<double>(k) / kSteps);
    const int step = std::max(1, static_cast<int>(delta / 4));
    if (selection_detail::SmoothCurve(curve, delta).arc_length(step) <= kArcRatio * arc) break;
  }
  return delta;
}

}  // namespace synopsis
