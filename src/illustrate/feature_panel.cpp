#include "illustrate/feature_panel.h"

#include <algorithm>

#include "util/error.h"

namespace synopsis {

std::optional<int> feature_panel(const PagePlacement& placement) {
  std::optional<int> best;
  long best_area = -1, second = -1;
  for (size_t i = 0; i < placement.panels.size(); ++i) {
    const PixelRect& r = placement.panels[i].image;
    const long area = static_cast<long>(r.width) * r.height;
    if (area > best_area) {
      second = best_area;
      best_area = area;
      best = static_cast<int>(i);
    } else if (area > second) {
      second = area;
    }
  }
  // "Larger" by more than rounding: a grid's panels can differ by a pixel.
  if (!best || placement.panels.size() < 2 || best_area * 10 < second * 11) return std::nullopt;
  return best;
}

std::vector<KeyPose> poses_around(std::span<const KeyPose> ranked, int k, int feature) {
  SYNOPSIS_CHECK(k >= 1 && feature >= 0 && feature < k && ranked.size() >= static_cast<size_t>(k));
  const KeyPose& first = ranked.front();
  std::vector<KeyPose> out{first};
  std::vector<bool> taken(ranked.size(), false);
  taken[0] = true;
  int before = feature, after = k - 1 - feature;
  for (size_t i = 1; i < ranked.size() && static_cast<int>(out.size()) < k; ++i) {
    int& room = ranked[i].frame < first.frame ? before : after;
    if (room == 0) continue;
    --room;
    taken[i] = true;
    out.push_back(ranked[i]);
  }
  for (size_t i = 1; i < ranked.size() && static_cast<int>(out.size()) < k; ++i)
    if (!taken[i]) out.push_back(ranked[i]);
  std::stable_sort(out.begin(), out.end(), [](const KeyPose& a, const KeyPose& b) { return a.rank < b.rank; });
  return out;
}

}  // namespace synopsis
