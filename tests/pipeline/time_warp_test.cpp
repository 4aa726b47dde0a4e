#include "pipeline/time_warp.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

#include "util/error.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

// A curve that never comes back to a point it passed, so every frame has one true match.
Eigen::MatrixXd curve(int n, double start = 0.0) {
  Eigen::MatrixXd c(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = start + 0.1 * i;
    c(i, 0) = t;
    c(i, 1) = std::sin(3.0 * t);
  }
  return c;
}

TEST(TimeWarp, ACurveWarpsOntoItselfAlongTheDiagonal) {
  const Eigen::MatrixXd a = curve(50);
  const TimeWarp w = warp_into(a, a);
  ASSERT_EQ(w.path.size(), 50u);
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(w.path[static_cast<size_t>(i)], std::make_pair(i, i));
    EXPECT_EQ(w.match[static_cast<size_t>(i)], i);
  }
  EXPECT_EQ(w.cost, 0.0);
}

TEST(TimeWarp, ASlowerCopyPairsEachFrameWithItsCopies) {
  const Eigen::MatrixXd a = curve(40);
  Eigen::MatrixXd b(80, 2);  // every frame twice: half speed
  for (int j = 0; j < 80; ++j) b.row(j) = a.row(j / 2);
  const TimeWarp w = warp_into(a, b);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(w.match[static_cast<size_t>(i)] / 2, i) << "row " << i;
  EXPECT_EQ(w.cost, 0.0);
  for (size_t k = 1; k < w.path.size(); ++k) {  // monotone, one step at a time
    const int di = w.path[k].first - w.path[k - 1].first, dj = w.path[k].second - w.path[k - 1].second;
    EXPECT_TRUE((di == 1 && dj == 1) || (di == 1 && dj == 0) || (di == 0 && dj == 1));
  }
}

TEST(TimeWarp, ALongerTakeIsFoundInsideIt) {
  const Eigen::MatrixXd a = curve(30, 2.0);
  const Eigen::MatrixXd b = curve(90);  // starts 20 frames before a, ends 40 after
  const TimeWarp w = warp_into(a, b);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(w.match[static_cast<size_t>(i)], i + 20);
  EXPECT_EQ(w.path.front(), std::make_pair(0, 20));
  EXPECT_EQ(w.path.back(), std::make_pair(29, 49));
  EXPECT_NEAR(w.cost, 0.0, 1e-6);
}

TEST(TimeWarp, FramesPastATrimmedEndPairWithThatEnd) {
  const Eigen::MatrixXd a = curve(60);
  const Eigen::MatrixXd b = curve(40, 1.0);  // a's frames 10..49
  const TimeWarp w = warp_into(a, b);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(w.match[static_cast<size_t>(i)], 0);
  for (int i = 10; i < 50; ++i) EXPECT_EQ(w.match[static_cast<size_t>(i)], i - 10);
  for (int i = 50; i < 60; ++i) EXPECT_EQ(w.match[static_cast<size_t>(i)], 39);
}

TEST(TimeWarp, OneThreadOrTwoGiveTheSamePath) {
  const Eigen::MatrixXd a = curve(70), b = curve(95, 0.5);
  set_thread_count(1);
  const TimeWarp one = warp_into(a, b);
  set_thread_count(2);
  const TimeWarp two = warp_into(a, b);
  set_thread_count(0);
  EXPECT_EQ(one.path, two.path);
  EXPECT_EQ(one.match, two.match);
  EXPECT_EQ(one.cost, two.cost);
}

TEST(TimeWarp, RefusesCurvesItCannotWarp) {
  const Eigen::MatrixXd a = curve(10);
  EXPECT_THROW(warp_into(Eigen::MatrixXd(0, 2), a), InputError);
  EXPECT_THROW(warp_into(a, Eigen::MatrixXd(0, 2)), InputError);
  EXPECT_THROW(warp_into(a, Eigen::MatrixXd::Zero(10, 3)), InputError);
  Eigen::MatrixXd bad = a;
  bad(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(warp_into(a, bad), InputError);
  try {  // 6000 x 6000 cells is over the default 2^25, refused before the table is allocated
    warp_into(Eigen::MatrixXd::Zero(6000, 1), Eigen::MatrixXd::Zero(6000, 1));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("SYNOPSIS_MAX_WARP_CELLS"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace synopsis
