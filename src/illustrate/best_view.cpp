#include "illustrate/best_view.h"

#include <cmath>

#include "util/error.h"

namespace synopsis {

std::vector<CameraSpec> view_candidates(const CameraSpec& automatic) {
  std::vector<CameraSpec> out;
  const double raised = std::min(80.0, automatic.elevation + 20.0);
  const auto add = [&](double azimuth, double elevation, bool orthographic) {
    if (std::abs(azimuth) > 80.0) return;
    CameraSpec c = automatic;
    c.azimuth = azimuth;
    c.elevation = elevation;
    c.orthographic = orthographic;
    out.push_back(c);
  };
  for (const double elevation : {automatic.elevation, raised})
    for (const double turn : {0.0, -20.0, 20.0, -40.0, 40.0})
      add(automatic.azimuth + turn, elevation, automatic.orthographic);
  for (const double elevation : {automatic.elevation, raised})
    add(automatic.azimuth, elevation, !automatic.orthographic);
  return out;
}

int choose_view(const std::vector<ViewTrial>& trials) {
  SYNOPSIS_CHECK(!trials.empty());
  int best = 0;
  for (int i = 1; i < static_cast<int>(trials.size()); ++i)
    if (trials[static_cast<size_t>(i)].in_order &&
        trials[static_cast<size_t>(i)].overlap < trials[static_cast<size_t>(best)].overlap)
      best = i;
  return trials[static_cast<size_t>(best)].overlap < kBestViewGain * trials[0].overlap ? best : 0;
}

}  // namespace synopsis
