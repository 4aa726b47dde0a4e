#include "render/frame.h"

namespace synopsis {

std::vector<float> flatten(const Frame& frame, const Eigen::Vector3f& background) {
  const std::size_t n = static_cast<std::size_t>(frame.width) * frame.height;
  std::vector<float> rgb(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = &frame.rgba[4 * i];
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = p[c] + (1.0f - p[3]) * background[c];
  }
  return rgb;
}

RenderStats& RenderStats::operator+=(const RenderStats& other) {
  camera_rays += other.camera_rays;
  continuation_rays += other.continuation_rays;
  shadow_rays += other.shadow_rays;
  ambient_rays += other.ambient_rays;
  probe_rays += other.probe_rays;
  culled_queries += other.culled_queries;
  build_seconds += other.build_seconds;
  shade_seconds += other.shade_seconds;
  outline_seconds += other.outline_seconds;
  total_seconds += other.total_seconds;
  return *this;
}

}  // namespace synopsis
