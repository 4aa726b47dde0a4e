#include "illustrate/overlap.h"

#include <gtest/gtest.h>
#include <vector>

#include "util/error.h"

namespace synopsis {
namespace {

// A w x h canvas with filled rectangles [x0, x1) x [y0, y1) per instance.
struct Canvas {
  int w, h;
  std::vector<std::uint64_t> masks;
  Canvas(int width, int height) : w(width), h(height), masks(static_cast<size_t>(width * height), 0) {}
  void fill(int instance, int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) masks[static_cast<size_t>(y * w + x)] |= std::uint64_t{1} << instance;
  }
};

TEST(Overlap, HandMadeMasksGiveTheirKnownAnswers) {
  Canvas c(10, 10);
  c.fill(0, 0, 0, 4, 5);    // 20 pixels
  c.fill(1, 2, 0, 6, 2);    // 8 pixels, 4 of them over instance 0
  c.fill(2, 8, 8, 10, 10);  // 4 pixels alone
  const OverlapReport r = measure_overlap(c.masks, 10, 10, 4);
  ASSERT_EQ(r.silhouettes.size(), 4u);
  EXPECT_EQ(r.silhouettes[0].pixels, 20);
  EXPECT_EQ(*r.silhouettes[0].bbox, (std::array<int, 4>{0, 0, 4, 5}));
  EXPECT_EQ(*r.silhouettes[1].bbox, (std::array<int, 4>{2, 0, 6, 2}));
  EXPECT_DOUBLE_EQ(r.silhouettes[2].coverage, 0.04);
  EXPECT_FALSE(r.silhouettes[3].bbox.has_value());  // never seen
  EXPECT_EQ(r.silhouettes[3].coverage, 0.0);
  ASSERT_EQ(r.pairs.size(), 6u);
  EXPECT_EQ(r.pairs[0].a, 0);
  EXPECT_EQ(r.pairs[0].b, 1);
  EXPECT_DOUBLE_EQ(r.pairs[0].fraction, 0.5);  // 4 of the smaller's 8
  EXPECT_DOUBLE_EQ(r.pairs[1].fraction, 0.0);  // 0 and 2 apart
  EXPECT_DOUBLE_EQ(r.pairs[2].fraction, 0.0);  // 0 and 3: 3 never seen
  // Silhouette pixels: 20 + 8 + 4 - 4 shared = 28, of which 4 are covered twice.
  EXPECT_DOUBLE_EQ(r.total, 4.0 / 28.0);
}

TEST(Overlap, APoseInsideAnotherIsFullyCovered) {
  Canvas c(6, 6);
  c.fill(0, 0, 0, 6, 6);
  c.fill(1, 1, 1, 3, 3);
  const OverlapReport r = measure_overlap(c.masks, 6, 6, 2);
  EXPECT_DOUBLE_EQ(r.pairs[0].fraction, 1.0);
  EXPECT_DOUBLE_EQ(r.total, 4.0 / 36.0);
}

TEST(Overlap, AnEmptyPictureHasNoOverlap) {
  const std::vector<std::uint64_t> masks(12, 0);
  const OverlapReport r = measure_overlap(masks, 4, 3, 3);
  EXPECT_EQ(r.total, 0.0);
  for (const PairOverlap& p : r.pairs) EXPECT_EQ(p.fraction, 0.0);
}

TEST(Overlap, SixtyFourInstancesFit) {
  std::vector<std::uint64_t> masks(1, ~std::uint64_t{0});
  const OverlapReport r = measure_overlap(masks, 1, 1, 64);
  EXPECT_EQ(r.pairs.size(), 64u * 63u / 2u);
  EXPECT_DOUBLE_EQ(r.pairs.back().fraction, 1.0);
  EXPECT_DOUBLE_EQ(r.total, 1.0);
}

TEST(Overlap, MasksThatDoNotMatchTheImageFailTheirChecks) {
  const std::vector<std::uint64_t> masks(5, 0);
  EXPECT_THROW(measure_overlap(masks, 2, 2, 1), InternalError);
  const std::vector<std::uint64_t> stray(1, 4);  // bit 2 with only 2 instances
  EXPECT_THROW(measure_overlap(stray, 1, 1, 2), InternalError);
}

}  // namespace
}  // namespace synopsis
