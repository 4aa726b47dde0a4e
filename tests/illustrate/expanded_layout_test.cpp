#include "illustrate/expanded_layout.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

#include "util/error.h"

namespace synopsis {
namespace {

using Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;

struct Canvas {
  int w, h;
  std::vector<std::uint64_t> masks;
  Canvas(int width, int height) : w(width), h(height), masks(static_cast<size_t>(width * height), 0) {}
  void set(int instance, int x, int y) { masks[static_cast<size_t>(y * w + x)] |= std::uint64_t{1} << instance; }
};

PoseEllipse circle(double x, double y, double r) { return {Vector2d(x, y), Vector2d(r, r), 0.0}; }

std::vector<Vector2d> zeros(size_t n) { return std::vector<Vector2d>(n, Vector2d::Zero()); }

// Projections of the placed centres on the original layout's direction never decrease.
void expect_time_order(const std::vector<PoseEllipse>& ellipses, const LayoutResult& r) {
  const Vector2d dir = layout_direction(ellipses);
  for (size_t i = 1; i < ellipses.size(); ++i)
    EXPECT_LE(dir.dot(ellipses[i - 1].centre + r.offsets[i - 1]), dir.dot(ellipses[i].centre + r.offsets[i]))
        << "poses " << i - 1 << " and " << i;
}

// A jump in place: six tall poses drifting 2 px a pose to the right and bobbing up and down.
std::vector<PoseEllipse> jump_in_place() {
  const double bob[] = {0, -3, -5, -5, -3, 0};
  std::vector<PoseEllipse> e;
  for (int i = 0; i < 6; ++i) e.push_back({Vector2d(100 + 2 * i, 100 + bob[i]), Vector2d(20, 8), kPi / 2});
  return e;
}

TEST(ExpandedEllipse, AFilledRectangleGivesItsMomentEllipse) {
  Canvas c(40, 30);
  for (int y = 10; y < 16; ++y)
    for (int x = 5; x < 25; ++x) c.set(2, x, y);
  const std::optional<PoseEllipse> e = ellipse_of(c.masks, c.w, c.h, 2);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->centre.x(), 15.0, 1e-12);
  EXPECT_NEAR(e->centre.y(), 13.0, 1e-12);
  // W x H rectangle: semi-axes W / sqrt 3 and H / sqrt 3.
  EXPECT_NEAR(e->axes.x(), 20 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(e->axes.y(), 6 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(e->axes.x() / e->axes.y(), 20.0 / 6.0, 1e-9);
  EXPECT_EQ(e->angle, 0.0);
}

TEST(ExpandedEllipse, ARotatedBlobGivesItsAngleAndAxes) {
  for (const double angle : {kPi / 6, -kPi / 4, kPi / 2}) {
    Canvas c(80, 80);
    const double ca = std::cos(angle), sa = std::sin(angle);
    for (int y = 0; y < 80; ++y)
      for (int x = 0; x < 80; ++x) {
        const double dx = x + 0.5 - 40, dy = y + 0.5 - 38;
        const double u = ca * dx + sa * dy, v = -sa * dx + ca * dy;  // along, across the major axis
        if ((u / 30) * (u / 30) + (v / 8) * (v / 8) <= 1) c.set(0, x, y);
      }
    const PoseEllipse e = *ellipse_of(c.masks, c.w, c.h, 0);
    EXPECT_NEAR(e.centre.x(), 40, 0.05) << angle;
    EXPECT_NEAR(e.centre.y(), 38, 0.05) << angle;
    EXPECT_NEAR(e.angle, angle, 0.01) << angle;  // a filled ellipse gives itself back
    EXPECT_NEAR(e.axes.x(), 30, 0.3) << angle;
    EXPECT_NEAR(e.axes.y(), 8, 0.15) << angle;
  }
}

TEST(ExpandedEllipse, AnEmptySilhouetteHasNoEllipse) {
  Canvas c(8, 8);
  c.set(0, 3, 3);
  EXPECT_FALSE(ellipse_of(c.masks, c.w, c.h, 1).has_value());
  const PoseEllipse one = *ellipse_of(c.masks, c.w, c.h, 0);  // a single pixel: a round unit square
  EXPECT_NEAR(one.axes.x(), 1 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(one.axes.y(), 1 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(one.angle, 0.0);
}

TEST(ExpandedEnergy, TermsHaveTheirKnownValues) {
  LayoutOptions o;
  o.anchor_weight = 0;
  // Three circles of radius 10 on a line, 30 apart: gap 10 each, poses 0 and 2 at s = 60 / 20 = 3.
  const std::vector<PoseEllipse> line = {circle(0, 0, 10), circle(30, 0, 10), circle(60, 0, 10)};
  o.gap = 10;
  LayoutEnergy e = layout_energy(line, zeros(3), o);
  EXPECT_NEAR(e.orientation, 0, 1e-15);
  EXPECT_NEAR(e.distance, 0, 1e-15);
  EXPECT_EQ(e.occlusion, 0);
  EXPECT_NEAR(e.repulsion, std::exp(-9.0), 1e-12);  // (3 / 1)^2

  // Far apart, the non-consecutive pair does not repel.
  std::vector<Vector2d> off = zeros(3);
  off[2] = Vector2d(1000, 0);
  EXPECT_LT(layout_energy(line, off, o).repulsion, 1e-100);

  // Touching (s = 1): exp(-1).
  off[2] = Vector2d(-40, 0);  // pose 2 at x = 20, 20 from pose 0
  EXPECT_NEAR(layout_energy(line, off, o).repulsion, std::exp(-1.0), 1e-12);

  // Pose 1 moved off the line: 1 - cos 90 = 1 before it, 1 - cos(atan 1/2) after it.
  off = zeros(3);
  off[1] = Vector2d(-30, 30);  // pose 1 at (0, 30): 0 -> 1 straight down, 1 -> 2 along (2, -1)
  e = layout_energy(line, off, o);
  EXPECT_NEAR(e.orientation, 1.0 + (1.0 - 2 / std::sqrt(5.0)), 1e-12);

  // Consecutive poses on one spot: the largest occlusion, and the gap is -R (R = 20).
  const std::vector<PoseEllipse> two = {circle(0, 0, 10), circle(30, 0, 10)};
  o.gap = 0;
  off = zeros(2);
  off[1] = Vector2d(-30, 0);
  e = layout_energy(two, off, o);
  EXPECT_DOUBLE_EQ(e.occlusion, o.occlusion_weight);
  EXPECT_DOUBLE_EQ(e.distance, 1.0);
  EXPECT_DOUBLE_EQ(e.orientation, 1.0);  // no direction left: cos counts as 0
  off[1] = Vector2d(-15, 0);             // half-way in: s = 0.75
  EXPECT_DOUBLE_EQ(layout_energy(two, off, o).occlusion, o.occlusion_weight * 0.0625);

  // The proximity range [gap, gap + slack] costs nothing anywhere inside it.
  o.gap = 5;
  o.gap_slack = 10;
  EXPECT_EQ(layout_energy(two, zeros(2), o).distance, 0);  // gap 10
  off[1] = Vector2d(10, 0);                                // gap 20: 5 past the range, over R = 20
  EXPECT_DOUBLE_EQ(layout_energy(two, off, o).distance, 0.0625);

  // The anchor: w_a |o|^2 / a^2.
  o.anchor_weight = 0.5;
  off[1] = Vector2d(0, 20);
  EXPECT_DOUBLE_EQ(layout_energy(two, off, o).anchor, 0.5 * 4);
}

TEST(ExpandedOverlap, MeasuresTheSharedFractionOfTheSmaller) {
  const std::vector<PoseEllipse> e = {circle(0, 0, 10), circle(0, 0, 10), circle(100, 0, 5)};
  EXPECT_DOUBLE_EQ(ellipse_overlap(e, zeros(3)), 1.0);  // 0 and 1 identical, 2 apart
  std::vector<Vector2d> off = zeros(3);
  off[2] = Vector2d(-100, 0);  // the small one inside both
  EXPECT_DOUBLE_EQ(ellipse_overlap(e, off), 3.0);
  off = zeros(3);
  off[1] = Vector2d(25, 0);
  EXPECT_DOUBLE_EQ(ellipse_overlap(e, off), 0.0);
  off[1] = Vector2d(10, 0);  // circles half a diameter apart share 39% of their area
  EXPECT_NEAR(ellipse_overlap(e, off), (2 * std::acos(0.5) - std::sin(2 * std::acos(0.5))) / kPi, 0.03);
}

TEST(ExpandedLayout, AJumpInPlaceIsSpreadOutInTimeOrder) {
  const std::vector<PoseEllipse> e = jump_in_place();
  LayoutOptions o;
  o.gap = 4;
  const LayoutResult r = expand_layout(e, o);
  ASSERT_EQ(r.offsets.size(), e.size());
  EXPECT_GT(r.overlap_before, 8.0);  // of 15 pairs, all overlap
  EXPECT_LT(r.energy_after, 0.5 * r.energy_before);
  EXPECT_LT(r.overlap_after, 0.3 * r.overlap_before);
  expect_time_order(e, r);
  // Consecutive poses keep their left-to-right order and end up near the proximity range.
  for (size_t i = 1; i < e.size(); ++i) {
    const Vector2d d = e[i].centre + r.offsets[i] - e[i - 1].centre - r.offsets[i - 1];
    EXPECT_GT(d.x(), 0) << i;
    EXPECT_GT(d.norm(), 12) << i;  // two semi-minor axes: 16 touching
    EXPECT_LT(d.norm(), 30) << i;
  }
  EXPECT_NEAR(r.energy_after, layout_energy(e, r.offsets, o).total, 1e-12);
  EXPECT_NEAR(r.overlap_before, ellipse_overlap(e, zeros(e.size())), 1e-12);
}

TEST(ExpandedLayout, HorizontalOnlyMovesAlongXInTimeOrder) {
  const std::vector<PoseEllipse> e = jump_in_place();
  LayoutOptions o;
  o.gap = 4;
  o.horizontal_only = true;
  const LayoutResult r = expand_layout(e, o);
  for (const Vector2d& off : r.offsets) EXPECT_EQ(off.y(), 0.0);
  EXPECT_LT(r.overlap_after, 0.3 * r.overlap_before);
  for (size_t i = 1; i < e.size(); ++i)
    EXPECT_GE(e[i].centre.x() + r.offsets[i].x(), e[i - 1].centre.x() + r.offsets[i - 1].x()) << i;
  std::vector<PoseEllipse> backwards(e.rbegin(), e.rend());  // even when the poses drift leftwards
  const LayoutResult b = expand_layout(backwards, o);
  for (size_t i = 1; i < e.size(); ++i)
    EXPECT_GE(backwards[i].centre.x() + b.offsets[i].x(), backwards[i - 1].centre.x() + b.offsets[i - 1].x()) << i;
}

TEST(ExpandedLayout, ALayoutWithoutOcclusionStaysAlmostUnchanged) {
  std::vector<PoseEllipse> e;
  for (int i = 0; i < 5; ++i) e.push_back(circle(30.0 * i, 50, 10));  // gaps of 10
  LayoutOptions o;
  o.gap = 5;
  o.gap_slack = 10;
  const LayoutResult r = expand_layout(e, o);
  EXPECT_EQ(r.overlap_before, 0.0);
  EXPECT_EQ(r.overlap_after, 0.0);
  EXPECT_LE(r.energy_after, r.energy_before);
  for (size_t i = 0; i < e.size(); ++i)
    EXPECT_LT(r.offsets[i].norm(), 3.0) << i << " " << r.offsets[i].transpose();  // < 0.3 radius
}

TEST(ExpandedLayout, AnOutOfOrderLayoutEndsInOrder) {
  // Along x: 0, 40, 20, 60 — pose 2 starts behind pose 1.
  const std::vector<PoseEllipse> e = {circle(0, 0, 8), circle(40, 5, 8), circle(20, 10, 8), circle(60, 0, 8)};
  const LayoutResult r = expand_layout(e, LayoutOptions{});
  expect_time_order(e, r);
}

TEST(ExpandedLayout, StaysInsideTheCanvas) {
  const std::vector<PoseEllipse> e = jump_in_place();
  LayoutOptions o;
  o.gap = 4;
  o.canvas = std::array<double, 4>{60, 70, 160, 130};
  const LayoutResult r = expand_layout(e, o);
  for (size_t i = 0; i < e.size(); ++i) {
    const Vector2d p = e[i].centre + r.offsets[i];
    // Upright ellipses: half-extents 8 across, 20 up and down.
    EXPECT_GE(p.x() - 8, 60 - 1e-9) << i;
    EXPECT_LE(p.x() + 8, 160 + 1e-9) << i;
    EXPECT_GE(p.y() - 20, 70 - 1e-9) << i;
    EXPECT_LE(p.y() + 20, 130 + 1e-9) << i;
  }
  EXPECT_LT(r.overlap_after, 0.3 * r.overlap_before);
  expect_time_order(e, r);
}

TEST(ExpandedLayout, IsDeterministicPerSeed) {
  std::vector<PoseEllipse> e = jump_in_place();
  e.push_back({Vector2d(112, 98), Vector2d(18, 9), 1.4});  // seven poses
  LayoutOptions o;
  o.gap = 4;
  const LayoutResult a = expand_layout(e, o);
  const LayoutResult b = expand_layout(e, o);
  ASSERT_EQ(a.offsets.size(), b.offsets.size());
  for (size_t i = 0; i < a.offsets.size(); ++i) {
    EXPECT_EQ(a.offsets[i].x(), b.offsets[i].x());
    EXPECT_EQ(a.offsets[i].y(), b.offsets[i].y());
  }
  EXPECT_EQ(a.energy_after, b.energy_after);

  o.seed = 7;
  const LayoutResult c = expand_layout(e, o);
  expect_time_order(e, c);
  EXPECT_LT(c.energy_after, 0.5 * c.energy_before);
  EXPECT_LT(c.overlap_after, 0.3 * c.overlap_before);
}

TEST(ExpandedLayout, RejectsBadInputAndFailsItsChecksOnBadOptions) {
  const std::vector<PoseEllipse> e = {circle(0, 0, 5), circle(10, 0, 5)};
  const auto bad = [&](auto change) {  // options no user sets: a bug, not an input error
    LayoutOptions o;
    change(o);
    EXPECT_THROW(expand_layout(e, o), InternalError);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  bad([](LayoutOptions& o) { o.iterations = 0; });
  bad([](LayoutOptions& o) { o.repulsion_weight = -1; });
  bad([](LayoutOptions& o) { o.occlusion_weight = -0.5; });
  bad([&](LayoutOptions& o) { o.orientation_weight = nan; });
  bad([](LayoutOptions& o) { o.end_temperature = 2 * o.start_temperature; });
  bad([](LayoutOptions& o) { o.start_temperature = 0; });
  bad([&](LayoutOptions& o) { o.gap = nan; });
  bad([](LayoutOptions& o) { o.repulsion_range = 0; });
  bad([](LayoutOptions& o) { o.step = -1; });
  bad([](LayoutOptions& o) { o.canvas = std::array<double, 4>{0, 0, 0, 10}; });
  bad([&](LayoutOptions& o) { o.canvas = std::array<double, 4>{0, 0, nan, 10}; });
  EXPECT_THROW(expand_layout({}, LayoutOptions{}), InputError);
  EXPECT_THROW(expand_layout({circle(nan, 0, 5)}, LayoutOptions{}), InputError);
  EXPECT_THROW(expand_layout({circle(0, 0, 0)}, LayoutOptions{}), InputError);
  EXPECT_THROW(layout_energy(e, zeros(1), LayoutOptions{}), InputError);
  EXPECT_NO_THROW(expand_layout({circle(0, 0, 5)}, LayoutOptions{}));  // one pose: nothing to do
}

}  // namespace
}  // namespace synopsis
