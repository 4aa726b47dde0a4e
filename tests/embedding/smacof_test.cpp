// Classical MDS and SMACOF on problems with known answers: distances of real configurations
// are recovered, monotone transforms change nothing non-metric, ties cost nothing, and the
// bytes do not depend on the thread count.
#include "embedding/smacof.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "embedding/isotonic.h"
#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

Eigen::MatrixXd random_points(int n, int dims, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd x(n, dims);
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = g(rng);
  return x;
}

Eigen::MatrixXd distances(const Eigen::MatrixXd& x) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd d(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) d(i, j) = (x.row(i) - x.row(j)).norm();
  return d;
}

Eigen::MatrixXf as_float(const Eigen::MatrixXd& m) { return m.cast<float>(); }

// Euclidean distances with multiplicative noise (symmetric), so no configuration fits exactly.
Eigen::MatrixXf noisy_distances(const Eigen::MatrixXd& x, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(1.0 - noise, 1.0 + noise);
  Eigen::MatrixXd d = distances(x);
  for (Eigen::Index j = 0; j < d.cols(); ++j)
    for (Eigen::Index i = 0; i < j; ++i) d(j, i) = d(i, j) *= u(rng);
  return as_float(d);
}

// min over rotations/reflections R and scales s of |a - s b R| / |a|, both centred.
double procrustes_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::MatrixXd ac = a.rowwise() - a.colwise().mean(), bc = b.rowwise() - b.colwise().mean();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(bc.transpose() * ac, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::MatrixXd r = svd.matrixU() * svd.matrixV().transpose();
  const double s = svd.singularValues().sum() / bc.squaredNorm();
  return (ac - s * bc * r).norm() / ac.norm();
}

// Kruskal stress-1 of `x` against `delta`, computed the slow way: pairs sorted by (delta, e),
// the isotonic fit, sqrt(sum (fit - e)^2 / sum e^2).
double nonmetric_stress(const Eigen::MatrixXf& delta, const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd e = distances(x);
  std::vector<std::pair<double, double>> pairs;  // (delta, e)
  for (Eigen::Index j = 0; j < e.cols(); ++j)
    for (Eigen::Index i = 0; i < j; ++i) pairs.emplace_back(delta(i, j), e(i, j));
  std::sort(pairs.begin(), pairs.end());
  std::vector<double> y;
  for (const auto& p : pairs) y.push_back(p.second);
  std::vector<double> z(y.size());
  isotonic_regression(y, {}, z);
  double r = 0.0, s = 0.0;
  for (size_t t = 0; t < y.size(); ++t) r += (z[t] - y[t]) * (z[t] - y[t]), s += y[t] * y[t];
  return std::sqrt(r / s);
}

std::vector<Eigen::MatrixXf> one(const Eigen::MatrixXf& m) { return {m}; }

TEST(ClassicalMds, ReproducesEuclideanDistances) {
  const Eigen::MatrixXd x = random_points(60, 3, 1);
  const Eigen::MatrixXd d = distances(x);
  const Eigen::MatrixXd y = classical_mds(as_float(d), 3);
  ASSERT_EQ(y.rows(), 60);
  ASSERT_EQ(y.cols(), 3);
  EXPECT_LT((distances(y) - d).cwiseAbs().maxCoeff(), 1e-5 * d.maxCoeff());
  EXPECT_LT(procrustes_residual(x, y), 1e-6);
  // Centred, and each column's largest-magnitude entry is positive.
  EXPECT_LT(y.colwise().sum().cwiseAbs().maxCoeff(), 1e-9);
  for (int c = 0; c < 3; ++c) {
    Eigen::Index top = 0;
    y.col(c).cwiseAbs().maxCoeff(&top);
    EXPECT_GT(y(top, c), 0.0);
  }
  // The columns come by decreasing variance (eigenvalue).
  EXPECT_GE(y.col(0).squaredNorm(), y.col(1).squaredNorm());
  EXPECT_GE(y.col(1).squaredNorm(), y.col(2).squaredNorm());
}

TEST(ClassicalMds, LargeProblemUsesTheSubspaceIterationAndStaysExact) {
  // N = 700 > the block of 2d + 8 vectors: the iterative path on a matrix of rank 4.
  const Eigen::MatrixXd x = random_points(700, 4, 2);
  const Eigen::MatrixXd d = distances(x);
  const Eigen::MatrixXd y = classical_mds(as_float(d), 4);
  EXPECT_LT((distances(y) - d).cwiseAbs().maxCoeff(), 1e-5 * d.maxCoeff());
  // Asking for fewer dimensions gives the leading columns of the same solution.
  const Eigen::MatrixXd y2 = classical_mds(as_float(d), 2);
  EXPECT_LT((y2 - y.leftCols(2)).cwiseAbs().maxCoeff(), 1e-6 * y.cwiseAbs().maxCoeff());
}

TEST(Smacof, MetricRecoversAKnownConfiguration) {
  const Eigen::MatrixXd x = random_points(50, 3, 3);
  const Eigen::MatrixXf delta = as_float(distances(x));
  // A poor start (2 of 3 classical dimensions, plus a small third one), so SMACOF has work to do.
  Eigen::MatrixXd start = classical_mds(delta, 3);
  start.col(2) *= 0.3;
  const SmacofResult r = smacof(one(delta), start, {.metric = true, .tolerance = 1e-10, .max_iterations = 2000});
  EXPECT_LT(r.stress, 1e-4);
  EXPECT_LT(r.history.back(), 1e-4);
  EXPECT_LT(procrustes_residual(x, r.points), 1e-4);
  EXPECT_TRUE(r.converged);
}

TEST(Smacof, NonMetricRecoversAKnownConfiguration) {
  const Eigen::MatrixXd x = random_points(50, 3, 4);
  const Eigen::MatrixXf delta = as_float(distances(x));
  // Classical MDS of the squares (a monotone transform) is only roughly right.
  const Eigen::MatrixXf squared = delta.array().square().matrix();
  const SmacofResult r = smacof(one(squared), classical_mds(squared, 3), {.tolerance = 1e-10, .max_iterations = 3000});
  EXPECT_LT(r.stress, 1e-4);
  // The order of 1,225 distances pins 50 points down to a few parts in 1,000, not further.
  EXPECT_LT(procrustes_residual(x, r.points), 5e-3);
  EXPECT_NEAR(r.per_matrix[0], nonmetric_stress(squared, r.points), 1e-6);
}

TEST(Smacof, NonMetricIgnoresMonotoneTransforms) {
  const Eigen::MatrixXd x = random_points(80, 4, 5);
  const Eigen::MatrixXf delta = noisy_distances(x, 0.2, 6);
  const Eigen::MatrixXd start = classical_mds(delta, 3);
  const SmacofResult base = smacof(one(delta), start, {});
  EXPECT_GT(base.stress, 0.01);  // a real fit, not a trivial one
  EXPECT_NEAR(base.per_matrix[0], nonmetric_stress(delta, base.points), 1e-6);
  // Transformed in double, so that distinct values stay distinct in float; exp - 1 keeps the
  // diagonal 0.
  const Eigen::MatrixXd wide = delta.cast<double>();
  for (const Eigen::MatrixXf& transformed : {as_float(wide.array().cube().matrix()),
                                             as_float(wide.array().exp().matrix() - Eigen::MatrixXd::Ones(80, 80))}) {
    const SmacofResult r = smacof(one(transformed), start, {});
    EXPECT_EQ(r.iterations, base.iterations);
    EXPECT_NEAR(r.stress, base.stress, 1e-9);
    EXPECT_LT((r.points - base.points).cwiseAbs().maxCoeff(), 1e-6 * base.points.cwiseAbs().maxCoeff());
  }
}

TEST(Smacof, ReplicatedMonotoneCopiesFitExactly) {
  const Eigen::MatrixXd x = random_points(50, 3, 7);
  const Eigen::MatrixXf delta = as_float(distances(x));
  const Eigen::MatrixXf warped = as_float(distances(x).array().pow(1.7).matrix() * 40.0);
  const std::vector<Eigen::MatrixXf> both{delta, warped};
  const SmacofResult r = smacof(both, classical_mds(delta, 3), {.tolerance = 1e-10, .max_iterations = 3000});
  ASSERT_EQ(r.per_matrix.size(), 2u);
  EXPECT_LT(r.per_matrix[0], 1e-4);
  EXPECT_LT(r.per_matrix[1], 1e-4);
  EXPECT_LT(procrustes_residual(x, r.points), 5e-3);
}

TEST(Smacof, ReplicatedFitsEveryMatrixAtOnce) {
  // Two views that disagree: the shared configuration is a compromise, each matrix a bit off,
  // and the pooled stress is the root mean square of the two.
  const Eigen::MatrixXd x = random_points(60, 3, 8);
  const std::vector<Eigen::MatrixXf> views{noisy_distances(x, 0.3, 9), noisy_distances(x, 0.3, 10)};
  const SmacofResult r = smacof(views, classical_mds(views[0], 3), {});
  EXPECT_GT(r.per_matrix[0], 0.01);
  EXPECT_GT(r.per_matrix[1], 0.01);
  EXPECT_NEAR(r.stress, std::sqrt((r.per_matrix[0] * r.per_matrix[0] + r.per_matrix[1] * r.per_matrix[1]) / 2), 1e-12);
  EXPECT_NEAR(r.per_matrix[0], nonmetric_stress(views[0], r.points), 1e-6);
  EXPECT_NEAR(r.per_matrix[1], nonmetric_stress(views[1], r.points), 1e-6);
}

Eigen::MatrixXf random_missing(int n, double fraction, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution missing(fraction);
  Eigen::MatrixXf w = Eigen::MatrixXf::Ones(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < j; ++i)
      if (missing(rng)) w(i, j) = w(j, i) = 0.0f;
  return w;
}

TEST(Smacof, MissingPairsStillRecover) {
  const Eigen::MatrixXd x = random_points(50, 3, 11);
  const Eigen::MatrixXd d = distances(x);
  const Eigen::MatrixXf w = random_missing(50, 0.3, 12);
  // The missing pairs hold nonsense, which must not matter.
  Eigen::MatrixXd garbage = d;
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 50; ++i)
      if (w(i, j) == 0.0f) garbage(i, j) = 100.0;
  const Eigen::MatrixXf delta = as_float(garbage);
  Eigen::MatrixXd start = classical_mds(as_float(d), 3);
  start += 0.2 * random_points(50, 3, 13);
  for (const bool metric : {true, false}) {
    const SmacofResult r = smacof(one(delta), start, {.metric = metric, .tolerance = 1e-10, .max_iterations = 3000}, w);
    EXPECT_LT(r.stress, 1e-4) << metric;
    EXPECT_LT(procrustes_residual(x, r.points), metric ? 1e-4 : 5e-3) << metric;
  }
}

TEST(Smacof, EqualWeightsTakeTheGeneralPathToTheSameAnswer) {
  // Weights all 2 are not all 1, so V^+ is computed; the minimiser is the same up to the scale
  // 1 / sqrt(2) that the fixed norm sum w dhat^2 = N(N-1)/2 implies.
  const Eigen::MatrixXd x = random_points(40, 3, 14);
  const Eigen::MatrixXf delta = noisy_distances(x, 0.2, 15);
  const Eigen::MatrixXd start = classical_mds(delta, 2);
  for (const bool metric : {true, false}) {
    const SmacofOptions options{.metric = metric, .tolerance = 1e-12, .max_iterations = 2000};
    const SmacofResult unit = smacof(one(delta), start, options);
    const SmacofResult two = smacof(one(delta), start, options, Eigen::MatrixXf::Constant(40, 40, 2.0f));
    EXPECT_NEAR(unit.stress, two.stress, 1e-7) << metric;
    EXPECT_NEAR(unit.points.norm(), std::sqrt(2.0) * two.points.norm(), 1e-5 * unit.points.norm()) << metric;
    EXPECT_LT(procrustes_residual(unit.points, two.points), 1e-3) << metric;  // a flat minimum
  }
}

TEST(Smacof, StressNeverIncreases) {
  const Eigen::MatrixXd x = random_points(100, 5, 16);
  const std::vector<Eigen::MatrixXf> views{noisy_distances(x, 0.3, 17), noisy_distances(x, 0.3, 18)};
  Eigen::MatrixXd start = random_points(100, 2, 19);  // a random start: a long descent
  for (const bool metric : {true, false}) {
    const SmacofResult r = smacof(views, start, {.metric = metric, .tolerance = 0.0, .max_iterations = 200});
    ASSERT_EQ(r.history.size(), static_cast<size_t>(r.iterations));
    EXPECT_GT(r.history.front(), 1.2 * r.history.back()) << metric;
    for (size_t t = 1; t < r.history.size(); ++t)
      ASSERT_LE(r.history[t], r.history[t - 1] * (1 + 1e-9)) << metric << " " << t;
  }
}

TEST(Smacof, ConvergesBeforeTheCapOnANormalProblem) {
  const Eigen::MatrixXd x = random_points(200, 6, 20);
  const std::vector<Eigen::MatrixXf> views{noisy_distances(x, 0.2, 21), noisy_distances(x, 0.4, 22)};
  for (const bool metric : {true, false}) {
    const SmacofResult r = smacof(views, classical_mds(views[0], 4), {.metric = metric});
    EXPECT_TRUE(r.converged) << metric;
    EXPECT_LT(r.iterations, 300) << metric;
    // Stopped because the last 5 iterations gained less than 1e-6 of the stress each.
    const size_t t = r.history.size() - 1;
    ASSERT_GE(t, 5u);
    EXPECT_LE(r.history[t - 5] - r.history[t], 5e-6 * r.history[t - 5]);
    EXPECT_GT(r.history[t - 6] - r.history[t - 1], 5e-6 * r.history[t - 6]);
  }
}

TEST(Smacof, PrimaryTiesCostNothing) {
  // Points 0, 1, 2, 4 on a line have distances 1, 2, 4, 1, 3, 2 (pairs 01 02 03 12 13 23). The
  // configuration 0, 1, 2.5, 4 breaks the tie of 02 and 23 (2.5 against 1.5), and of 01 and 12,
  // yet ordering the tied pairs by distance makes its distances monotone in delta: stress 0.
  Eigen::MatrixXd line(4, 1);
  line << 0, 1, 2, 4;
  const Eigen::MatrixXf delta = as_float(distances(line));
  Eigen::MatrixXd start(4, 1);
  start << 0, 1, 2.5, 4;
  const SmacofResult r = smacof(one(delta), start, {});
  EXPECT_LT(r.stress, 1e-7);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(procrustes_residual(start, r.points), 1e-6);  // nothing to move
  // All pairs tied (one run of 1,225): any configuration fits, a random one included.
  const Eigen::MatrixXf constant = Eigen::MatrixXf::Ones(50, 50) - Eigen::MatrixXf::Identity(50, 50);
  const SmacofResult any = smacof(one(constant), random_points(50, 3, 30), {});
  EXPECT_LT(any.stress, 1e-7);
  EXPECT_TRUE(any.converged);
}

TEST(Smacof, AMatrixThatNeverMovesIsLeftOut) {
  const Eigen::MatrixXd x = random_points(30, 3, 23);
  const Eigen::MatrixXf delta = as_float(distances(x));
  const std::vector<Eigen::MatrixXf> views{Eigen::MatrixXf::Zero(30, 30), delta};
  const Eigen::MatrixXd start = classical_mds(delta, 3);
  for (const bool metric : {true, false}) {
    const SmacofResult with = smacof(views, start, {.metric = metric});
    const SmacofResult alone = smacof(one(delta), start, {.metric = metric});
    EXPECT_EQ(with.per_matrix[0], 0.0);
    EXPECT_EQ(with.per_matrix[1], alone.per_matrix[0]);
    EXPECT_EQ(with.points, alone.points);
  }
}

TEST(Smacof, SameBytesOnOneOrTwoThreads) {
  const Eigen::MatrixXd x = random_points(300, 6, 24);
  const std::vector<Eigen::MatrixXf> views{noisy_distances(x, 0.3, 25), noisy_distances(x, 0.3, 26),
                                           noisy_distances(x, 0.3, 27)};
  const Eigen::MatrixXf w = random_missing(300, 0.1, 28);
  for (const bool metric : {true, false})
    for (const bool weighted : {false, true}) {
      std::vector<SmacofResult> runs;
      Eigen::MatrixXd start;
      for (const int threads : {1, 2}) {
        set_thread_count(threads);
        start = classical_mds(views[0], 5);
        runs.push_back(
            smacof(views, start, {.metric = metric, .max_iterations = 40}, weighted ? w : Eigen::MatrixXf()));
      }
      set_thread_count(0);
      EXPECT_EQ(runs[0].points, runs[1].points) << metric << weighted;
      EXPECT_EQ(runs[0].history, runs[1].history) << metric << weighted;
      EXPECT_EQ(runs[0].per_matrix, runs[1].per_matrix) << metric << weighted;
    }
  set_thread_count(1);
  const Eigen::MatrixXd one_thread = classical_mds(views[1], 6);
  set_thread_count(2);
  const Eigen::MatrixXd two_threads = classical_mds(views[1], 6);
  set_thread_count(0);
  EXPECT_EQ(one_thread, two_threads);
}

TEST(Smacof, RejectsWhatItCannotFit) {
  const Eigen::MatrixXd x = random_points(10, 2, 29);
  const Eigen::MatrixXf delta = as_float(distances(x));
  const Eigen::MatrixXd start = x;
  // The user's requests and data: InputError.
  EXPECT_THROW(classical_mds(delta, 0), InputError);
  EXPECT_THROW(classical_mds(delta, 10), InputError);
  EXPECT_THROW(smacof(one(delta), Eigen::MatrixXd::Zero(10, 0), {}), InputError);
  EXPECT_THROW(smacof(one(delta), random_points(10, 10, 1), {}), InputError);
  Eigen::MatrixXf bad = delta;
  bad(2, 5) = bad(5, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(smacof(one(bad), start, {}), InputError);
  EXPECT_THROW(classical_mds(bad, 2), InputError);
  bad = delta;
  bad(2, 5) = bad(5, 2) = -1.0f;
  EXPECT_THROW(smacof(one(bad), start, {}), InputError);
  bad = delta;
  bad(2, 5) += 1.0f;
  EXPECT_THROW(smacof(one(bad), start, {}), InputError);
  bad = delta;
  bad(3, 3) = 1.0f;
  EXPECT_THROW(classical_mds(bad, 2), InputError);
  EXPECT_THROW(smacof(one(Eigen::MatrixXf::Zero(10, 10)), start, {}), InputError);
  EXPECT_THROW(smacof(one(delta), start, {.tolerance = -1.0}), InputError);
  EXPECT_THROW(smacof(one(delta), start, {.max_iterations = 0}), InputError);
  Eigen::MatrixXf split = Eigen::MatrixXf::Ones(10, 10);  // points 0-4 and 5-9 never meet
  split.topRightCorner(5, 5).setZero();
  split.bottomLeftCorner(5, 5).setZero();
  EXPECT_THROW(smacof(one(delta), start, {}, split), InputError);
  // How the caller put the arguments together: SYNOPSIS_CHECK.
  EXPECT_THROW(smacof({}, start, {}), InternalError);
  EXPECT_THROW(classical_mds(Eigen::MatrixXf::Zero(10, 9), 2), InternalError);
  const std::vector<Eigen::MatrixXf> mismatched{delta, as_float(distances(random_points(9, 2, 2)))};
  EXPECT_THROW(smacof(mismatched, start, {}), InternalError);
  EXPECT_THROW(smacof(one(delta), random_points(9, 2, 3), {}), InternalError);
  EXPECT_THROW(smacof(one(delta), Eigen::MatrixXd::Zero(10, 2), {}), InternalError);  // all points equal
  EXPECT_THROW(smacof(one(delta), start, {}, Eigen::MatrixXf::Ones(9, 9)), InternalError);
  Eigen::MatrixXf negative = Eigen::MatrixXf::Ones(10, 10);
  negative(1, 2) = negative(2, 1) = -1.0f;
  EXPECT_THROW(smacof(one(delta), start, {}, negative), InternalError);
}

}  // namespace
}  // namespace synopsis
