// diff_page.h — the picture of a motion diff (pipeline/motion_diff.h): A's key poses beside B's
// at the same moments.
//
// A page of three rows and one column per key pose of A, in time order:
//   A       A's pose alone
//   B       B's pose at the moment the diff found, in the same material and view, so the image
//           difference between the two rows (image_difference.h) is the poses' own
//   A + B   both in one view, A blue and B orange, each a ghost over the other: where they agree
//           the colours mix, where they part each shows in its own colour
// Every column is seen the same way (panel_camera.h: the view of A's poses, each panel slid to
// its pose), framed on both poses, so a B that moved away from A stays in the picture; the floor
// is A's. A column whose pose differs is bordered in red, and its caption names the joint that
// turned most and the distance of the joint that moved most. B's lengths are drawn in A's units.
//
// Errors: InputError from the renderer or the framing (e.g. a request over the image limits).
#pragma once

#include <vector>

#include "illustrate/image_difference.h"
#include "illustrate/strobe.h"
#include "motion/clip.h"
#include "pipeline/motion_diff.h"
#include "render/page.h"

namespace synopsis {

struct DiffPageOptions {
  int width = 1400;  // pixels at most: columns are up to 300 pixels wide
  int spp = 16;
  bool outline = true;
  double tolerance = 0.02;  // metres, for the captions: the diff's own tolerance
};

struct DiffPage {
  Page page;
  std::vector<ImageDifference> images;  // one per pose of the diff, in its order (by A's rank)
  RenderStats stats;
};

DiffPage render_diff_page(const Clip& a, const Clip& b, const MotionDiff& diff, const StrobeLook& look,
                          const DiffPageOptions& options);

}  // namespace synopsis
