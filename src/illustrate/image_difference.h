// image_difference.h — how much two renders of one view differ, as a reader would see it.
//
// Both frames are flattened over the background and encoded to sRGB (what a PNG holds), then:
//   pixels_differ  the share of the figures' pixels (a pixel any instance covers in either
//                  frame) whose colour differs by more than 4/255 in some channel: how much of
//                  the figure changed, whatever the size of the picture around it
//   ssim           the mean structural similarity of the two pictures' luma (Wang, Bovik, Sheikh
//                  and Simoncelli 2004: an 11 x 11 Gaussian window of sigma 1.5, K1 = 0.01,
//                  K2 = 0.03, windows cut at the borders): 1 for the same picture, lower as the
//                  structure a reader sees changes
// Written here rather than taken from a library: the only packaged SSIM is OpenCV contrib's
// quality module, a large dependency for forty lines of a published formula.
//
// Errors: SYNOPSIS_CHECK for frames of different sizes.
#pragma once

#include <Eigen/Core>

#include "render/frame.h"

namespace synopsis {

struct ImageDifference {
  double pixels_differ = 0.0;
  double ssim = 1.0;
};

ImageDifference image_difference(const Frame& a, const Frame& b, const Eigen::Vector3f& background);

}  // namespace synopsis
