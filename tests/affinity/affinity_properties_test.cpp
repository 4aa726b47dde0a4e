// Properties on random aspects shaped like real ones: metric axioms, sign invariance, the two
// evaluators agreeing, and bitwise determinism across thread counts.
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <random>

#include "affinity/affinity.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

// `joints` Euclidean blocks of 3 and `rotations` quaternion blocks, random weights in [0.2, 2].
// Frames follow a random walk, so nearby frames are similar, as in real motion.
Aspect random_aspect(int frames, int joints, int rotations, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> step(0.0, 0.1);
  std::uniform_real_distribution<double> weight(0.2, 2.0), coin(0.0, 1.0);
  Aspect a;
  a.features.resize(frames, 3 * joints + 4 * rotations);
  for (int j = 0; j < joints; ++j) a.blocks.push_back({j, 3 * j, 3, false, weight(rng)});
  for (int r = 0; r < rotations; ++r) a.blocks.push_back({joints + r, 3 * joints + 4 * r, 4, true, weight(rng)});
  Eigen::VectorXd state = Eigen::VectorXd::Zero(a.features.cols());
  for (int f = 0; f < frames; ++f) {
    for (Eigen::Index c = 0; c < state.size(); ++c) state[c] += step(rng);
    a.features.row(f) = state.transpose();
    for (int r = 0; r < rotations; ++r) {
      auto q = a.features.row(f).segment<4>(3 * joints + 4 * r);
      q.normalize();
      if (coin(rng) < 0.5) q *= -1.0;  // the data may hold either sign
    }
  }
  return a;
}

TEST(AffinityProperties, SymmetricWithZeroDiagonal) {
  const Aspect aspect = random_aspect(300, 5, 4, 1);
  const AspectDistance d(aspect);
  const Eigen::MatrixXf m = d.matrix();
  for (int i = 0; i < 300; ++i) {
    EXPECT_EQ(m(i, i), 0.0f);
    EXPECT_EQ(d(i, i), 0.0);
    for (int j = 0; j < i; ++j) {
      ASSERT_EQ(m(i, j), m(j, i)) << i << ", " << j;
      ASSERT_EQ(d(i, j), d(j, i)) << i << ", " << j;
      ASSERT_GT(m(i, j), 0.0f);
    }
  }
}

TEST(AffinityProperties, TriangleInequality) {
  const Aspect aspect = random_aspect(40, 3, 3, 2);
  const AspectDistance d(aspect);
  const Eigen::MatrixXf m = d.matrix();
  for (int a = 0; a < 40; ++a)
    for (int b = 0; b < 40; ++b)
      for (int c = 0; c < 40; ++c) {
        ASSERT_LE(d(a, c), d(a, b) + d(b, c) + 1e-12) << a << " " << b << " " << c;
        ASSERT_LE(m(a, c), (m(a, b) + m(b, c)) * (1 + 1e-6f)) << a << " " << b << " " << c;
      }
}

TEST(AffinityProperties, FlippingAQuaternionChangesNothing) {
  const Aspect aspect = random_aspect(200, 2, 5, 3);
  Aspect flipped = aspect;
  for (int f : {0, 17, 150, 199}) flipped.features.row(f).segment<4>(6 + 4 * (f % 5)) *= -1.0;
  const AspectDistance d(aspect), e(flipped);
  EXPECT_EQ(d.matrix(), e.matrix());
  for (int a = 0; a < 200; a += 7)
    for (int b = 0; b < 200; b += 3) EXPECT_EQ(d(a, b), e(a, b));
}

TEST(AffinityProperties, DenseMatrixEqualsThePairEvaluator) {
  // 300 frames cover full and partial 128-frame tiles.
  for (const bool window : {false, true}) {
    const Aspect aspect = random_aspect(300, 6, 5, 4);
    const AspectDistance d(aspect, {.time_window = window});
    const Eigen::MatrixXf m = d.matrix();
    double worst = 0.0;
    for (int a = 0; a < 300; ++a)
      for (int b = 0; b < 300; ++b) worst = std::max(worst, std::abs(m(a, b) - d(a, b)) / std::max(d(a, b), 1e-3));
    EXPECT_LT(worst, 1e-6) << "time window " << window;
  }
}

TEST(AffinityProperties, DenseStaysAccurateWhereAJointBarelyTurns) {
  // w ~ 1 with a variance near the floor: 1/sigma_w ~ 6e5, so |q'|^2 ~ 4e11 while the distances
  // are O(1). An uncentred |a|^2 + |b|^2 - 2|a.b| would lose them to cancellation.
  Aspect a;
  a.features.resize(50, 4);
  for (int f = 0; f < 50; ++f)
    a.features.row(f) = Eigen::RowVector4d(1, 1e-4 * std::sin(0.3 * f), 1e-4 * std::cos(0.2 * f), 0).normalized();
  a.blocks = {{0, 0, 4, true, 1.0}};
  const AspectDistance d(a);
  const Eigen::MatrixXf m = d.matrix();
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) ASSERT_NEAR(m(i, j), d(i, j), 1e-6 * d(i, j)) << i << ", " << j;
  EXPECT_GT(d(0, 1), 0.1);
}

TEST(AffinityProperties, TimeWindowScalesEveryEntry) {
  const Aspect aspect = random_aspect(150, 3, 2, 5);
  const AspectDistance plain(aspect), windowed(aspect, {.time_window = true});
  const Eigen::MatrixXf m = plain.matrix(), w = windowed.matrix();
  for (int a = 0; a < 150; ++a)
    for (int b = 0; b < 150; ++b) {
      const double factor = std::exp(-std::abs(a - b) / 150.0);
      ASSERT_DOUBLE_EQ(windowed(a, b), factor * plain(a, b));
      ASSERT_NEAR(w(a, b), factor * m(a, b), 1e-6 * m(a, b));
    }
}

TEST(AffinityProperties, SameBytesWithOneTwoOrThreeThreads) {
  const Aspect aspect = random_aspect(700, 8, 6, 6);
  set_thread_count(1);
  const Eigen::MatrixXf one = affinity_matrix(aspect, {.time_window = true});
  set_thread_count(2);
  const Eigen::MatrixXf two = affinity_matrix(aspect, {.time_window = true});
  set_thread_count(3);
  const Eigen::MatrixXf three = affinity_matrix(aspect, {.time_window = true});
  set_thread_count(0);
  ASSERT_EQ(one.size(), 700 * 700);
  EXPECT_EQ(std::memcmp(one.data(), two.data(), sizeof(float) * 700 * 700), 0);
  EXPECT_EQ(std::memcmp(one.data(), three.data(), sizeof(float) * 700 * 700), 0);
}

}  // namespace
}  // namespace synopsis
