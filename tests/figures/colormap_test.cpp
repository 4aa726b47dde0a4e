#include "figures/colormap.h"

#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <limits>

namespace synopsis {
namespace {

TEST(Turbo, EndsAreDarkBlueAndDarkRed) {
  EXPECT_EQ(turbo(0.0), (Rgb8{48, 18, 59}));
  EXPECT_EQ(turbo(1.0), (Rgb8{122, 4, 3}));
}

TEST(Turbo, ClampsOutOfRangeAndNaN) {
  EXPECT_EQ(turbo(-3.0), turbo(0.0));
  EXPECT_EQ(turbo(7.0), turbo(1.0));
  EXPECT_EQ(turbo(std::numeric_limits<double>::quiet_NaN()), turbo(0.0));
}

TEST(Turbo, MatchesThePublishedTableBetweenKnots) {
  // Entries of Google's 256-entry byte table that fall between the knots kept in colormap.cpp.
  struct Entry {
    int index;
    Rgb8 rgb;
  };
  for (const Entry& e :
       {Entry{37, {71, 120, 240}}, Entry{128, {164, 252, 60}}, Entry{201, {243, 99, 21}}, Entry{254, {126, 5, 2}}}) {
    const Rgb8 c = turbo(e.index / 255.0);
    EXPECT_LE(std::abs(c.r - e.rgb.r), 1) << e.index;
    EXPECT_LE(std::abs(c.g - e.rgb.g), 1) << e.index;
    EXPECT_LE(std::abs(c.b - e.rgb.b), 1) << e.index;
  }
}

}  // namespace
}  // namespace synopsis
