// tighten_layout.h — closing the gaps the expanded layout's ellipses leave between silhouettes.
//
// The annealer (expanded_layout.h) spaces poses by their ellipses, and an ellipse is a coarse
// stand-in for a figure: a raised leg or a stretched arm widens it, so poses laid out along a
// row stand far apart, the row gets wide, and the picture framed around it shows small figures
// (a kick or a cartwheel used half the picture's height). Tightening keeps the annealer's order
// and only closes gaps, judged on the silhouettes themselves:
//   poses in time order, each with its silhouette (overlap.h's instance mask) and its x offset
//   from the annealer; the first stays; each next one first follows the slide of the one before
//   (so the annealer's spacing between them is kept), then slides left a pixel at a time while,
//   `gap` pixels further left still, it would
//     - cover at most `limit` of its own silhouette with the poses already placed, and hide at
//       most `limit` of any of them (composition.h's free-space rule, so it still reads on its
//       own), and
//     - keep its silhouette's centre right of the one before (time reads left to right).
//   So at least `gap` pixels stay free between a pose and the ones it slid up to.
//   Where the followed position breaks the rule, it goes back right towards the annealer's
//   offset until it holds (or stays at that offset).
// Integer pixel slides on the given masks: a pure function, deterministic.
//
// Errors: SYNOPSIS_CHECK for masks that do not match the image, offsets not one per pose, an
// instance outside 0..63, a limit outside [0, 1] or a negative gap.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace synopsis {

// The new x offsets (pixels), one per pose of `instances_in_time_order`.
std::vector<double> tighten_layout(std::span<const std::uint64_t> masks, int width, int height,
                                   std::span<const int> instances_in_time_order, std::span<const double> offsets,
                                   double limit, int gap = 0);

}  // namespace synopsis
