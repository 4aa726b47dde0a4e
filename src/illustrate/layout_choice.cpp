#include "illustrate/layout_choice.h"

#include <cstdio>

#include "util/error.h"

namespace synopsis {

LayoutChoice choose_layout(std::span<const PoseDecision> decisions, int requested, double overlap) {
  SYNOPSIS_CHECK(requested >= 1 && decisions.size() >= static_cast<size_t>(requested));
  LayoutChoice c;
  c.asked = requested;
  c.overlap = overlap;
  for (int i = 0; i < requested; ++i) {
    const PoseState state = decisions[static_cast<size_t>(i)].state;
    c.left_out += state == PoseState::kLeftOut;
    c.ghosts += state == PoseState::kGhost;
  }
  c.laid_out = 4 * c.left_out > c.asked;
  return c;
}

std::string LayoutChoice::why() const {
  char text[256];
  std::snprintf(text, sizeof text,
                "%s: the strobe would show %d of the %d poses (%d left out as burying a more important one, "
                "%d as ghosts; silhouette overlap %.2f)%s",
                laid_out ? "expanded" : "strobe", asked - left_out, asked, left_out, ghosts, overlap,
                laid_out ? ", so they are laid out side by side" : "");
  return text;
}

}  // namespace synopsis
