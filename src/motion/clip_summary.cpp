#include "motion/clip_summary.h"

#include <array>

#include "motion/kinematics.h"
#include "motion/reference_frame.h"

namespace synopsis {

UnitsGuess guess_units(double h) {
  struct Range {
    double low, high;
    const char* name;
    double metres;
  };
  // CMU's ASF length unit is 1/0.45 inch (`:units length 0.45`): metres = value * 0.0254 / 0.45.
  static const std::array<Range, 6> ranges = {{{1.2, 2.3, "metres", 1.0},
                                               {12, 23, "decimetres", 0.1},
                                               {21, 41, "CMU ASF units (1/0.45 inch)", 0.0254 / 0.45},
                                               {47, 91, "inches", 0.0254},
                                               {120, 230, "centimetres", 0.01},
                                               {1200, 2300, "millimetres", 0.001}}};
  // Decimetres and CMU units overlap at 21-23; a CMU skeleton is ~30 units tall, so prefer CMU there.
  for (auto it = ranges.rbegin(); it != ranges.rend(); ++it)
    if (h >= it->low && h <= it->high) return {it->name, it->metres};
  return {"unknown", 0.0};
}

ClipSummary summarize(const Clip& clip) {
  const Skeleton& s = clip.skeleton;
  const Motion& m = clip.motion;
  ClipSummary out;
  out.frames = m.frame_count;
  out.frame_time = m.frame_time;
  out.duration = m.duration();
  out.reference_frame = detect_reference_frame(s, m);

  out.rest_height = rest_height(s);
  out.units = guess_units(out.rest_height);

  const int first = out.reference_frame ? *out.reference_frame + 1 : 0;
  const std::vector<Eigen::Vector3d> positions = joint_positions(s, m);
  const size_t begin = static_cast<size_t>(std::min(first, m.frame_count - 1)) * s.joint_count();
  out.bbox_min = out.bbox_max = positions[begin];
  for (size_t i = begin; i < positions.size(); ++i) {
    out.bbox_min = out.bbox_min.cwiseMin(positions[i]);
    out.bbox_max = out.bbox_max.cwiseMax(positions[i]);
  }
  return out;
}

}  // namespace synopsis
