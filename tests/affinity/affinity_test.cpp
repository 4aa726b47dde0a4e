// Known answers worked out by hand, and input validation.
#include "affinity/affinity.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

#include "util/error.h"

namespace synopsis {
namespace {

// An aspect of `blocks` Euclidean blocks, or quaternion blocks, laid side by side.
Aspect make_aspect(const Eigen::MatrixXd& features, std::vector<FeatureBlock> blocks) {
  Aspect a;
  a.features = features;
  a.blocks = std::move(blocks);
  return a;
}

FeatureBlock euclidean(int first, int width, double weight = 1.0) { return {0, first, width, false, weight}; }
FeatureBlock quaternion(int first, double weight = 1.0) { return {0, first, 4, true, weight}; }

// 3 frames, 2 joints (x, y, z each). By hand:
//   joint 0 (b = 1): x = (0, 1, 2)  variance 2/3;  y = (0, 0, 3)  variance 2;  z = 5 always
//   joint 1 (b = 4): x = (0, 3, 0)  variance 2;    y = z = 0 always
//   D^2(0,1) = (1/(2/3) + 0)  + 4 (9/2) = 1.5 + 18  = 19.5
//   D^2(0,2) = (4/(2/3) + 9/2) + 4 (0)  = 6 + 4.5   = 10.5
//   D^2(1,2) = (1/(2/3) + 9/2) + 4 (9/2) = 1.5 + 4.5 + 18 = 24
Aspect two_joints() {
  Eigen::MatrixXd x(3, 6);
  x << 0, 0, 5, 0, 0, 0,  //
      1, 0, 5, 3, 0, 0,   //
      2, 3, 5, 0, 0, 0;
  return make_aspect(x, {euclidean(0, 3, 1.0), euclidean(3, 3, 4.0)});
}

TEST(Affinity, TwoJointsKnownAnswer) {
  const AspectDistance d(two_joints());
  EXPECT_NEAR(d(0, 1), std::sqrt(19.5), 1e-12);
  EXPECT_NEAR(d(0, 2), std::sqrt(10.5), 1e-12);
  EXPECT_NEAR(d(1, 2), std::sqrt(24.0), 1e-12);
  EXPECT_EQ(d(1, 1), 0.0);

  const Eigen::MatrixXf m = affinity_matrix(two_joints());
  ASSERT_EQ(m.rows(), 3);
  ASSERT_EQ(m.cols(), 3);
  EXPECT_FLOAT_EQ(m(0, 1), static_cast<float>(std::sqrt(19.5)));
  EXPECT_FLOAT_EQ(m(2, 0), static_cast<float>(std::sqrt(10.5)));
  EXPECT_FLOAT_EQ(m(1, 2), static_cast<float>(std::sqrt(24.0)));
  EXPECT_EQ(m(0, 0), 0.0f);
}

TEST(Affinity, TimeWindowMultipliesByExpOfFrameDistanceOverN) {
  const AspectDistance d(two_joints(), {.time_window = true});
  EXPECT_NEAR(d(0, 1), std::exp(-1.0 / 3) * std::sqrt(19.5), 1e-12);
  EXPECT_NEAR(d(2, 0), std::exp(-2.0 / 3) * std::sqrt(10.5), 1e-12);
  EXPECT_NEAR(d(1, 2), std::exp(-1.0 / 3) * std::sqrt(24.0), 1e-12);
  const Eigen::MatrixXf m = affinity_matrix(two_joints(), {.time_window = true});
  EXPECT_FLOAT_EQ(m(0, 2), static_cast<float>(std::exp(-2.0 / 3) * std::sqrt(10.5)));
  EXPECT_EQ(m(2, 2), 0.0f);
}

TEST(Affinity, AConstantColumnContributesExactlyNothing) {
  // The same motion with an extra constant column far from the origin: the same bits.
  Eigen::MatrixXd x(3, 2), with_offset(3, 3);
  x << 0, 0, 1, 0, 2, 3;
  with_offset << 0, 0, 1e8, 1, 0, 1e8, 2, 3, 1e8;
  const Eigen::MatrixXf plain = affinity_matrix(make_aspect(x, {euclidean(0, 2)}));
  const Eigen::MatrixXf offset = affinity_matrix(make_aspect(with_offset, {euclidean(0, 3)}));
  EXPECT_EQ(plain, offset);
}

TEST(Affinity, AJointThatNeverRotatesContributesExactlyNothing) {
  // A still joint beside a moving one: the same bits as the moving one alone.
  Eigen::MatrixXd moving(3, 4), with_still(3, 8);
  moving << 1, 0, 0, 0, 0, 1, 0, 0, 0.6, 0, 0.8, 0;
  with_still << moving, Eigen::RowVector4d(0.5, 0.5, 0.5, 0.5).replicate(3, 1);
  const Eigen::MatrixXf plain = affinity_matrix(make_aspect(moving, {quaternion(0)}));
  const Eigen::MatrixXf still = affinity_matrix(make_aspect(with_still, {quaternion(0), quaternion(4)}));
  EXPECT_EQ(plain, still);
}

TEST(Affinity, VarianceFloorIsRelativeToTheAspect) {
  // Column 0 = (0, 3, 0): variance 2. Column 1 = (0, 0, 0.003): variance 2e-6, below the floor
  // 1e-3 x mean(2, 2e-6) = 1.000001e-3, so D^2(0, 2) = 0.003^2 / 1.000001e-3, not 0.003^2 / 2e-6 = 4.5.
  Eigen::MatrixXd x(3, 2);
  x << 0, 0, 3, 0, 0, 0.003;
  const AspectDistance d(make_aspect(x, {euclidean(0, 2)}));
  EXPECT_NEAR(d(0, 2), std::sqrt(9e-6 / 1.000001e-3), 1e-12);
}

TEST(Affinity, AbsoluteFloorKeepsAnAlmostStillAspectAlmostZero) {
  // Variance ~2.2e-19 is far below the absolute floor 1e-12: D = 1e-9 / sqrt(1e-12) = 1e-3.
  Eigen::MatrixXd x(3, 1);
  x << 0, 1e-9, 0;
  const AspectDistance d(make_aspect(x, {euclidean(0, 1)}));
  EXPECT_NEAR(d(0, 1), 1e-3, 1e-12);
}

// q0 = 1, q1 = x-axis half turn (0, 1, 0, 0), q2 = -q0 (the same rotation as q0). Aligned to the
// mean hemisphere (+w): w = (1, 0, 1), x = (0, 1, 0), both of variance 2/9; y = z = 0.
//   D^2(0,1) = (1 - 0)^2 / (2/9) + (0 - 1)^2 / (2/9) = 9 (either sign), D(0,2) = 0.
TEST(Affinity, QuaternionBlockKnownAnswer) {
  Eigen::MatrixXd q(3, 4);
  q << 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0;
  const AspectDistance d(make_aspect(q, {quaternion(0, 4.0)}));
  EXPECT_NEAR(d(0, 1), 2.0 * 3.0, 1e-12);  // sqrt(b) = 2
  EXPECT_NEAR(d(1, 2), 2.0 * 3.0, 1e-12);
  EXPECT_NEAR(d(0, 2), 0.0, 1e-12);
  const Eigen::MatrixXf m = affinity_matrix(make_aspect(q, {quaternion(0, 4.0)}));
  EXPECT_FLOAT_EQ(m(0, 1), 6.0f);
  EXPECT_NEAR(m(0, 2), 0.0f, 1e-6f);
}

TEST(Affinity, ZeroWeightBlockCountsForNothing) {
  Eigen::MatrixXd x(3, 2);
  x << 0, 7, 1, -2, 2, 5;
  const Eigen::MatrixXf both = affinity_matrix(make_aspect(x, {euclidean(0, 1), euclidean(1, 1, 0.0)}));
  const Eigen::MatrixXf first = affinity_matrix(make_aspect(x.leftCols(1), {euclidean(0, 1)}));
  EXPECT_EQ(both, first);
}

TEST(Affinity, MatricesOfAllAspectsInKindOrder) {
  Aspects aspects;
  aspects.frames = {0, 1, 2};
  for (AspectKind kind : kAllAspects) {
    Aspect a = two_joints();
    a.features *= 1.0 + static_cast<int>(kind);
    a.features.col(0) = Eigen::Vector3d(0, 1, 4 + static_cast<int>(kind));
    a.kind = kind;
    aspects.aspects[static_cast<size_t>(kind)] = a;
  }
  const auto matrices = affinity_matrices(aspects);
  for (AspectKind kind : kAllAspects) EXPECT_EQ(matrices[static_cast<size_t>(kind)], affinity_matrix(aspects[kind]));
  EXPECT_NE(matrices[0], matrices[1]);
}

TEST(Affinity, AnAspectLeftOutHasZeroDistances) {
  const Aspect none = make_aspect(Eigen::MatrixXd(5, 0), {});
  EXPECT_EQ(AspectDistance(none)(1, 3), 0.0);
  EXPECT_EQ(affinity_matrix(none), Eigen::MatrixXf::Zero(5, 5));
}

TEST(Affinity, EmptyAspectsAreInputErrors) {
  EXPECT_THROW(AspectDistance(make_aspect(Eigen::MatrixXd(0, 3), {euclidean(0, 3)})), InputError);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(4, 3);
  x(2, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    AspectDistance d(make_aspect(x, {euclidean(0, 3)}));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "aspect 'positions': analysis frame 2 has a value that is not finite");
  }
}

TEST(Affinity, BlocksThatDoNotTileTheColumnsAreBugs) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(4, 6);
  EXPECT_THROW(AspectDistance(make_aspect(x, {euclidean(0, 3)})), InternalError);                   // gap
  EXPECT_THROW(AspectDistance(make_aspect(x, {euclidean(0, 4), euclidean(3, 3)})), InternalError);  // overlap
  EXPECT_THROW(AspectDistance(make_aspect(x, {euclidean(0, 3), euclidean(3, 4)})), InternalError);  // past the end
  EXPECT_THROW(AspectDistance(make_aspect(x, {FeatureBlock{0, 0, 6, true, 1.0}})), InternalError);  // quaternion of 6
  EXPECT_THROW(AspectDistance(make_aspect(x, {euclidean(0, 6, -1.0)})), InternalError);
  const AspectDistance d(make_aspect(x, {euclidean(0, 6)}));
  EXPECT_THROW(d(0, 4), InternalError);
}

}  // namespace
}  // namespace synopsis
