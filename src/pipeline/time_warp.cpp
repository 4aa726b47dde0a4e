#include "pipeline/time_warp.h"

#include <algorithm>
#include <limits>
#include <string>

#include "util/error.h"
#include "util/limits.h"
#include "util/parallel.h"

namespace synopsis {

namespace {

void check_curve(const Eigen::MatrixXd& c, const char* name) {
  if (c.rows() == 0) throw InputError(std::string("time warp: curve ") + name + " has no frames");
  if (!c.allFinite()) throw InputError(std::string("time warp: curve ") + name + " has a value that is not finite");
}

}  // namespace

TimeWarp warp_into(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  check_curve(a, "a");
  check_curve(b, "b");
  if (a.cols() != b.cols())
    throw InputError("time warp: the curves have " + std::to_string(a.cols()) + " and " + std::to_string(b.cols()) +
                     " dimensions");
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(b.rows());
  if (static_cast<std::int64_t>(n) * m > limit(Limit::kWarpCells))
    throw InputError("time warp: " + std::to_string(n) + " x " + std::to_string(m) + " frames are too many cells; " +
                     over_limit(Limit::kWarpCells) + "; a lower analysis rate (--rate) needs fewer");
  const auto d = [&](int i, int j) { return (a.row(i) - b.row(j)).norm(); };
  const auto at = [m](int i, int j) {
    return static_cast<size_t>(i) * static_cast<size_t>(m) + static_cast<size_t>(j);
  };

  // The distances first, rows in parallel; then the recurrence over them in place, row by row.
  std::vector<float> cost(static_cast<size_t>(n) * static_cast<size_t>(m));
  parallel_for(n, [&](int begin, int end) {
    for (int i = begin; i < end; ++i)
      for (int j = 0; j < m; ++j) cost[at(i, j)] = static_cast<float>(d(i, j));
  });
  for (int i = 1; i < n; ++i) {
    cost[at(i, 0)] += cost[at(i - 1, 0)];
    for (int j = 1; j < m; ++j)
      cost[at(i, j)] += std::min({cost[at(i - 1, j - 1)], cost[at(i - 1, j)], cost[at(i, j - 1)]});
  }

  TimeWarp w;
  int i = n - 1, j = 0;
  for (int k = 1; k < m; ++k)
    if (cost[at(i, k)] < cost[at(i, j)]) j = k;
  w.path.emplace_back(i, j);
  while (i > 0) {  // row 0 is a free start: the path ends there
    if (j == 0) {
      --i;
    } else {
      const float diagonal = cost[at(i - 1, j - 1)], up = cost[at(i - 1, j)], left = cost[at(i, j - 1)];
      if (diagonal <= up && diagonal <= left) --i, --j;
      else if (up <= left) --i;
      else --j;
    }
    w.path.emplace_back(i, j);
  }
  std::reverse(w.path.begin(), w.path.end());

  w.match.assign(static_cast<size_t>(n), -1);
  std::vector<double> nearest(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
  double total = 0.0;
  for (const auto& [r, c] : w.path) {
    const double dist = d(r, c);
    total += dist;
    if (dist < nearest[static_cast<size_t>(r)])
      nearest[static_cast<size_t>(r)] = dist, w.match[static_cast<size_t>(r)] = c;
  }
  w.cost = total / static_cast<double>(w.path.size());
  return w;
}

}  // namespace synopsis
