#include "illustrate/overlap.h"

#include <algorithm>
#include <bit>

#include "util/error.h"

namespace synopsis {

OverlapReport measure_overlap(std::span<const std::uint64_t> masks, int width, int height, int instances) {
  SYNOPSIS_CHECK(width > 0 && height > 0 && instances >= 0 && instances <= 64);
  SYNOPSIS_CHECK(masks.size() == static_cast<size_t>(width) * static_cast<size_t>(height));
  const size_t n = static_cast<size_t>(instances);
  OverlapReport out;
  out.silhouettes.resize(n);
  std::vector<std::array<int, 4>> box(n, {width, height, 0, 0});
  std::vector<long> shared(n * n, 0);
  long covered = 0, multiple = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint64_t m = masks[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
      if (m == 0) continue;
      SYNOPSIS_CHECK(instances == 64 || (m >> instances) == 0);
      ++covered;
      if (std::popcount(m) > 1) ++multiple;
      for (std::uint64_t bits = m; bits != 0; bits &= bits - 1) {
        const size_t i = static_cast<size_t>(std::countr_zero(bits));
        ++out.silhouettes[i].pixels;
        box[i] = {std::min(box[i][0], x), std::min(box[i][1], y), std::max(box[i][2], x + 1),
                  std::max(box[i][3], y + 1)};
        for (std::uint64_t later = bits & (bits - 1); later != 0; later &= later - 1)
          ++shared[i * n + static_cast<size_t>(std::countr_zero(later))];
      }
    }
  const double area = static_cast<double>(width) * static_cast<double>(height);
  for (size_t i = 0; i < n; ++i) {
    Silhouette& s = out.silhouettes[i];
    s.coverage = static_cast<double>(s.pixels) / area;
    if (s.pixels > 0) s.bbox = box[i];
  }
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b) {
      const long smaller = std::min(out.silhouettes[a].pixels, out.silhouettes[b].pixels);
      out.pairs.push_back({static_cast<int>(a), static_cast<int>(b),
                           smaller > 0 ? static_cast<double>(shared[a * n + b]) / static_cast<double>(smaller) : 0.0});
    }
  out.total = covered > 0 ? static_cast<double>(multiple) / static_cast<double>(covered) : 0.0;
  return out;
}

}  // namespace synopsis
