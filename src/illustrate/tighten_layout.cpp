#include "illustrate/tighten_layout.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "util/error.h"

namespace synopsis {

namespace {

struct Pixel {
  int x, y;
};

// The placed poses' bits on a canvas wide enough for every offset the slides can reach.
class Canvas {
 public:
  Canvas(int x0, int x1, int height) : x0_(x0), width_(x1 - x0), bits_(static_cast<size_t>(width_) * height, 0) {}
  std::uint64_t at(int x, int y) const {
    return x < x0_ || x >= x0_ + width_ ? 0 : bits_[static_cast<size_t>(y) * width_ + (x - x0_)];
  }
  void put(int x, int y, std::uint64_t bit) { bits_[static_cast<size_t>(y) * width_ + (x - x0_)] |= bit; }

 private:
  int x0_, width_;
  std::vector<std::uint64_t> bits_;
};

}  // namespace

std::vector<double> tighten_layout(std::span<const std::uint64_t> masks, int width, int height,
                                   std::span<const int> instances_in_time_order, std::span<const double> offsets,
                                   double limit, int gap) {
  SYNOPSIS_CHECK(width > 0 && height > 0 && masks.size() == static_cast<size_t>(width) * static_cast<size_t>(height));
  SYNOPSIS_CHECK(offsets.size() == instances_in_time_order.size());
  SYNOPSIS_CHECK(limit >= 0.0 && limit <= 1.0 && gap >= 0);
  const size_t n = instances_in_time_order.size();
  std::vector<std::vector<Pixel>> pixels(n);
  std::vector<double> centre(n, 0.0);
  for (size_t k = 0; k < n; ++k) {
    const int instance = instances_in_time_order[k];
    SYNOPSIS_CHECK(instance >= 0 && instance < 64);
    SYNOPSIS_CHECK(std::isfinite(offsets[k]));
    const std::uint64_t bit = std::uint64_t{1} << instance;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        if (masks[static_cast<size_t>(y) * width + x] & bit) {
          pixels[k].push_back({x, y});
          centre[k] += x + 0.5;
        }
    if (!pixels[k].empty()) centre[k] /= static_cast<double>(pixels[k].size());
  }
  std::vector<double> out(offsets.begin(), offsets.end());
  if (n < 2) return out;

  // A pose slides at most back to the previous centre, which is at least the first pose's
  // centre minus an image width from the smallest offset.
  const auto [lo, hi] = std::minmax_element(offsets.begin(), offsets.end());
  Canvas canvas(static_cast<int>(std::floor(*lo)) - 2 * width - 2, static_cast<int>(std::ceil(*hi)) + 2 * width + 2,
                height);
  std::vector<long> placed_area(n, 0);
  const auto place = [&](size_t k, int dx) {
    for (const Pixel& p : pixels[k]) canvas.put(p.x + dx, p.y, std::uint64_t{1} << k);
    placed_area[k] = static_cast<long>(pixels[k].size());
  };
  // Whether pose k at integer offset dx keeps the free-space rule against poses 0..k-1.
  const auto fits = [&](size_t k, int dx) {
    if (pixels[k].empty()) return true;
    long on_placed = 0;
    std::vector<long> on(k, 0);
    for (const Pixel& p : pixels[k]) {
      const std::uint64_t m = canvas.at(p.x + dx, p.y);
      if (m == 0) continue;
      ++on_placed;
      for (std::uint64_t bits = m; bits != 0; bits &= bits - 1) ++on[static_cast<size_t>(std::countr_zero(bits))];
    }
    if (static_cast<double>(on_placed) > limit * static_cast<double>(pixels[k].size())) return false;
    for (size_t j = 0; j < k; ++j)
      if (placed_area[j] > 0 && static_cast<double>(on[j]) > limit * static_cast<double>(placed_area[j])) return false;
    return true;
  };

  int previous = static_cast<int>(std::lround(offsets[0]));
  out[0] = offsets[0];
  place(0, previous);
  double previous_centre = centre[0] + previous;
  for (size_t k = 1; k < n; ++k) {
    const int annealed = static_cast<int>(std::lround(offsets[k]));
    const int followed = annealed - (static_cast<int>(std::lround(offsets[k - 1])) - previous);
    int dx = followed;
    if (pixels[k].empty()) {
      dx = annealed;
    } else if (fits(k, dx)) {
      while (centre[k] + (dx - 1) > previous_centre && fits(k, dx - 1 - gap)) --dx;
    } else {
      while (dx < annealed && !fits(k, dx)) ++dx;
    }
    out[k] = offsets[k] + (dx - annealed);
    place(k, dx);
    previous = dx;
    if (!pixels[k].empty()) previous_centre = centre[k] + dx;
  }
  return out;
}

}  // namespace synopsis
