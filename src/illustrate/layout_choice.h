// layout_choice.h — the auto style's one decision: does the strobe read, or must the poses be
// laid out side by side (the expanded layout)?
//
// A strobe explains a motion that travels: each pose stands on its own part of the floor. On a
// motion that stays in one place (a jump on the spot, a squat, a boxer's guard) the strobe's
// composition (composition.h) has to leave out most of the ranked poses, because each would bury
// a more important one, and the picture shows one figure. The choice is read from that
// composition, on the same silhouettes the strobe is built from:
//   left out   the requested poses (ranks 1..K) the strobe would not show
//   laid out   when more than a quarter of them would be left out (K = 7: 2 or more; K = 3: any)
// A quarter because one left-out pose of seven is the strobe working as the paper intends (a
// pose that adds nothing where it would stand), while two or more means the motion stays where
// it is; on the bundled clips this splits the walks, runs, kicks and cartwheels (0 or 1 left
// out) from the jumps on the spot, exercises, boxing and turns in place (2 to 6 left out).
// The thumbnail follows the same rule, so it shows its K poses whenever the clip has them.
#pragma once

#include <span>
#include <string>

#include "illustrate/composition.h"

namespace synopsis {

struct LayoutChoice {
  bool laid_out = false;  // expanded; otherwise the strobe
  int asked = 0;          // K, the requested poses
  int left_out = 0;       // of them, the ones the strobe would leave out
  int ghosts = 0;         // of them, the ones it would show as ghosts
  double overlap = 0.0;   // overlap.total of the strobe's silhouettes, every candidate kept
  // One sentence with the figures: "strobe: it shows 6 of the 7 poses (1 left out, ...)".
  std::string why() const;
};

// decisions: compose_strobe's, in rank order, at least `requested` of them.
LayoutChoice choose_layout(std::span<const PoseDecision> decisions, int requested, double overlap);

}  // namespace synopsis
