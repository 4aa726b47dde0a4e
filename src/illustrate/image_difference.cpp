#include "illustrate/image_difference.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "util/error.h"
#include "util/srgb.h"

namespace synopsis {

namespace {

constexpr double kColourStep = 4.0 / 255.0;
constexpr int kRadius = 5;  // the 11 x 11 window
constexpr double kSigma = 1.5;
constexpr double kC1 = 0.01 * 0.01, kC2 = 0.03 * 0.03;  // (K L)^2 with L = 1

std::vector<double> encoded(const Frame& f, const Eigen::Vector3f& background) {
  const std::vector<float> rgb = flatten(f, background);
  std::vector<double> out(rgb.size());
  std::transform(rgb.begin(), rgb.end(), out.begin(),
                 [](float v) { return srgb_encode(std::clamp(static_cast<double>(v), 0.0, 1.0)); });
  return out;
}

// Separable Gaussian blur of a w x h image, the window cut and renormalised at the borders.
std::vector<double> blur(const std::vector<double>& image, int w, int h) {
  std::vector<double> kernel(2 * kRadius + 1);
  for (int k = -kRadius; k <= kRadius; ++k)
    kernel[static_cast<size_t>(k + kRadius)] = std::exp(-k * k / (2 * kSigma * kSigma));
  const auto pass = [&](const std::vector<double>& in, bool rows) {
    std::vector<double> out(in.size());
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double sum = 0.0, weight = 0.0;
        for (int k = -kRadius; k <= kRadius; ++k) {
          const int u = rows ? x + k : x, v = rows ? y : y + k;
          if (u < 0 || u >= w || v < 0 || v >= h) continue;
          const double g = kernel[static_cast<size_t>(k + kRadius)];
          sum += g * in[static_cast<size_t>(v) * w + u];
          weight += g;
        }
        out[static_cast<size_t>(y) * w + x] = sum / weight;
      }
    return out;
  };
  return pass(pass(image, true), false);
}

}  // namespace

ImageDifference image_difference(const Frame& a, const Frame& b, const Eigen::Vector3f& background) {
  SYNOPSIS_CHECK(a.width == b.width && a.height == b.height);
  const int w = a.width, h = a.height;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  const std::vector<double> ea = encoded(a, background), eb = encoded(b, background);

  ImageDifference d;
  size_t figure = 0, changed = 0;
  std::vector<double> ya(n), yb(n);
  for (size_t i = 0; i < n; ++i) {
    if (a.mask[i] != 0 || b.mask[i] != 0) {
      ++figure;
      double step = 0.0;
      for (size_t c = 0; c < 3; ++c) step = std::max(step, std::abs(ea[3 * i + c] - eb[3 * i + c]));
      if (step > kColourStep) ++changed;
    }
    ya[i] = 0.2126 * ea[3 * i] + 0.7152 * ea[3 * i + 1] + 0.0722 * ea[3 * i + 2];
    yb[i] = 0.2126 * eb[3 * i] + 0.7152 * eb[3 * i + 1] + 0.0722 * eb[3 * i + 2];
  }
  d.pixels_differ = figure > 0 ? static_cast<double>(changed) / static_cast<double>(figure) : 0.0;

  std::vector<double> aa(n), bb(n), ab(n);
  for (size_t i = 0; i < n; ++i) aa[i] = ya[i] * ya[i], bb[i] = yb[i] * yb[i], ab[i] = ya[i] * yb[i];
  const std::vector<double> ma = blur(ya, w, h), mb = blur(yb, w, h), saa = blur(aa, w, h), sbb = blur(bb, w, h),
                            sab = blur(ab, w, h);
  double total = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double va = saa[i] - ma[i] * ma[i], vb = sbb[i] - mb[i] * mb[i], cov = sab[i] - ma[i] * mb[i];
    total += ((2 * ma[i] * mb[i] + kC1) * (2 * cov + kC2)) / ((ma[i] * ma[i] + mb[i] * mb[i] + kC1) * (va + vb + kC2));
  }
  d.ssim = n > 0 ? total / static_cast<double>(n) : 1.0;
  return d;
}

}  // namespace synopsis
