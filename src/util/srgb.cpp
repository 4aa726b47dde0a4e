#include "util/srgb.h"

#include <algorithm>
#include <cmath>

namespace synopsis {

double srgb_encode(double linear) {
  const double x = std::clamp(std::isnan(linear) ? 0.0 : linear, 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

double srgb_decode(double encoded) {
  const double x = std::clamp(encoded, 0.0, 1.0);
  return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
}

Eigen::Vector3f linear_from_srgb(const Eigen::Vector3f& srgb) {
  return Eigen::Vector3f(static_cast<float>(srgb_decode(srgb[0])), static_cast<float>(srgb_decode(srgb[1])),
                         static_cast<float>(srgb_decode(srgb[2])));
}

}  // namespace synopsis
