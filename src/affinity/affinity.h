// affinity.h — the affinity matrices of paper section 4.2: how unlike two poses are, per aspect.
//
// The distance (Eq. 1). For one Aspect and analysis frames a, b:
//   D(a, b) = sqrt( sum over blocks j of b_j sum over columns c of j of (x_ac - x_bc)^2 / sigma_c^2 )
// Eq. 1 as printed is the sum itself, a squared distance. synopsis keeps its square root, which is
// a true metric (metric MDS needs one); non-metric MDS sees only the order of the distances,
// which the root does not change. High values are dissimilar poses ("hot" in Figure 4).
//
// sigma_c^2: the variance (1/N) of column c over the analysis frames, floored at
//   max(1e-3 x the mean of the aspect's column variances, 1e-12).
//   The relative floor keeps a coordinate that barely moves from turning its noise into large
//   distances; the absolute one guards an aspect in which nothing moves. A constant column (all
//   frames equal) contributes exactly nothing, whatever its floor.
//
// Quaternion blocks (FeatureBlock::quaternion): q and -q are the same rotation, so such a block
// contributes min over s in {+1, -1} of sum_c (x_ac - s x_bc)^2 / sigma_c^2. Its sigma_c are
// measured after flipping every frame's quaternion into the hemisphere of the block's mean
// rotation (the principal eigenvector of sum q q^T), so sign flips in the data do not inflate
// them. The result does not change if any frame's q is replaced by -q.
//
// Time window (Eq. 2), optional: D^(a, b) = exp(-|a - b| / N) D(a, b), N = the frame count.
//
// Two ways to evaluate, one value:
//   AspectDistance(aspect)(a, b)  any one pair in O(columns), no N x N storage: for the sparse
//                                 pairs a scalable embedding of a long clip needs
//   affinity_matrix(aspect)       all pairs: N x N floats, symmetric, zero diagonal; Gram
//                                 matrices (GEMM) in double precision, in parallel
// Both give the same distance up to float rounding (relative 1e-6).
//
// Determinism: the dense matrix is cut into fixed 128-frame tiles whatever the thread count, and
// Eigen's own threading is off in this stage, so 1 thread or many give the same bytes.
//
// An aspect with no columns (every joint weighed 0: the user left the aspect out) has distance 0
// everywhere, like an aspect that never moves; the embedding then leaves it out.
//
// Errors: an aspect with no frames, or with a value that is not finite, throws InputError naming
// the aspect (it comes from the user's clip). Blocks that do not cover the
// columns exactly once, a quaternion block not 4 wide, or a negative weight fail SYNOPSIS_CHECK
// (blocks come from compute_aspects).
#pragma once

#include <Eigen/Core>
#include <array>

#include "aspects/aspects.h"

namespace synopsis {

struct AffinityOptions {
  bool time_window = false;  // Eq. 2: damp the distances of temporally distant frames
};

// The distances of one aspect, ready for any pair. Holds the standardized features (N x columns
// doubles), not the matrix.
class AspectDistance {
 public:
  explicit AspectDistance(const Aspect& aspect, const AffinityOptions& options = {});

  int frame_count() const { return frames_; }

  // D(a, b), or D^(a, b) with the time window; a and b in [0, frame_count()).
  double operator()(int a, int b) const;

  // All pairs at once.
  Eigen::MatrixXf matrix() const;

  // The standardized features themselves, one row a frame, every column centred: the Euclidean
  // columns, then the quaternion ones. The Euclidean distance between rows a and b is D(a, b)
  // without the time window, except that a quaternion block compares qa with qb as aligned
  // (both on the mean's hemisphere) instead of taking the sign-aware minimum; the two agree
  // wherever the block's scaled qa.qb >= 0. For the unreduced curve and PCA (stacked_features.h).
  Eigen::MatrixXd features() const;

 private:
  double window(int a, int b) const;

  int frames_ = 0;
  bool time_window_ = false;
  // Columns scaled by sqrt(b_j) / sigma_c, so Eq. 1 is a plain Euclidean distance in them; one
  // row a frame. Euclidean columns are centred; quaternions are aligned but not centred (the sign
  // test needs the origin), 4 columns a block. Left out: blocks of weight 0, constant Euclidean
  // columns, quaternion blocks that never turn.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> euclidean_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> quaternions_;
};

Eigen::MatrixXf affinity_matrix(const Aspect& aspect, const AffinityOptions& options = {});

// One matrix per aspect, in AspectKind order.
std::array<Eigen::MatrixXf, kAspectCount> affinity_matrices(const Aspects& aspects,
                                                            const AffinityOptions& options = {});

}  // namespace synopsis
