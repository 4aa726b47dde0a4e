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

}  // namespace synopsis
