// Uniform time sampling and curve simplification (Ramer-Douglas-Peucker); rules in selection.h.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "selection/detail.h"
#include "selection/selection.h"

namespace synopsis {

namespace {

// A stretch first..last of the current simplification and where it would split next.
struct Span {
  int first = 0, last = 0;
  int split = -1;  // the farthest interior frame; -1 if there is none
  double distance = 0.0;
};

// The interior frame of first..last farthest from the chord segment C(first)C(last); ties go to
// the frame nearest the middle, then the earlier one.
Span farthest(const Eigen::MatrixXd& curve, int first, int last) {
  Span s{first, last};
  const Eigen::RowVectorXd a = curve.row(first);
  const Eigen::RowVectorXd chord = curve.row(last) - a;
  const double chord2 = chord.squaredNorm();
  const auto off_middle = [&](int f) { return std::abs(2 * f - first - last); };
  for (int i = first + 1; i < last; ++i) {
    const Eigen::RowVectorXd ap = curve.row(i) - a;
    const double t = chord2 > 0.0 ? std::clamp(ap.dot(chord) / chord2, 0.0, 1.0) : 0.0;
    const double d = (ap - t * chord).norm();
    if (s.split < 0 || d > s.distance || (d == s.distance && off_middle(i) < off_middle(s.split))) {
      s.split = i;
      s.distance = d;
    }
  }
  return s;
}

// Whether span a splits before span b: one that can, then farther, then longer, then earlier.
bool splits_before(const Span& a, const Span& b) {
  if ((a.split < 0) != (b.split < 0)) return b.split < 0;
  if (a.distance != b.distance) return a.distance > b.distance;
  if (a.last - a.first != b.last - b.first) return a.last - a.first > b.last - b.first;
  return a.first < b.first;
}

void add(Ranking& ranking, int index, double score) {
  ranking.poses.push_back({static_cast<int>(ranking.poses.size()) + 1, index, score});
}

}  // namespace

Ranking select_uniform(int frame_count, int k) {
  if (frame_count < 1) throw InputError("pose selection: uniform sampling needs at least one frame");
  selection_detail::check_pose_count(k, frame_count);
  Ranking ranking;
  for (int j = 0; j < k; ++j)  // floor((j + 1/2) N / k) in integers; k <= N keeps the frames distinct
    add(ranking, static_cast<int>((2 * std::int64_t{j} + 1) * frame_count / (2 * std::int64_t{k})), 0.0);
  return ranking;
}

Ranking select_by_simplification(const Eigen::MatrixXd& curve, int k) {
  selection_detail::check_curve(curve);
  const int n = static_cast<int>(curve.rows());
  selection_detail::check_pose_count(k, n);

  Ranking ranking;
  const auto add_end = [&](int index) {
    if (static_cast<int>(ranking.poses.size()) < k) add(ranking, index, 0.0);
  };
  std::vector<Span> spans{farthest(curve, 0, n - 1)};
  const auto split_next = [&] {
    const auto next = std::min_element(spans.begin(), spans.end(), splits_before);
    SYNOPSIS_CHECK(next->split >= 0);  // k <= n leaves an unchosen frame inside some span
    const Span s = *next;
    add(ranking, s.split, s.distance);
    *next = farthest(curve, s.first, s.split);
    spans.push_back(farthest(curve, s.split, s.last));
  };
  // The first split outranks the end frames (see selection.h).
  if (spans.front().split >= 0) split_next();
  add_end(0);
  add_end(n - 1);
  while (static_cast<int>(ranking.poses.size()) < k) split_next();
  return ranking;
}

}  // namespace synopsis
