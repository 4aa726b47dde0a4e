// overlap.h — how much of the picture each pose takes and how much the poses hide each other.
//
// Input: one bit mask per pixel, bit i set where the pixel-centre ray passes through instance i
// (the renderer's coverage AOV: every surface on the ray, not only the front one, so a pose
// hidden behind another still has its whole silhouette).
//
//   silhouette(i)   the pixels with bit i set
//   bbox            [x0, y0, x1, y1] in pixels: x0, y0 the first covered column and row, x1, y1 one
//                   past the last (so x1 - x0 is the width); absent for an instance never seen
//   coverage        |silhouette| / (width x height)
//   pair fraction   |silhouette(a) & silhouette(b)| / min(|silhouette(a)|, |silhouette(b)|):
//                   how much of the smaller pose the other covers (0 if either is never seen)
//   total           the share of silhouette pixels (pixels with any bit set) that have two or
//                   more bits set
// Pairs are listed for a < b, every pair, in order.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace synopsis {

struct Silhouette {
  std::optional<std::array<int, 4>> bbox;
  long pixels = 0;
  double coverage = 0.0;
};

struct PairOverlap {
  int a = 0, b = 0;  // instance indices, a < b
  double fraction = 0.0;
};

struct OverlapReport {
  std::vector<Silhouette> silhouettes;  // one per instance
  std::vector<PairOverlap> pairs;
  double total = 0.0;
};

// `instances` <= 64; masks.size() == width x height.
OverlapReport measure_overlap(std::span<const std::uint64_t> masks, int width, int height, int instances);

}  // namespace synopsis
