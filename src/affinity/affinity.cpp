// Eigen must not spread its products over threads of its own: parallel_for hands out the tiles,
// and each tile must be computed the same way whatever the thread count.
#define EIGEN_DONT_PARALLELIZE

#include "affinity/affinity.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <sys/mman.h>
#include <vector>

#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {

namespace {

constexpr double kRelativeVarianceFloor = 1e-3;
constexpr double kAbsoluteVarianceFloor = 1e-12;
constexpr int kTile = 128;  // fixed, so the work split never depends on the thread count

using Column = Eigen::Map<const Eigen::ArrayXd>;

std::string describe(const Aspect& aspect) { return std::string("aspect '") + aspect_name(aspect.kind) + "'"; }

void validate(const Aspect& aspect) {
  const Eigen::MatrixXd& x = aspect.features;
  if (x.rows() == 0) throw InputError(describe(aspect) + ": no analysis frames");
  std::vector<int> owners(static_cast<size_t>(x.cols()), 0);
  for (const FeatureBlock& b : aspect.blocks) {
    SYNOPSIS_CHECK(b.width > 0 && b.first_column >= 0 && b.first_column + b.width <= x.cols());
    SYNOPSIS_CHECK(!b.quaternion || b.width == 4);
    SYNOPSIS_CHECK(std::isfinite(b.weight) && b.weight >= 0.0);
    for (int c = b.first_column; c < b.first_column + b.width; ++c) ++owners[static_cast<size_t>(c)];
  }
  SYNOPSIS_CHECK(std::all_of(owners.begin(), owners.end(), [](int n) { return n == 1; }));
  for (Eigen::Index f = 0; f < x.rows(); ++f)
    if (!x.row(f).allFinite())
      throw InputError(describe(aspect) + ": analysis frame " + std::to_string(f) + " has a value that is not finite");
}

// The features with every quaternion on the hemisphere of its block's mean rotation. The mean is
// the principal eigenvector of sum q q^T, which treats q and -q alike.
Eigen::MatrixXd aligned_features(const Aspect& aspect) {
  Eigen::MatrixXd x = aspect.features;
  for (const FeatureBlock& b : aspect.blocks) {
    if (!b.quaternion) continue;
    auto q = x.middleCols(b.first_column, 4);
    const Eigen::Matrix4d scatter = q.transpose() * q;
    const Eigen::Vector4d mean = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(scatter).eigenvectors().col(3);
    for (Eigen::Index f = 0; f < q.rows(); ++f)
      if (q.row(f).dot(mean) < 0.0) q.row(f) *= -1.0;
  }
  return x;
}

// Eq. 2's factor; the dense matrix tabulates it with this same expression.
double time_decay(int frame_distance, int frames) { return std::exp(-static_cast<double>(frame_distance) / frames); }

// A fresh N x N matrix costs a page fault per 4 KiB on first touch: on the 2-core development VM
// about 17 us each, more than computing the entries. Asking for huge pages cuts the faults
// 512-fold; where the kernel declines, nothing changes.
Eigen::MatrixXf fresh_matrix(int n) {
  Eigen::MatrixXf m(n, n);
  constexpr uintptr_t kPage = 4096;
  const auto begin = (reinterpret_cast<uintptr_t>(m.data()) + kPage - 1) & ~(kPage - 1);
  const auto end = reinterpret_cast<uintptr_t>(m.data() + m.size()) & ~(kPage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  return m;
}

}  // namespace

AspectDistance::AspectDistance(const Aspect& aspect, const AffinityOptions& options)
    : frames_(static_cast<int>(aspect.features.rows())), time_window_(options.time_window) {
  validate(aspect);
  if (aspect.features.cols() == 0) {  // left out: distance 0 everywhere
    euclidean_.resize(frames_, 0);
    quaternions_.resize(frames_, 0);
    return;
  }
  const Eigen::MatrixXd x = aligned_features(aspect);
  const Eigen::RowVectorXd mean = x.colwise().mean();
  const Eigen::RowVectorXd variance = (x.rowwise() - mean).colwise().squaredNorm() / frames_;
  const double floor = std::max(kRelativeVarianceFloor * variance.mean(), kAbsoluteVarianceFloor);
  const auto constant = [&](int c) { return x.col(c).maxCoeff() == x.col(c).minCoeff(); };
  const auto scale = [&](const FeatureBlock& b, int c) { return std::sqrt(b.weight / std::max(variance[c], floor)); };

  // (column, scale) of what is kept. A constant Euclidean column is dropped outright; a quaternion
  // block only when all four are constant, since the -q branch still sees a constant column.
  std::vector<std::pair<int, double>> euclidean, quaternion;
  for (const FeatureBlock& b : aspect.blocks) {
    if (b.weight == 0.0) continue;
    const int end = b.first_column + b.width;
    if (b.quaternion) {
      bool moves = false;
      for (int c = b.first_column; c < end; ++c) moves = moves || !constant(c);
      if (moves)
        for (int c = b.first_column; c < end; ++c) quaternion.push_back({c, scale(b, c)});
    } else {
      for (int c = b.first_column; c < end; ++c)
        if (!constant(c)) euclidean.push_back({c, scale(b, c)});
    }
  }
  euclidean_.resize(frames_, static_cast<Eigen::Index>(euclidean.size()));
  for (size_t k = 0; k < euclidean.size(); ++k) {
    const auto [c, s] = euclidean[k];
    euclidean_.col(static_cast<Eigen::Index>(k)) = (x.col(c).array() - mean[c]) * s;
  }
  quaternions_.resize(frames_, static_cast<Eigen::Index>(quaternion.size()));
  for (size_t k = 0; k < quaternion.size(); ++k) {
    const auto [c, s] = quaternion[k];
    quaternions_.col(static_cast<Eigen::Index>(k)) = x.col(c) * s;
  }
}

double AspectDistance::window(int a, int b) const { return time_window_ ? time_decay(std::abs(a - b), frames_) : 1.0; }

double AspectDistance::operator()(int a, int b) const {
  SYNOPSIS_CHECK(a >= 0 && a < frames_ && b >= 0 && b < frames_);
  double d2 = (euclidean_.row(a) - euclidean_.row(b)).squaredNorm();
  for (Eigen::Index k = 0; k < quaternions_.cols(); k += 4) {
    const auto qa = quaternions_.row(a).segment<4>(k);
    const auto qb = quaternions_.row(b).segment<4>(k);
    d2 += std::min((qa - qb).squaredNorm(), (qa + qb).squaredNorm());
  }
  return window(a, b) * std::sqrt(d2);
}

// Tile by tile over the upper triangle, each tile mirrored into the lower one (exact symmetry).
// Every part is centred, so |a|^2 + |b|^2 - 2 a.b loses nothing to cancellation between
// near-identical poses. Euclidean columns are centred already; a quaternion block is centred on its
// mean m (u = q - m), which the sign-aware term allows once written as
//   min(|qa - qb|^2, |qa + qb|^2) = |ua|^2 + |ub|^2 - 2 (ua.ub - 2 min(0, qa.qb)),
//   qa.qb = ua.ub + m.ua + m.ub + |m|^2.
// This matters where a joint barely turns: w ~ 1 over a tiny sigma makes |q|^2 huge.
// The Euclidean dots of a tile are one GEMM; the quaternion ones run over contiguous frames, so
// the compiler vectorizes them.
Eigen::MatrixXf AspectDistance::matrix() const {
  const int n = frames_;
  const Eigen::Index blocks = quaternions_.cols() / 4;
  const Eigen::RowVectorXd mean = quaternions_.colwise().mean();
  const Eigen::MatrixXd u = quaternions_.rowwise() - mean;  // column-major: contiguous over frames
  Eigen::MatrixXd offset(n, blocks);                        // m.u per frame and block
  Eigen::VectorXd mean_norm(blocks);                        // |m|^2 per block
  for (Eigen::Index k = 0; k < blocks; ++k) {
    offset.col(k) = u.middleCols(4 * k, 4) * mean.segment(4 * k, 4).transpose();
    mean_norm[k] = mean.segment(4 * k, 4).squaredNorm();
  }
  Eigen::VectorXd norms(n);
  for (int f = 0; f < n; ++f) norms[f] = euclidean_.row(f).squaredNorm() + u.row(f).squaredNorm();
  Eigen::ArrayXd decay(n);
  for (int d = 0; d < n; ++d) decay[d] = time_window_ ? time_decay(d, n) : 1.0;

  const int tiles = (n + kTile - 1) / kTile;
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < tiles; ++i)
    for (int j = i; j < tiles; ++j) pairs.push_back({i, j});

  Eigen::MatrixXf out = fresh_matrix(n);
  parallel_for(static_cast<int>(pairs.size()), [&](int begin, int end) {
    Eigen::MatrixXd dots;
    for (int p = begin; p < end; ++p) {
      const int i0 = pairs[static_cast<size_t>(p)].first * kTile, j0 = pairs[static_cast<size_t>(p)].second * kTile;
      const int ni = std::min(kTile, n - i0), nj = std::min(kTile, n - j0);
      if (euclidean_.cols() > 0)
        dots.noalias() = euclidean_.middleRows(i0, ni) * euclidean_.middleRows(j0, nj).transpose();
      else dots.setZero(ni, nj);
      for (Eigen::Index k = 0; k < blocks; ++k) {
        const Column a0(&u(i0, 4 * k), ni), a1(&u(i0, 4 * k + 1), ni), a2(&u(i0, 4 * k + 2), ni),
            a3(&u(i0, 4 * k + 3), ni);
        const Column pa(&offset(i0, k), ni);
        for (int jb = 0; jb < nj; ++jb) {
          const int b = j0 + jb;
          const double b0 = u(b, 4 * k), b1 = u(b, 4 * k + 1), b2 = u(b, 4 * k + 2), b3 = u(b, 4 * k + 3);
          const double pb = offset(b, k) + mean_norm[k];
          const auto g = b0 * a0 + b1 * a1 + b2 * a2 + b3 * a3;
          Eigen::Map<Eigen::ArrayXd>(&dots(0, jb), ni) += g - 2.0 * (g + pa + pb).min(0.0);
        }
      }
      // The entries above the diagonal (a < b), a column at a time, then their mirror images.
      for (int jb = 0; jb < nj; ++jb) {
        const int b = j0 + jb, rows = i0 == j0 ? jb : ni;
        if (rows == 0) continue;
        const auto d2 = norms.segment(i0, rows).array() + norms[b] - 2.0 * dots.col(jb).head(rows).array();
        const auto window = Column(decay.data() + (b - i0 - rows + 1), rows).reverse();  // decay[b - a]
        out.col(b).segment(i0, rows) = (window * d2.max(0.0).sqrt()).cast<float>();
      }
      for (int jb = 0; jb < nj; ++jb) {
        const int b = j0 + jb, rows = i0 == j0 ? jb : ni;
        for (int ia = 0; ia < rows; ++ia) out(b, i0 + ia) = out(i0 + ia, b);
      }
      if (i0 == j0)
        for (int ia = 0; ia < ni; ++ia) out(i0 + ia, i0 + ia) = 0.0f;
    }
  });
  return out;
}

Eigen::MatrixXd AspectDistance::features() const {
  Eigen::MatrixXd out(frames_, euclidean_.cols() + quaternions_.cols());
  out.leftCols(euclidean_.cols()) = euclidean_;
  out.rightCols(quaternions_.cols()) = quaternions_.rowwise() - quaternions_.colwise().mean();
  return out;
}

Eigen::MatrixXf affinity_matrix(const Aspect& aspect, const AffinityOptions& options) {
  return AspectDistance(aspect, options).matrix();
}

std::array<Eigen::MatrixXf, kAspectCount> affinity_matrices(const Aspects& aspects, const AffinityOptions& options) {
  std::array<Eigen::MatrixXf, kAspectCount> out;
  for (AspectKind kind : kAllAspects) {
    SYNOPSIS_CHECK_EQ(aspects[kind].features.rows(), aspects.frame_count());
    out[static_cast<size_t>(kind)] = affinity_matrix(aspects[kind], options);
  }
  return out;
}

}  // namespace synopsis
