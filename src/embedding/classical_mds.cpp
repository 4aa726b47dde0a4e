// Eigen must not spread its products over threads of its own: parallel_for hands out the tiles,
// and each tile must be computed the same way whatever the thread count.
#define EIGEN_DONT_PARALLELIZE

#include "embedding/classical_mds.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <random>
#include <sys/mman.h>
#include <vector>

#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {

namespace detail {

void* allocate_huge_pages(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  if (bytes == 0) return nullptr;
  const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
  void* p = std::aligned_alloc(kHuge, rounded);
  if (!p) throw std::bad_alloc();
  madvise(p, rounded, MADV_HUGEPAGE);  // where the kernel declines, nothing changes
  return p;
}

void release_huge_pages(void* p) { std::free(p); }

void check_dims(int dims, int points) {
  if (dims < 1 || dims >= points)
    throw InputError("embedding dimension " + std::to_string(dims) + " is out of range: " + std::to_string(points) +
                     " points allow 1 to " + std::to_string(points - 1));
}

void check_dissimilarity(const Eigen::MatrixXf& m, const std::string& name) {
  SYNOPSIS_CHECK_EQ(m.rows(), m.cols());
  const int n = static_cast<int>(m.rows());
  // Columns in parallel; each records its first fault (row i, or -1), so the message names the
  // same pair whatever the thread count.
  std::vector<int> first_bad(static_cast<size_t>(n), -1);
  parallel_for(n, [&](int begin, int end) {
    for (int j = begin; j < end; ++j)
      for (int i = 0; i <= j; ++i) {
        const float v = m(i, j);
        if (!std::isfinite(v) || v < 0.0f || v != m(j, i) || (i == j && v != 0.0f)) {
          first_bad[static_cast<size_t>(j)] = i;
          break;
        }
      }
  });
  for (int j = 0; j < n; ++j) {
    const int i = first_bad[static_cast<size_t>(j)];
    if (i < 0) continue;
    const float v = m(i, j);
    const std::string where =
        name + ": entry (" + std::to_string(i) + ", " + std::to_string(j) + ") = " + std::to_string(v);
    if (!std::isfinite(v)) throw InputError(where + " is not finite");
    if (v < 0.0f) throw InputError(where + " is negative");
    if (i == j) throw InputError(where + ": the diagonal must be 0");
    throw InputError(where + " but entry (" + std::to_string(j) + ", " + std::to_string(i) +
                     ") = " + std::to_string(m(j, i)) + ": the matrix must be symmetric");
  }
}

}  // namespace detail

namespace {

constexpr int kTile = 128;          // rows per product tile, fixed whatever the thread count
constexpr double kResidual = 1e-7;  // Ritz residual, relative to theta_1, that counts as converged
constexpr int kMaxRounds = 200;
constexpr std::uint64_t kSeed = 0x5eed;

using MatrixMap = Eigen::Map<Eigen::MatrixXd, Eigen::Aligned16>;

// b = -1/2 J Delta^2 J, column by column: b_ij = -1/2 (delta_ij^2 - r_i - r_j + g), r the row
// means of Delta^2 and g their mean.
void double_centre(const Eigen::MatrixXf& delta, MatrixMap& b) {
  const int n = static_cast<int>(delta.rows());
  Eigen::VectorXd mean(n);
  parallel_for(n, [&](int begin, int end) {
    for (int j = begin; j < end; ++j) mean[j] = delta.col(j).cast<double>().squaredNorm() / n;
  });
  const double grand = mean.sum() / n;
  parallel_for(n, [&](int begin, int end) {
    for (int j = begin; j < end; ++j)
      b.col(j) = -0.5 * (delta.col(j).cast<double>().array().square() - mean.array() - (mean[j] - grand));
  });
}

// B Q by tiles of rows; B is symmetric, so a tile of rows is a tile of columns transposed.
Eigen::MatrixXd product(const MatrixMap& b, const Eigen::MatrixXd& q) {
  const int n = static_cast<int>(b.rows());
  Eigen::MatrixXd z(n, q.cols());
  parallel_for((n + kTile - 1) / kTile, [&](int begin, int end) {
    for (int t = begin; t < end; ++t) {
      const int first = t * kTile, rows = std::min(kTile, n - first);
      z.middleRows(first, rows).noalias() = b.middleCols(first, rows).transpose() * q;
    }
  });
  return z;
}

Eigen::MatrixXd orthonormal(const Eigen::MatrixXd& z) {
  return Eigen::HouseholderQR<Eigen::MatrixXd>(z).householderQ() * Eigen::MatrixXd::Identity(z.rows(), z.cols());
}

// Uniform in [-1/2, 1/2) from the engine's bits, so the start is the same on every platform.
Eigen::MatrixXd start(int n, int width) {
  std::mt19937_64 rng(kSeed);
  Eigen::MatrixXd s(n, width);
  for (Eigen::Index k = 0; k < s.size(); ++k) s.data()[k] = static_cast<double>(rng() >> 11) * 0x1p-53 - 0.5;
  return s;
}

}  // namespace

Eigen::MatrixXd classical_mds(const Eigen::MatrixXf& dissimilarity, int dims) {
  detail::check_dissimilarity(dissimilarity, "dissimilarity matrix");
  const int n = static_cast<int>(dissimilarity.rows());
  detail::check_dims(dims, n);
  detail::HugeArray<double> storage(static_cast<size_t>(n) * n);
  MatrixMap b(storage.data(), n, n);
  double_centre(dissimilarity, b);

  const int width = std::min(n, 2 * dims + 8);
  Eigen::MatrixXd q = orthonormal(start(n, width));
  Eigen::VectorXd theta;  // Ritz values, largest first
  Eigen::MatrixXd vectors;
  for (int round = 1;; ++round) {
    const Eigen::MatrixXd z = product(b, q);
    const Eigen::MatrixXd h = q.transpose() * z;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (h + h.transpose()));
    theta = eigen.eigenvalues().reverse();
    const Eigen::MatrixXd u = eigen.eigenvectors().rowwise().reverse();
    vectors = q * u.leftCols(dims);
    const Eigen::MatrixXd bv = z * u.leftCols(dims);
    double residual = 0.0;
    for (int i = 0; i < dims; ++i) residual = std::max(residual, (bv.col(i) - theta[i] * vectors.col(i)).norm());
    if (residual <= kResidual * std::abs(theta[0]) || round == kMaxRounds) break;
    q = orthonormal(z * u);
  }

  Eigen::MatrixXd x(n, dims);
  for (int i = 0; i < dims; ++i) {
    Eigen::Index top = 0;
    for (Eigen::Index k = 1; k < n; ++k)
      if (std::abs(vectors(k, i)) > std::abs(vectors(top, i))) top = k;
    const double sign = vectors(top, i) < 0.0 ? -1.0 : 1.0;
    x.col(i) = sign * std::sqrt(std::max(theta[i], 0.0)) * vectors.col(i);
  }
  return x;
}

}  // namespace synopsis
