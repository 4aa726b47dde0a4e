#include "illustrate/composition.h"

#include <gtest/gtest.h>
#include <vector>

#include "util/error.h"

namespace synopsis {
namespace {

// A 20 x 10 canvas; fill() sets instance bits on [x0, x1) x [y0, y1).
struct Canvas {
  std::vector<std::uint64_t> masks = std::vector<std::uint64_t>(200, 0);
  void fill(int instance, int x0, int x1, int y0 = 0, int y1 = 10) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) masks[static_cast<size_t>(y * 20 + x)] |= std::uint64_t{1} << instance;
  }
};

std::vector<PoseState> states(const std::vector<PoseDecision>& d) {
  std::vector<PoseState> out;
  for (const PoseDecision& p : d) out.push_back(p.state);
  return out;
}

TEST(Composition, PosesInFreeSpaceAreOpaqueAndOverlappingOnesGhosts) {
  Canvas c;
  c.fill(0, 0, 4);    // rank 1
  c.fill(1, 10, 14);  // rank 2, apart
  c.fill(2, 3, 7);    // rank 3, a quarter of it on rank 1 (covers 1 of rank 1's 4 columns)
  const auto d = compose_strobe(c.masks, 20, 10, 3, 3);
  EXPECT_EQ(states(d), (std::vector<PoseState>{PoseState::kOpaque, PoseState::kOpaque, PoseState::kGhost}));
  EXPECT_DOUBLE_EQ(d[2].overlap, 0.25);
  EXPECT_DOUBLE_EQ(d[2].hides, 0.25);
  EXPECT_DOUBLE_EQ(d[1].overlap, 0.0);
}

TEST(Composition, APoseThatWouldBuryAMoreImportantOneIsLeftOut) {
  Canvas c;
  c.fill(0, 0, 4);
  c.fill(1, 0, 6);  // covers all of rank 1
  c.fill(2, 8, 12);
  const auto d = compose_strobe(c.masks, 20, 10, 3, 3);
  EXPECT_EQ(states(d), (std::vector<PoseState>{PoseState::kOpaque, PoseState::kLeftOut, PoseState::kOpaque}));
  EXPECT_DOUBLE_EQ(d[1].hides, 1.0);
}

TEST(Composition, ExtraPosesAreAddedOnlyWhereTheSpaceIsFreeAndAsGhosts) {
  Canvas c;
  c.fill(0, 0, 4);
  c.fill(1, 2, 6);    // extra, overlapping: not added
  c.fill(2, 8, 10);   // extra, free: added
  c.fill(3, 12, 14);  // extra, free, but past the cap of 1
  CompositionOptions o;
  o.extra_poses = 1;
  const auto d = compose_strobe(c.masks, 20, 10, 4, 1, o);
  EXPECT_EQ(states(d),
            (std::vector<PoseState>{PoseState::kOpaque, PoseState::kLeftOut, PoseState::kGhost, PoseState::kLeftOut}));
}

TEST(Composition, LeftOutPosesDoNotCountAsPlaced) {
  Canvas c;
  c.fill(0, 0, 4);
  c.fill(1, 0, 8);  // buries rank 1: left out
  c.fill(2, 5, 8);  // lies only on the left-out rank 2: free space
  const auto d = compose_strobe(c.masks, 20, 10, 3, 3);
  EXPECT_EQ(d[2].state, PoseState::kOpaque);
  EXPECT_DOUBLE_EQ(d[2].overlap, 0.0);
}

TEST(Composition, ThresholdsDecide) {
  Canvas c;
  c.fill(0, 0, 4);
  c.fill(1, 3, 7);  // overlap 0.25, hides 0.25
  CompositionOptions loose;
  loose.opaque_overlap = 0.3;
  EXPECT_EQ(compose_strobe(c.masks, 20, 10, 2, 2, loose)[1].state, PoseState::kOpaque);
  CompositionOptions strict;
  strict.hide_limit = 0.2;
  EXPECT_EQ(compose_strobe(c.masks, 20, 10, 2, 2, strict)[1].state, PoseState::kLeftOut);
}

TEST(Composition, UnseenCandidatesAreLeftOutAndBadOptionsRefused) {
  Canvas c;
  c.fill(0, 0, 4);
  EXPECT_EQ(compose_strobe(c.masks, 20, 10, 2, 2)[1].state, PoseState::kLeftOut);
  CompositionOptions bad;
  bad.hide_limit = 1.5;
  EXPECT_THROW(compose_strobe(c.masks, 20, 10, 2, 2, bad), InputError);
  bad = {};
  bad.extra_poses = -1;
  EXPECT_THROW(compose_strobe(c.masks, 20, 10, 2, 2, bad), InputError);
  EXPECT_THROW(compose_strobe(c.masks, 20, 10, 2, 3), InternalError);
}

}  // namespace
}  // namespace synopsis
