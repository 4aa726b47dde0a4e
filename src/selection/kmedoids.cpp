// k-medoids representatives (the clustering baseline of paper section 2); rules in selection.h.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "selection/detail.h"
#include "selection/selection.h"

namespace synopsis {

namespace {

constexpr int kSeedings = 4;
// Each round lowers the total distance, so the rounds end (a 2,000-frame chain can take 120); the
// cap only guards against rounding making two configurations look alternately better.
constexpr int kMaxRounds = 1000;

struct Clustering {
  std::vector<int> medoids;  // frames
  std::vector<int> label;    // frame -> position in medoids; -1 before the first assignment
  std::vector<bool> dirty;   // membership changed in the last assignment: the centre may move
  double cost = 0.0;         // sum of the distances to the medoids
};

class KMedoids {
 public:
  explicit KMedoids(const Eigen::MatrixXd& curve) : points_(curve.transpose()) {}

  double distance(int a, int b) const {
    const double* x = points_.col(a).data();
    const double* y = points_.col(b).data();
    double s = 0.0;
    for (Eigen::Index j = 0; j < points_.rows(); ++j) s += (x[j] - y[j]) * (x[j] - y[j]);
    return std::sqrt(s);
  }
  int frames() const { return static_cast<int>(points_.cols()); }

  // k-medoids++: the first medoid uniformly, each next with probability proportional to its
  // squared distance to the nearest medoid so far. The uniform doubles are made from the raw
  // 64-bit draws, because std's distributions differ between standard libraries.
  std::vector<int> seed(int k, std::mt19937_64& rng) const {
    const auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    std::vector<int> medoids{static_cast<int>(uniform() * frames())};
    std::vector<double> nearest(static_cast<size_t>(frames()), std::numeric_limits<double>::infinity());
    while (static_cast<int>(medoids.size()) < k) {
      double total = 0.0;
      for (int i = 0; i < frames(); ++i) {
        const double d = distance(i, medoids.back());
        nearest[i] = std::min(nearest[i], d * d);
        total += nearest[i];
      }
      medoids.push_back(total > 0.0 ? draw(nearest, uniform() * total) : first_non_medoid(medoids));
    }
    return medoids;
  }

  // Alternate assigning every frame to its nearest medoid and moving each medoid to the member
  // with the least total distance to its cluster, until nothing moves.
  Clustering refine(std::vector<int> medoids) const {
    const size_t k = medoids.size();
    Clustering c{std::move(medoids), std::vector<int>(static_cast<size_t>(frames()), -1), std::vector<bool>(k)};
    assign(c);
    for (int round = 0; round < kMaxRounds; ++round) {
      bool moved = false;
      for (int m = 0; m < static_cast<int>(k); ++m) {
        if (!c.dirty[m]) continue;  // same members as when its centre was found
        const int best = centre(c, m);
        moved |= best != c.medoids[m];
        c.medoids[m] = best;
      }
      if (!moved) break;
      assign(c);
    }
    return c;
  }

 private:
  // The frame where the running sum of the weights passes `target`; medoids weigh 0, so they are
  // never drawn again.
  static int draw(const std::vector<double>& weight, double target) {
    double sum = 0.0;
    int last_positive = 0;
    for (int i = 0; i < static_cast<int>(weight.size()); ++i) {
      if (weight[i] <= 0.0) continue;
      sum += weight[i];
      last_positive = i;
      if (sum > target) return i;
    }
    return last_positive;  // rounding left the target just above the sum
  }

  // When every frame sits on a medoid's point no draw can tell them apart.
  int first_non_medoid(const std::vector<int>& medoids) const {
    for (int i = 0; i < frames(); ++i)
      if (std::find(medoids.begin(), medoids.end(), i) == medoids.end()) return i;
    SYNOPSIS_CHECK(false);  // k <= frames
  }

  // Nearest medoid, ties to the earlier one; a medoid always labels itself, so no cluster is
  // empty even when two medoids sit on the same point.
  void assign(Clustering& c) const {
    const std::vector<int> before = c.label;
    c.cost = 0.0;
    for (int i = 0; i < frames(); ++i) {
      int best = 0;
      double best_d = distance(i, c.medoids[0]);
      for (int m = 1; m < static_cast<int>(c.medoids.size()); ++m) {
        const double d = distance(i, c.medoids[m]);
        if (d < best_d) best = m, best_d = d;
      }
      c.label[i] = best;
      c.cost += best_d;
    }
    for (int m = 0; m < static_cast<int>(c.medoids.size()); ++m) c.label[c.medoids[m]] = m;
    std::fill(c.dirty.begin(), c.dirty.end(), false);
    for (int i = 0; i < frames(); ++i) {
      if (c.label[i] == before[i]) continue;
      c.dirty[c.label[i]] = true;
      if (before[i] >= 0) c.dirty[before[i]] = true;
    }
  }

  // The member of cluster m with the least total distance to the others; the current medoid
  // unless another is strictly better (the earliest of equals), so the rounds reach a fixed point.
  // Exact shortcuts: sum_j |c - x_j| >= n |c - mean|, so candidates are tried by that bound and
  // the search ends when it passes the best sum; a sum is abandoned once it passes the best.
  int centre(const Clustering& c, int m) const {
    std::vector<int> members;
    for (int i = 0; i < frames(); ++i)
      if (c.label[i] == m) members.push_back(i);
    const double n = static_cast<double>(members.size());
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(points_.rows());
    for (int j : members) mean += points_.col(j);
    mean /= n;
    std::vector<std::pair<double, int>> by_bound;
    for (int j : members) by_bound.emplace_back(n * (points_.col(j) - mean).norm(), j);
    std::sort(by_bound.begin(), by_bound.end());
    const auto spread = [&](int candidate, double limit) {
      double s = 0.0;
      for (int j : members)
        if ((s += distance(candidate, j)) > limit) break;
      return s;
    };
    int best = c.medoids[m];
    double best_s = spread(best, std::numeric_limits<double>::infinity());
    const double slack = 1.0 + 1e-12;  // the bound in floating point must never rule out the best
    for (const auto& [bound, i] : by_bound) {
      if (bound > best_s * slack) break;
      const double s = spread(i, best_s);
      if (s < best_s || (s == best_s && best != c.medoids[m] && i < best)) best = i, best_s = s;
    }
    return best;
  }

  Eigen::MatrixXd points_;  // one column a frame, so a point's coordinates are contiguous
};

}  // namespace

Ranking select_kmedoids(const Eigen::MatrixXd& curve, int k, std::uint64_t seed) {
  selection_detail::check_curve(curve);
  const int n = static_cast<int>(curve.rows());
  selection_detail::check_pose_count(k, n);

  const KMedoids km(curve);
  std::mt19937_64 rng(seed);
  Clustering best;
  for (int s = 0; s < kSeedings; ++s) {
    Clustering c = km.refine(km.seed(k, rng));
    if (s == 0 || c.cost < best.cost) best = std::move(c);
  }

  std::vector<int> size(static_cast<size_t>(k), 0);
  for (int label : best.label) ++size[label];
  std::vector<int> order(static_cast<size_t>(k));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return size[a] != size[b] ? size[a] > size[b] : best.medoids[a] < best.medoids[b]; });
  Ranking ranking;
  for (int m : order)
    ranking.poses.push_back(
        {static_cast<int>(ranking.poses.size()) + 1, best.medoids[m], static_cast<double>(size[m])});
  return ranking;
}

}  // namespace synopsis
