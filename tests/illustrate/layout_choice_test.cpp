// The auto style's rule (layout_choice.h): the strobe while at most a quarter of the poses asked
// for would be left out, else the expanded layout; and the sentence that says so.
#include "illustrate/layout_choice.h"

#include <gtest/gtest.h>

namespace synopsis {
namespace {

std::vector<PoseDecision> decided(const std::string& states) {  // 'o' opaque, 'g' ghost, 'l' left out
  std::vector<PoseDecision> out;
  for (char c : states) {
    PoseDecision d;
    d.candidate = static_cast<int>(out.size());
    d.state = c == 'o' ? PoseState::kOpaque : c == 'g' ? PoseState::kGhost : PoseState::kLeftOut;
    out.push_back(d);
  }
  return out;
}

TEST(LayoutChoice, AStrobeThatShowsItsPosesIsKept) {
  const LayoutChoice c = choose_layout(decided("oogogol"), 7, 0.12);
  EXPECT_FALSE(c.laid_out);
  EXPECT_EQ(c.asked, 7);
  EXPECT_EQ(c.left_out, 1);
  EXPECT_EQ(c.ghosts, 2);
  EXPECT_EQ(c.why(),
            "strobe: the strobe would show 6 of the 7 poses (1 left out as burying a more important one, 2 as ghosts; "
            "silhouette overlap 0.12)");
}

TEST(LayoutChoice, MoreThanAQuarterLeftOutLaysThePosesOut) {
  const LayoutChoice c = choose_layout(decided("ollgool"), 7, 0.5);
  EXPECT_TRUE(c.laid_out);
  EXPECT_EQ(c.left_out, 3);
  EXPECT_NE(c.why().find("expanded: the strobe would show 4 of the 7 poses"), std::string::npos) << c.why();
  EXPECT_NE(c.why().find("so they are laid out side by side"), std::string::npos);
  EXPECT_TRUE(choose_layout(decided("oollooo"), 7, 0.3).laid_out) << "two of seven";
  EXPECT_TRUE(choose_layout(decided("ogl"), 3, 0.3).laid_out) << "a thumbnail's one of three";
  EXPECT_FALSE(choose_layout(decided("ogg"), 3, 0.3).laid_out);
}

TEST(LayoutChoice, OnlyTheRequestedRanksCount) {
  // Extra candidates (ranks past K) are left out wherever space is not free: no vote.
  EXPECT_FALSE(choose_layout(decided("ooooollll"), 5, 0.1).laid_out);
  EXPECT_FALSE(choose_layout(decided("o"), 1, 0.0).laid_out) << "one pose is always a strobe";
}

}  // namespace
}  // namespace synopsis
