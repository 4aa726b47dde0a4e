#include "figures/stick_figures.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cairo.h>
#include <cmath>
#include <memory>
#include <numeric>

#include "io/figure.h"
#include "io/png.h"
#include "util/error.h"

namespace synopsis {

namespace {

using namespace figure;

// Centre ink, left teal, right purple (ColorBrewer Dark2): apart from the renders' rank colours.
constexpr double kSideColours[3][3] = {
    {kInk, kInk, kInk}, {27 / 255.0, 158 / 255.0, 119 / 255.0}, {117 / 255.0, 112 / 255.0, 179 / 255.0}};
constexpr double kHeadRadius = 0.06;  // of the tallest pose
constexpr const char* kLegend =
    "teal: left \xc2\xb7 purple: right";  // the spine's ink and the head's disc say themselves

// s centred on x, its ink's vertical middle at y.
void centred_text(cairo_t* cr, const std::string& s, double x, double y) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, std::round(x - e.x_bearing - e.width / 2), std::round(y - e.y_bearing - e.height / 2));
  cairo_show_text(cr, s.c_str());
}

// ---- Projection and scale

// Screen positions, and depth towards the viewer (along right x up) to order the bones.
struct Projection {
  std::vector<Eigen::Vector2d> screen;
  std::vector<double> depth;
};

Projection project(const StickPose& pose, const StickView& view) {
  const Eigen::Vector3d towards_viewer = view.right.cross(view.up);
  Projection points;
  for (const Eigen::Vector3d& p : pose.joints) {
    points.screen.emplace_back(p.dot(view.right), p.dot(view.up));
    points.depth.push_back(p.dot(towards_viewer));
  }
  return points;
}

struct Extent {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  void add(const Eigen::Vector2d& p) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  double mid_x() const { return (x0 + x1) / 2; }
};

Extent extent_of(const Projection& points) {
  Extent e;
  for (const Eigen::Vector2d& p : points.screen) e.add(p);
  return e;
}

// The largest scale at which `width` x `height` (world units) fits the box; 1 when neither has
// any size (every joint at one point).
double fit_scale(double width, double height, double box_width, double box_height) {
  double s = INFINITY;
  if (width > 0.0) s = box_width / width;
  if (height > 0.0) s = std::min(s, box_height / height);
  return std::isfinite(s) ? s : 1.0;
}

// ---- Drawing

// One pose's bones and head, the world point (mid_x, ground) at pixel (x, y), `scale` pixels per
// unit, the head disc `head_radius` pixels. The farthest bones first, so that near limbs cross
// over far ones as they would in a picture. Returns the pixel above the pose's highest joint.
Eigen::Vector2d draw_bones(cairo_t* cr, const PoseSheet& sheet, const Projection& points, double mid_x, double ground,
                           double x, double y, double scale, double head_radius) {
  const std::vector<int>& parents = sheet.skeleton.parents;
  std::vector<int> bones;  // by child joint
  for (int j = 0; j < static_cast<int>(parents.size()); ++j)
    if (parents[j] >= 0) bones.push_back(j);
  const auto depth = [&](int j) { return points.depth[j] + points.depth[parents[j]]; };
  std::stable_sort(bones.begin(), bones.end(), [&](int a, int b) { return depth(a) < depth(b); });

  cairo_set_line_width(cr, kPoseBoneWidth);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  const auto pixel = [&](int j) {
    return Eigen::Vector2d(x + (points.screen[j].x() - mid_x) * scale, y - (points.screen[j].y() - ground) * scale);
  };
  for (int j : bones) {
    const double* c = kSideColours[sheet.skeleton.sides.empty() ? 0 : sheet.skeleton.sides[j]];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    const Eigen::Vector2d a = pixel(parents[j]), b = pixel(j);
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
    cairo_stroke(cr);
  }
  Eigen::Vector2d top = pixel(0);
  for (int j = 0; j < static_cast<int>(parents.size()); ++j)
    if (pixel(j).y() < top.y()) top = pixel(j);
  const int head = sheet.skeleton.head;
  if (head >= 0) {
    Eigen::Vector2d along = pixel(head) - pixel(parents[head]);
    along = along.norm() > 1e-9 ? Eigen::Vector2d(along.normalized()) : Eigen::Vector2d(0.0, -1.0);
    const Eigen::Vector2d c = pixel(head) + 0.7 * head_radius * along;
    cairo_new_sub_path(cr);
    cairo_arc(cr, c.x(), c.y(), head_radius, 0.0, 2.0 * M_PI);
    cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, kInk, kInk, kInk);
    cairo_set_line_width(cr, kPoseBoneWidth * 0.8);
    cairo_stroke(cr);
    if (c.y() - head_radius < top.y()) top = {c.x(), c.y() - head_radius};
  }
  return top;
}

void ground_line(cairo_t* cr, double x0, double x1, double y) {
  cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, x0, std::floor(y) + 0.5);
  cairo_line_to(cr, x1, std::floor(y) + 0.5);
  cairo_stroke(cr);
}

void check_sheet(const PoseSheet& sheet) {
  SYNOPSIS_CHECK(!sheet.poses.empty() && sheet.columns >= 0);
  const StickSkeleton& k = sheet.skeleton;
  const size_t joints = k.parents.size();
  SYNOPSIS_CHECK(joints > 0);
  for (size_t j = 0; j < joints; ++j) SYNOPSIS_CHECK(k.parents[j] >= -1 && k.parents[j] < static_cast<int>(j));
  SYNOPSIS_CHECK(k.sides.empty() || k.sides.size() == joints);
  SYNOPSIS_CHECK(std::all_of(k.sides.begin(), k.sides.end(), [](int s) { return s >= 0 && s <= 2; }));
  SYNOPSIS_CHECK(k.head == -1 || (k.head >= 0 && k.head < static_cast<int>(joints) && k.parents[k.head] >= 0));
  for (const StickPose& pose : sheet.poses) {
    SYNOPSIS_CHECK(pose.joints.size() == joints && pose.rank >= 1);
    SYNOPSIS_CHECK(
        std::all_of(pose.joints.begin(), pose.joints.end(), [](const Eigen::Vector3d& p) { return p.allFinite(); }));
  }
  const StickView& v = sheet.view;
  SYNOPSIS_CHECK(std::abs(v.right.norm() - 1.0) < 1e-6 && std::abs(v.up.norm() - 1.0) < 1e-6 &&
                 std::abs(v.right.dot(v.up)) < 1e-6);
}

}  // namespace

void write_pose_sheet_png(const std::filesystem::path& path, const PoseSheet& sheet) {
  check_sheet(sheet);
  const int n = static_cast<int>(sheet.poses.size());
  const int columns = sheet.columns > 0 ? std::min(sheet.columns, n) : n;
  const int rows = (n + columns - 1) / columns;

  std::vector<Projection> points;
  Extent all;
  double widest = 0.0;
  for (const StickPose& pose : sheet.poses) {
    points.push_back(project(pose, sheet.view));
    const Extent e = extent_of(points.back());
    widest = std::max(widest, e.x1 - e.x0);
    all.add({e.x0, e.y0});
    all.add({e.x1, e.y1});
  }
  const double ground = all.y0;
  constexpr double kInnerWidth = kPoseCellWidth - 2 * kPoseCellMargin,
                   kInnerHeight = kPoseCellHeight - 2 * kPoseCellMargin;
  // The head's disc reaches 1.7 radii above its joint: room for it inside the cell.
  const double headroom = sheet.skeleton.head >= 0 ? 1.0 + 1.7 * kHeadRadius : 1.0;
  const double scale = fit_scale(widest, (all.y1 - ground) * headroom, kInnerWidth, kInnerHeight);

  // The title may need more width than the cells; measure it on a scratch surface first.
  const Surface scratch(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
  const Context measure = canvas(scratch.get());
  set_font(measure.get(), 16, true);
  double text = text_width(measure.get(), sheet.title);
  set_font(measure.get(), 12);
  text = std::max(text, text_width(measure.get(), kLegend));
  const int width = std::max(columns * kPoseCellWidth, static_cast<int>(std::ceil(text)) + 2 * kPoseCellMargin);
  const double left = (width - columns * kPoseCellWidth) / 2.0;
  const int row_height = kPoseCellHeight + kPoseLabelHeight;
  const int height = kPoseSheetTitleHeight + rows * row_height + (sheet.strobe ? row_height : 0) + kPoseLabelHeight;
  const double head_radius = std::max(3.0, kHeadRadius * (all.y1 - ground) * scale);

  const Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  const Context context = white_canvas(surface.get());
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, kInk, kInk, kInk);
  set_font(cr, 16, true);
  centred_text(cr, sheet.title, width / 2.0, kPoseSheetTitleHeight / 2.0 + 2);

  for (int i = 0; i < n; ++i) {
    const double x0 = left + (i % columns) * kPoseCellWidth, y0 = kPoseSheetTitleHeight + (i / columns) * row_height;
    const double ground_y = y0 + kPoseCellHeight - kPoseCellMargin;
    ground_line(cr, x0 + kPoseCellMargin / 2.0, x0 + kPoseCellWidth - kPoseCellMargin / 2.0, ground_y);
    draw_bones(cr, sheet, points[i], extent_of(points[i]).mid_x(), ground, x0 + kPoseCellWidth / 2.0, ground_y, scale,
               head_radius);
    cairo_set_source_rgb(cr, kInk, kInk, kInk);
    set_font(cr, 12);
    centred_text(cr, sheet.poses[i].label, x0 + kPoseCellWidth / 2.0,
                 y0 + kPoseCellHeight + kPoseLabelHeight / 2.0 - 6);
  }

  if (sheet.strobe) {
    const double y0 = kPoseSheetTitleHeight + rows * row_height, ground_y = y0 + kPoseCellHeight - kPoseCellMargin;
    const double strobe_scale = std::min(scale, fit_scale(all.x1 - all.x0, 0.0, width - 2.0 * kPoseCellMargin, 0.0));
    ground_line(cr, kPoseCellMargin / 2.0, width - kPoseCellMargin / 2.0, ground_y);
    cairo_set_source_rgb(cr, kInk, kInk, kInk);
    set_font(cr, 12);
    centred_text(cr, "strobe: every pose at its true position, fading with rank", width / 2.0,
                 y0 + kPoseCellHeight + kPoseLabelHeight / 2.0 - 6);
    // Least important first, so that the most important ends on top; each pose is composed
    // opaque and then faded as a whole, so its own crossing bones do not darken.
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return sheet.poses[a].rank < sheet.poses[b].rank; });
    for (int k = n - 1; k >= 0; --k) {
      cairo_push_group(cr);
      const Eigen::Vector2d top = draw_bones(cr, sheet, points[order[k]], all.mid_x(), ground, width / 2.0, ground_y,
                                             strobe_scale, head_radius * strobe_scale / scale);
      cairo_set_source_rgb(cr, kInk, kInk, kInk);
      set_font(cr, 11, true);
      centred_text(cr, std::to_string(sheet.poses[order[k]].rank), top.x(), top.y() - 9);
      cairo_pop_group_to_source(cr);
      cairo_paint_with_alpha(cr, n > 1 ? 1.0 - (1.0 - kStrobeMinOpacity) * k / (n - 1) : 1.0);
    }
  }
  cairo_set_source_rgb(cr, kInk, kInk, kInk);
  set_font(cr, 12);
  centred_text(cr, kLegend, width / 2.0, height - kPoseLabelHeight / 2.0 - 2);
  write_png(path, surface.get(), sheet.title);
}

}  // namespace synopsis
