// The unreduced curve (raw) and PCA: known answers.
#include "embedding/stacked_features.h"

#include <Eigen/Geometry>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "affinity/affinity.h"

namespace synopsis {
namespace {

Eigen::MatrixXd random_walk(int frames, int columns, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> step(0.0, 1.0);
  Eigen::MatrixXd x(frames, columns);
  Eigen::RowVectorXd state = Eigen::RowVectorXd::Zero(columns);
  for (int f = 0; f < frames; ++f) {
    for (int c = 0; c < columns; ++c) state[c] += step(rng);
    x.row(f) = state;
  }
  return x;
}

// Four aspects of Euclidean blocks of 3, with different widths, weights and units.
Aspects euclidean_aspects(int frames) {
  Aspects a;
  a.frames.resize(static_cast<size_t>(frames));
  const std::array<int, kAspectCount> joints = {5, 3, 5, 2};
  for (int k = 0; k < kAspectCount; ++k) {
    Aspect& aspect = a.aspects[static_cast<size_t>(k)];
    aspect.kind = kAllAspects[static_cast<size_t>(k)];
    aspect.features = random_walk(frames, 3 * joints[k], 10u + static_cast<unsigned>(k)) * std::pow(10.0, k);
    for (int j = 0; j < joints[k]; ++j) aspect.blocks.push_back({j, 3 * j, 3, false, 0.25 + 0.5 * j});
  }
  return a;
}

double rms_over_pairs(const Eigen::MatrixXf& m) {
  const double n = static_cast<double>(m.rows());
  return std::sqrt(m.cast<double>().squaredNorm() / (n * (n - 1.0)));
}

TEST(AspectDistanceFeatures, EuclideanRowDistancesAreTheAspectDistances) {
  const Aspects aspects = euclidean_aspects(40);
  const AspectDistance d(aspects[AspectKind::kPositions]);
  const Eigen::MatrixXd f = d.features();
  EXPECT_LT(f.colwise().mean().cwiseAbs().maxCoeff(), 1e-12);
  for (int a = 0; a < 40; a += 7)
    for (int b = 0; b < 40; b += 3) EXPECT_NEAR((f.row(a) - f.row(b)).norm(), d(a, b), 1e-9 * (1.0 + d(a, b)));
}

TEST(AspectDistanceFeatures, QuaternionRowsAgreeWithTheSignAwareDistanceNearTheMean) {
  // Small rotations about a fixed one, some stored as -q: aligned features undo the flips.
  Aspect aspect;
  aspect.kind = AspectKind::kAngles;
  aspect.features.resize(30, 4);
  const Eigen::Quaterniond base(Eigen::AngleAxisd(1.0, Eigen::Vector3d(0, 0, 1)));
  for (int f = 0; f < 30; ++f) {
    const Eigen::Quaterniond q = base * Eigen::Quaterniond(Eigen::AngleAxisd(0.02 * f, Eigen::Vector3d(1, 0, 0)));
    const double sign = f % 3 == 0 ? -1.0 : 1.0;
    aspect.features.row(f) << sign * q.w(), sign * q.x(), sign * q.y(), sign * q.z();
  }
  aspect.blocks.push_back({0, 0, 4, true, 1.0});
  const AspectDistance d(aspect);
  const Eigen::MatrixXd f = d.features();
  for (int a = 0; a < 30; ++a)
    for (int b = 0; b < 30; ++b) EXPECT_NEAR((f.row(a) - f.row(b)).norm(), d(a, b), 1e-9 * (1.0 + d(a, b)));
}

TEST(StackedFeatures, RawDistancesAreTheRootSumOfTheNormalisedAspectDistances) {
  const Aspects aspects = euclidean_aspects(50);
  const StackedFeatures raw = stacked_features(aspects);
  std::array<Eigen::MatrixXf, kAspectCount> m = affinity_matrices(aspects);
  for (auto& matrix : m) matrix /= static_cast<float>(rms_over_pairs(matrix));
  EXPECT_EQ(raw.features.cols(), 15 + 9 + 15 + 6);
  EXPECT_EQ(raw.columns, (std::array<int, kAspectCount>{15, 9, 15, 6}));
  for (int a = 0; a < 50; a += 3)
    for (int b = 0; b < 50; b += 4) {
      double sum = 0.0;
      for (const auto& matrix : m) sum += std::pow(static_cast<double>(matrix(a, b)), 2);
      EXPECT_NEAR((raw.features.row(a) - raw.features.row(b)).norm(), std::sqrt(sum), 1e-5 * (1.0 + std::sqrt(sum)));
    }
}

TEST(StackedFeatures, EveryAspectHasTheSameTotalVariance) {
  const int n = 60;
  const StackedFeatures raw = stacked_features(euclidean_aspects(n));
  EXPECT_LT(raw.features.colwise().mean().cwiseAbs().maxCoeff(), 1e-12);
  int first = 0;
  for (int k = 0; k < kAspectCount; ++k) {
    const double variance = raw.features.middleCols(first, raw.columns[k]).squaredNorm() / n;
    EXPECT_NEAR(variance, (n - 1.0) / (2.0 * n), 1e-12);
    first += raw.columns[k];
  }
}

TEST(StackedFeatures, AnAspectThatNeverMovesHasNoColumns) {
  Aspects aspects = euclidean_aspects(20);
  aspects.aspects[2].features.setConstant(3.0);
  const StackedFeatures raw = stacked_features(aspects);
  EXPECT_EQ(raw.columns[2], 0);
  EXPECT_EQ(raw.rms[2], 0.0);
  EXPECT_TRUE(raw.features.allFinite());
  EXPECT_EQ(raw.features.cols(), 15 + 9 + 6);
}

// 80 points on a 2-D plane, placed in 10-D by an orthonormal basis and an offset.
Eigen::MatrixXd plane_in_ten_dimensions(Eigen::MatrixXd* plane_points) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd p(80, 2), basis(10, 10);
  for (Eigen::Index i = 0; i < p.size(); ++i) p.data()[i] = g(rng);
  p.col(0) *= 3.0;  // distinct variances, so the components are unique
  for (Eigen::Index i = 0; i < basis.size(); ++i) basis.data()[i] = g(rng);
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(basis).householderQ();
  Eigen::MatrixXd x = p * q.leftCols(2).transpose();
  x.rowwise() -= x.colwise().mean();
  *plane_points = p;
  return x;
}

TEST(PrincipalComponents, APlaneInTenDimensionsIsRecoveredWithZeroResidual) {
  Eigen::MatrixXd plane;
  const Eigen::MatrixXd x = plane_in_ten_dimensions(&plane);
  const PrincipalComponents pca = principal_components(x, 2);
  ASSERT_EQ(pca.scores.rows(), 80);
  ASSERT_EQ(pca.scores.cols(), 2);
  ASSERT_EQ(pca.variances.size(), 10);
  EXPECT_LT((x - pca.scores * pca.loadings.transpose()).norm(), 1e-10 * x.norm());
  EXPECT_LT(pca.variances.tail(8).maxCoeff(), 1e-12 * pca.variances[0]);
  EXPECT_GT(pca.variances[0], pca.variances[1]);
  EXPECT_LT((pca.loadings.transpose() * pca.loadings - Eigen::MatrixXd::Identity(2, 2)).norm(), 1e-12);
  for (int a = 0; a < 80; a += 5)
    for (int b = 0; b < 80; b += 7)
      EXPECT_NEAR((pca.scores.row(a) - pca.scores.row(b)).norm(), (plane.row(a) - plane.row(b)).norm(), 1e-9);
}

TEST(PrincipalComponents, SignsFollowTheLargestLoadingWhateverTheColumnOrder) {
  Eigen::MatrixXd plane;
  const Eigen::MatrixXd x = plane_in_ten_dimensions(&plane);
  const PrincipalComponents pca = principal_components(x, 2);
  for (int c = 0; c < 2; ++c) {
    Eigen::Index largest = 0;
    pca.loadings.col(c).cwiseAbs().maxCoeff(&largest);
    EXPECT_GT(pca.loadings(largest, c), 0.0);
  }
  // Reversing the columns reverses the loadings but not the curve.
  const PrincipalComponents reversed = principal_components(x.rowwise().reverse(), 2);
  EXPECT_LT((reversed.scores - pca.scores).cwiseAbs().maxCoeff(), 1e-9);
  // And -x flips the curve: the convention is on the loadings, not on the data's own sign.
  EXPECT_LT((principal_components(-x, 2).scores + pca.scores).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace synopsis
