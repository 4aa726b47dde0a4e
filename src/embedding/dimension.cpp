#include "embedding/dimension.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {

namespace {

using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Work on column j of the upper triangle is the pairs (i, j), i < j. Task t takes columns t and
// n - 1 - t, so every task has about n pairs; sums are per task and added in task order, which
// keeps the result independent of the thread count.
int column_tasks(int n) { return (n + 1) / 2; }

template <typename Body>
void for_columns_of_task(int n, int task, Body&& body) {
  body(task);
  if (n - 1 - task != task) body(n - 1 - task);
}

// e_ij for i < j of column j.
Eigen::ArrayXd column_distances(const Eigen::MatrixXd& points, int j) {
  Eigen::ArrayXd e2 = Eigen::ArrayXd::Zero(j);
  for (Eigen::Index c = 0; c < points.cols(); ++c) e2 += (points.col(c).head(j).array() - points(j, c)).square();
  return e2.sqrt();
}

}  // namespace

Fit fit_from_residuals(const std::array<double, kAspectCount>& residuals, double sum_e2) {
  Fit fit;
  double total = 0.0;
  int active = 0;
  for (size_t k = 0; k < residuals.size(); ++k) {
    if (residuals[k] < 0.0) continue;
    ++active;
    total += residuals[k];
    fit.per_matrix[k] = sum_e2 > 0.0 ? std::sqrt(residuals[k] / sum_e2) : 1.0;
  }
  if (active > 0) fit.overall = sum_e2 > 0.0 ? std::sqrt(total / (active * sum_e2)) : 1.0;
  return fit;
}

// Each matrix's residual at its best multiple b delta: sum e^2 - (sum delta e)^2 / sum delta^2.
std::vector<Fit> metric_fits(std::span<const double> sums, int dims, int matrices) {
  const int m = matrices;
  SYNOPSIS_CHECK(static_cast<int>(sums.size()) == dims * m + dims + m);
  const double* delta2 = sums.data() + dims * m + dims;
  std::vector<Fit> out;
  for (int d = 0; d < dims; ++d) {
    const double e2 = sums[dims * m + d];
    std::array<double, kAspectCount> residuals;
    residuals.fill(-1.0);
    for (int k = 0; k < m; ++k) {
      const double de = sums[d * m + k];
      if (delta2[k] > 0.0) residuals[k] = std::max(0.0, e2 - de * de / delta2[k]);
    }
    out.push_back(fit_from_residuals(residuals, e2));
  }
  return out;
}

// PAV replaces each block by its mean, so sum dhat (e - dhat) = 0 and the residual is
// sum e^2 - sum dhat^2: no copy of e is needed.
double nonmetric_residual(std::span<double> e, std::span<IsotonicPool> pools) {
  double before = 0.0, after = 0.0;
  for (double v : e) before += v * v;
  isotonic_regression(e, {}, e, pools);
  for (double v : e) after += v * v;
  return std::max(0.0, before - after);
}

std::vector<Fit> metric_fit_by_dimension(std::span<const Eigen::MatrixXf> matrices, const Eigen::MatrixXd& nested) {
  const int K = static_cast<int>(matrices.size());
  SYNOPSIS_CHECK(K >= 1 && K <= kAspectCount);
  const int n = static_cast<int>(nested.rows()), dims = static_cast<int>(nested.cols());
  // Per task, the sums metric_fits reads.
  const int width = dims * K + dims + K;
  const int tasks = column_tasks(n);
  std::vector<double> sums(static_cast<size_t>(tasks) * width, 0.0);
  parallel_for(tasks, [&](int begin, int end) {
    std::array<Eigen::ArrayXd, kAspectCount> delta;
    for (int t = begin; t < end; ++t) {
      double* s = &sums[static_cast<size_t>(t) * width];
      for_columns_of_task(n, t, [&](int j) {
        for (int k = 0; k < K; ++k) {
          delta[k] = matrices[k].col(j).head(j).cast<double>().array();
          s[dims * K + dims + k] += delta[k].square().sum();
        }
        Eigen::ArrayXd e2 = Eigen::ArrayXd::Zero(j);
        for (int d = 0; d < dims; ++d) {
          e2 += (nested.col(d).head(j).array() - nested(j, d)).square();
          const Eigen::ArrayXd e = e2.sqrt();
          for (int k = 0; k < K; ++k) s[d * K + k] += (delta[k] * e).sum();
          s[dims * K + d] += e2.sum();
        }
      });
    }
  });
  std::vector<double> total(static_cast<size_t>(width), 0.0);
  for (int t = 0; t < tasks; ++t)
    for (int w = 0; w < width; ++w) total[w] += sums[static_cast<size_t>(t) * width + w];
  return metric_fits(total, dims, K);
}

Fit full_fit(std::span<const Eigen::MatrixXf> matrices, const Eigen::MatrixXd& points, bool metric) {
  if (metric) return metric_fit_by_dimension(matrices, points).back();
  const int n = static_cast<int>(points.rows()), count = static_cast<int>(matrices.size());
  SYNOPSIS_CHECK(count >= 1 && count <= kAspectCount);
  SYNOPSIS_CHECK(static_cast<std::uint64_t>(n) * (n - 1) / 2 <= 0xffffffffu);  // pair numbers fit the sort key
  // Pair (i, j), i < j, is number j (j - 1) / 2 + i: column by column through the upper triangle.
  std::vector<double> e(static_cast<size_t>(n) * (n - 1) / 2);
  parallel_for(n, [&](int begin, int end) {
    for (int j = begin; j < end; ++j)
      Eigen::Map<Eigen::ArrayXd>(&e[static_cast<size_t>(j) * (j - 1) / 2], j) = column_distances(points, j);
  });
  double sum_e2 = 0.0;
  for (double v : e) sum_e2 += v * v;
  std::array<double, kAspectCount> residuals;
  residuals.fill(-1.0);
  parallel_for(count, [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      // Distances are >= 0, so their float bits sort as integers; the pair number breaks ties.
      std::vector<std::uint64_t> order(e.size());
      bool moves = false;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < j; ++i) {
          const float delta = matrices[k](i, j);
          moves = moves || delta != 0.0f;
          const std::uint64_t p = static_cast<std::uint64_t>(j) * (j - 1) / 2 + i;
          order[p] = static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(delta)) << 32 | p;
        }
      std::sort(order.begin(), order.end());
      std::vector<double> fitted(e.size());
      for (size_t q = 0; q < order.size(); ++q) fitted[q] = e[order[q] & 0xffffffffu];
      residuals[k] = moves ? nonmetric_residual(fitted) : -1.0;
    }
  });
  return fit_from_residuals(residuals, sum_e2);
}

int choose_dimension(std::span<const double> by_dimension, int max_dims) {
  SYNOPSIS_CHECK(max_dims >= 1);
  const int top = std::min(kMaxAutoDimensions, max_dims);
  if (by_dimension.empty()) return top;
  const double plateau = by_dimension.back() * (1.0 + kPlateauFraction) + kNegligibleStress;
  for (int d = kMinAutoDimensions; d < top && d <= static_cast<int>(by_dimension.size()); ++d)
    if (by_dimension[d - 1] <= plateau) return d;
  return top;
}

}  // namespace synopsis
