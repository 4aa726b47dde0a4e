#include "motion/loess.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace synopsis {
namespace {

std::vector<double> smooth(const std::vector<double>& in, int h, int degree) {
  std::vector<double> out(in.size());
  LoessFilter(h, degree).apply(in.data(), out.data(), static_cast<int>(in.size()));
  return out;
}

TEST(Loess, ReproducesPolynomialsUpToItsDegreeEverywhere) {
  // A local fit of degree p is exact on polynomials of degree <= p, at the ends too.
  std::vector<double> line(40), parabola(40);
  for (int i = 0; i < 40; ++i) {
    line[i] = 3.0 - 0.5 * i;
    parabola[i] = 2.0 + 0.3 * i - 0.05 * i * i;
  }
  const auto l1 = smooth(line, 5, 1);
  const auto p2 = smooth(parabola, 5, 2);
  for (int i = 0; i < 40; ++i) {
    EXPECT_NEAR(l1[i], line[i], 1e-10) << i;
    EXPECT_NEAR(p2[i], parabola[i], 1e-10) << i;
  }
}

TEST(Loess, DegreeTwoKeepsAPeakThatDegreeOneFlattens) {
  std::vector<double> bump(61);
  for (int i = 0; i < 61; ++i) bump[i] = std::exp(-0.5 * std::pow((i - 30) / 6.0, 2));
  const double peak1 = smooth(bump, 8, 1)[30];
  const double peak2 = smooth(bump, 8, 2)[30];
  EXPECT_LT(peak1, 0.93);
  EXPECT_GT(peak2, 0.98);
}

TEST(Loess, ReducesNoise) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(500);
  for (double& v : x) v = noise(rng);
  const auto s = smooth(x, 12, 2);
  double in = 0, out = 0;
  for (int i = 0; i < 500; ++i) in += x[i] * x[i], out += s[i] * s[i];
  EXPECT_LT(out, 0.2 * in);
}

TEST(Loess, StridedChannelsAreIndependent) {
  std::vector<double> in(2 * 30), out(in.size());
  for (int i = 0; i < 30; ++i) in[2 * i] = i, in[2 * i + 1] = 100.0;
  LoessFilter f(4, 2);
  f.apply(in.data(), out.data(), 30, 2);
  f.apply(in.data() + 1, out.data() + 1, 30, 2);
  for (int i = 0; i < 30; ++i) {
    EXPECT_NEAR(out[2 * i], i, 1e-10);
    EXPECT_NEAR(out[2 * i + 1], 100.0, 1e-10);
  }
}

TEST(Loess, ShortSignalsUseAllTheirSamples) {
  const std::vector<double> two = {1.0, 3.0};
  EXPECT_EQ(smooth(two, 5, 2), two);
  const std::vector<double> four = {0.0, 1.0, 4.0, 9.0};  // i^2: exact for degree 2
  const auto s = smooth(four, 5, 2);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(s[i], four[i], 1e-10);
}

}  // namespace
}  // namespace synopsis
