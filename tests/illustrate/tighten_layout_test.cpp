// Closing the expanded layout's gaps on the silhouettes (tighten_layout.h): known slides on
// hand-drawn masks.
#include "illustrate/tighten_layout.h"

#include <gtest/gtest.h>

namespace synopsis {
namespace {

constexpr int kW = 40, kH = 10;

struct Canvas {
  std::vector<std::uint64_t> masks = std::vector<std::uint64_t>(kW * kH, 0);
  void fill(int instance, int x0, int x1, int y0 = 0, int y1 = kH) {  // columns [x0, x1), rows [y0, y1)
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) masks[static_cast<size_t>(y) * kW + x] |= std::uint64_t{1} << instance;
  }
};

TEST(TightenLayout, APoseFarBehindSlidesUntilItTouches) {
  Canvas c;
  c.fill(0, 0, 4);    // columns 0..3
  c.fill(1, 10, 14);  // columns 10..13, annealed 5 further right: 15..18
  const std::vector<int> order{0, 1};
  const std::vector<double> x = tighten_layout(c.masks, kW, kH, order, std::vector<double>{0.0, 5.0}, 0.0);
  EXPECT_DOUBLE_EQ(x[0], 0.0) << "the first pose stays";
  EXPECT_DOUBLE_EQ(x[1], -6.0) << "columns 4..7: touching, sharing no pixel";
}

TEST(TightenLayout, AGapKeepsThatManyPixelsFree) {
  Canvas c;
  c.fill(0, 0, 4);
  c.fill(1, 10, 14);
  const std::vector<double> x =
      tighten_layout(c.masks, kW, kH, std::vector<int>{0, 1}, std::vector<double>{0, 0}, 0.0, 3);
  EXPECT_DOUBLE_EQ(x[1], -3.0) << "columns 7..10: columns 4..6 stay free";
}

TEST(TightenLayout, TheLimitLetsPosesShareThatMuchOfTheirSilhouettes) {
  Canvas c;
  c.fill(0, 0, 4);
  c.fill(1, 10, 14);
  const std::vector<double> x = tighten_layout(c.masks, kW, kH, std::vector<int>{0, 1}, std::vector<double>{0, 0}, 0.5);
  EXPECT_DOUBLE_EQ(x[1], -8.0) << "columns 2..5: half of each on the other";
}

TEST(TightenLayout, AThinPoseNeverPassesTheCentreOfTheOneBefore) {
  Canvas c;
  c.fill(0, 0, 10, 0, 2);    // a wide low bar, centre x = 5
  c.fill(1, 20, 21, 5, 10);  // a thin post below its height: it could slide all the way past
  const std::vector<double> x = tighten_layout(c.masks, kW, kH, std::vector<int>{0, 1}, std::vector<double>{0, 0}, 0.0);
  EXPECT_DOUBLE_EQ(x[1], -15.0) << "centre 20.5 - 15 = 5.5, the first step right of 5";
}

TEST(TightenLayout, LaterPosesFollowTheSlideBeforeThemAndStepBackWhereTheyWouldOverlap) {
  Canvas c;
  c.fill(0, 0, 4);
  c.fill(1, 10, 14);
  c.fill(2, 14, 18, 0, 5);  // annealed just right of pose 1, in the top half only
  const std::vector<double> x =
      tighten_layout(c.masks, kW, kH, std::vector<int>{0, 1, 2}, std::vector<double>{0, 0, 0}, 0.0);
  EXPECT_DOUBLE_EQ(x[1], -6.0);
  EXPECT_DOUBLE_EQ(x[2], -6.0) << "following pose 1 it touches it, and can go no further";
}

TEST(TightenLayout, ANeverSeenPoseKeepsItsOffsetAndTheOrderIsTheCallers) {
  Canvas c;
  c.fill(2, 0, 4);
  c.fill(0, 10, 14);
  const std::vector<double> x =
      tighten_layout(c.masks, kW, kH, std::vector<int>{2, 1, 0}, std::vector<double>{0, 3.5, 1}, 0.0);
  EXPECT_DOUBLE_EQ(x[0], 0.0);
  EXPECT_DOUBLE_EQ(x[1], 3.5) << "instance 1 has no pixels";
  EXPECT_DOUBLE_EQ(x[2], -6.0) << "instance 0 slides to columns 4..7, touching instance 2";
}

}  // namespace
}  // namespace synopsis
