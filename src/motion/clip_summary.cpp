#include "motion/clip_summary.h"


#include "motion/kinematics.h"
#include "motion/reference_frame.h"

namespace synopsis {

ClipSummary summarize(const Clip& clip) {
  const Skeleton& s = clip.skeleton;
  const Motion& m = clip.motion;
  ClipSummary out;
  out.frames = m.frame_count;
  out.frame_time = m.frame_time;
  out.duration = m.duration();
  out.reference_frame = detect_reference_frame(s, m);

  out.rest_height = rest_height(s);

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
