// page.h — the finished picture of any style, as data: rendered panels placed on a page, and
// the 2-D marks drawn over them (panel borders, captions, a title, trajectories, arrows, segment
// markers). The illustrate stage decides what goes where; io/page_file.h turns a Page into pixels
// (PNG, EXR with the panels' AOVs) or into a vector figure (PDF, SVG). It lives here, beside the
// Frame its panels hold, so that io needs the renderer's types and nothing of illustrate.
//
// Coordinates are page pixels: x from the left edge, y down from the top edge, (0, 0) the top-left
// corner of the top-left pixel. Colours are sRGB in [0, 1] (as a user writes them), except the
// panels' frames, which are the renderer's linear premultiplied RGBA.
//
// Drawing order: background, panels (their frames, unscaled: a panel's frame is exactly its
// rect's size), then marks in order, then texts in order. A mark or text with a `clip` rect is
// drawn only inside it (a trajectory stays inside its panel).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "render/frame.h"

namespace synopsis {

struct PageRect {
  int x = 0, y = 0, width = 0, height = 0;
};

struct PagePanel {
  PageRect rect;  // frame.width == rect.width, frame.height == rect.height
  Frame frame;
  double border_width = 0.0;  // pixels, drawn centred on the rect's edge; 0 = none
  Eigen::Vector3f border_colour = Eigen::Vector3f::Zero();
};

struct PageMark {
  enum class Kind {
    kLine,    // a polyline through `points`
    kArrow,   // a polyline with an arrowhead at its last point
    kMarker,  // a filled disc of `radius` at points[0] with `label` (e.g. "2") centred on it
  };
  Kind kind = Kind::kLine;
  std::vector<Eigen::Vector2d> points;
  double width = 2.0;    // line width, pixels
  double radius = 10.0;  // kMarker
  bool dashed = false;
  Eigen::Vector3f colour = Eigen::Vector3f::Zero();
  double opacity = 1.0;
  std::string label;  // kMarker: drawn in white, bold, sized to the disc
  std::optional<PageRect> clip;
};

struct PageText {
  enum class Align { kLeft, kCentre, kRight };
  std::string text;         // UTF-8, one line
  double x = 0.0, y = 0.0;  // the anchor: left/centre/right end of the text's baseline
  double size = 14.0;       // font size, pixels
  bool bold = false;
  Align align = Align::kLeft;
  Eigen::Vector3f colour = Eigen::Vector3f::Constant(0.12f);
  std::optional<PageRect> clip;
};

struct Page {
  int width = 0, height = 0;
  Eigen::Vector3f background = Eigen::Vector3f::Ones();  // sRGB; ignored where `alpha`
  bool alpha = false;  // gutters and margins transparent (the panels keep their own alpha)
  std::vector<PagePanel> panels;
  std::vector<PageMark> marks;
  std::vector<PageText> texts;
};

}  // namespace synopsis
