#include "figures/selection_plot.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "figures/figure_png.h"
#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

using Png = testing::FigurePng;
using testing::read_figure_png;
using testing::slurp;

bool near(Rgb8 a, Rgb8 b, int tolerance = 1) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

// The translucent bar colour over white.
Rgb8 key_moment_on_white() {
  const auto blend = [](uint8_t c) { return static_cast<uint8_t>(std::lround(255 - kKeyMomentOpacity * (255 - c))); };
  return {blend(kKeyMomentColour.r), blend(kKeyMomentColour.g), blend(kKeyMomentColour.b)};
}

// The layout formulas of selection_plot.h.
double row_x(int n, double sample) { return kSelectionRowPlotLeft + sample / (n - 1) * kSelectionRowPlotWidth; }
double row_y(int row, double r, double r_max) {
  return kSelectionPlotHeaderHeight + row * kSelectionRowHeight + kSelectionRowPlotTop +
         (1.0 - r / (kSelectionRowHeadroom * r_max)) * kSelectionRowPlotHeight;
}

// 101 samples of a bump peaking at sample 50 (r = 2), with a smaller one at 20.
SelectionPlotRow bump_row(double scale) {
  SelectionPlotRow row{"RMDS", 9, 0.031, {}, {50, 20}};
  for (int i = 0; i < 101; ++i)
    row.r.push_back(
        scale * (0.2 + 1.8 * std::exp(-std::pow((i - 50) / 6.0, 2)) + 0.8 * std::exp(-std::pow((i - 20) / 4.0, 2))));
  return row;
}

SelectionPlot one_row_plot() {
  SelectionPlot plot;
  plot.title = "bump";
  plot.time = {1.0 / 30, 7, 4};
  plot.rows.push_back(bump_row(1.0));
  return plot;
}

// Counts the pixels of column x inside row `row`'s plot area (frame excluded) that are `colour`.
int column_count(const Png& png, int row, double x, Rgb8 colour) {
  const int top = kSelectionPlotHeaderHeight + row * kSelectionRowHeight + kSelectionRowPlotTop;
  int count = 0;
  for (int y = top + 1; y < top + kSelectionRowPlotHeight - 1; ++y) count += near(png.at(x, y), colour, 2);
  return count;
}

TEST(SelectionPlot, SizeAndDescription) {
  const fs::path path = testing::scratch_dir("selection_plot_size") / "plot.png";
  write_selection_plot_png(path, one_row_plot());
  const Png png = read_figure_png(path);
  EXPECT_EQ(png.width, kSelectionPlotWidth);
  EXPECT_EQ(png.height, kSelectionPlotHeaderHeight + kSelectionRowHeight + kSelectionTimeCaptionHeight);
  EXPECT_EQ(png.description, "bump");
}

TEST(SelectionPlot, PicksAreRedDotsOnTheCurveWithTheirRank) {
  SelectionPlot plot = one_row_plot();
  plot.rows.push_back(bump_row(10.0));  // its own scale: the dots land at the same heights
  plot.rows[1].picks = {20};
  const fs::path path = testing::scratch_dir("selection_plot_picks") / "plot.png";
  write_selection_plot_png(path, plot);
  const Png png = read_figure_png(path);
  ASSERT_EQ(png.height, kSelectionPlotHeaderHeight + 2 * kSelectionRowHeight + kSelectionTimeCaptionHeight);
  const double r_max = plot.rows[0].r[50];
  for (int row = 0; row < 2; ++row)
    for (int p : plot.rows[row].picks) {
      const double x = row_x(101, p), y = row_y(row, plot.rows[row].r[p], r_max * (row + 1 == 2 ? 10 : 1));
      EXPECT_TRUE(near(png.at(x, y), kPickColour)) << "row " << row << " pick " << p;
      // Its rank: near-black ink within 22 pixels (nothing else there is dark: the r line is blue).
      int ink = 0;
      for (int dy = -22; dy <= 22; ++dy)
        for (int dx = -22; dx <= 22; ++dx) {
          const Rgb8 c = png.at(x + dx, y + dy);
          ink += c.r < 90 && c.g < 90 && c.b < 90;
        }
      EXPECT_GT(ink, 8) << "row " << row << " pick " << p;
    }
  // No red where nothing was picked: row 1 did not pick its peak at 50.
  EXPECT_FALSE(near(png.at(row_x(101, 50), row_y(1, plot.rows[1].r[50], 10 * r_max)), kPickColour, 40));
}

TEST(SelectionPlot, KeyMomentsAreCyanBarsInEveryRow) {
  SelectionPlot plot = one_row_plot();
  plot.rows.push_back(bump_row(3.0));
  plot.key_moments = {{30.0, 2.0}, {80.0, 0.0}};  // a zero tolerance still shows
  const fs::path path = testing::scratch_dir("selection_plot_moments") / "plot.png";
  write_selection_plot_png(path, plot);
  const Png png = read_figure_png(path);
  const Rgb8 cyan = key_moment_on_white();
  for (int row = 0; row < 2; ++row) {
    // Bar columns are cyan top to bottom but where the r line crosses them (a few pixels).
    EXPECT_GT(column_count(png, row, row_x(101, 30.0), cyan), kSelectionRowPlotHeight - 12) << row;
    EXPECT_GT(column_count(png, row, row_x(101, 31.5), cyan), kSelectionRowPlotHeight - 12) << row;
    EXPECT_GT(column_count(png, row, row_x(101, 80.0), cyan), kSelectionRowPlotHeight - 12) << row;
    // Just outside the tolerance, and far from any moment: no cyan.
    EXPECT_EQ(column_count(png, row, row_x(101, 32.5), cyan), 0) << row;
    EXPECT_EQ(column_count(png, row, row_x(101, 60.0), cyan), 0) << row;
  }
}

TEST(SelectionPlot, CurvePanelShowsCurvePicksAndSmoothedCurve) {
  // C: a unit circle in dimensions 1-2 with dimension 3 = 0.5 sin; C̄ = C / 2. Every range is
  // centred on 0 and the largest is 2, so one unit is kCurveViewFill * kCurveViewSize / 2 pixels.
  // (The side view, dimensions 3 and 2, sees both curves edge-on as line segments.)
  const int n = 721;
  SelectionPlot plot = one_row_plot();
  plot.rows[0].r.assign(n, 1.0);
  plot.rows[0].picks = {0};
  CurvePanel panel{"motion curve", Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 3), {0}};
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / (n - 1);
    panel.curve.row(i) << std::cos(a), std::sin(a), 0.5 * std::sin(a);
  }
  panel.smooth = panel.curve / 2;
  plot.curve = panel;
  const fs::path path = testing::scratch_dir("selection_plot_curve") / "plot.png";
  write_selection_plot_png(path, plot);
  const Png png = read_figure_png(path);
  const int py0 = kSelectionPlotHeaderHeight + kSelectionRowHeight + kSelectionTimeCaptionHeight;
  ASSERT_EQ(png.height, py0 + kCurvePanelHeight);

  const double unit = kCurveViewFill * kCurveViewSize / 2;
  const double cy = py0 + kCurveViewTop + kCurveViewSize / 2.0;
  const double front = kCurveViewLeft + kCurveViewSize / 2.0, side = front + kCurveViewStride;
  // The pick, C(0) = (1, 0, 0): right of centre in the front view, at the centre of the side view.
  EXPECT_TRUE(near(png.at(front + unit, cy), kPickColour));
  EXPECT_TRUE(near(png.at(side, cy), kPickColour));
  // C̄ at a quarter turn, (0, 0.5, 0.25), in purple (the 2.2-pixel line covers both rows).
  EXPECT_TRUE(near(png.at(front, cy - unit / 2 - 0.5), kSmoothCurveColour, 3));
  EXPECT_TRUE(near(png.at(front, cy - unit / 2 + 0.5), kSmoothCurveColour, 3));
  // C at three quarters, (0, -1): coloured by time, neither purple nor white.
  const Rgb8 c = png.at(front, cy + unit - 0.5);
  EXPECT_FALSE(near(c, kSmoothCurveColour, 40));
  EXPECT_LT(c.r + c.g + c.b, 3 * 200);
}

TEST(SelectionPlot, RerenderingGivesTheSameBytes) {
  const fs::path dir = testing::scratch_dir("selection_plot_determinism");
  SelectionPlot plot = one_row_plot();
  plot.time = {};  // frame ticks
  plot.key_moments = {{10, 1}};
  Eigen::MatrixXd curve(101, 2);
  for (int i = 0; i < 101; ++i) curve.row(i) << std::sin(0.1 * i), std::cos(0.23 * i);
  plot.curve = CurvePanel{"2-D curve", curve, curve * 0.8, {50, 20}};
  write_selection_plot_png(dir / "1.png", plot);
  write_selection_plot_png(dir / "2.png", plot);
  EXPECT_EQ(slurp(dir / "1.png"), slurp(dir / "2.png"));
  EXPECT_GT(slurp(dir / "1.png").size(), 10000u);
}

TEST(SelectionPlot, BadInputsFailChecks) {
  const fs::path path = testing::scratch_dir("selection_plot_bad") / "plot.png";
  const auto fails = [&](const auto& edit) {
    SelectionPlot plot = one_row_plot();
    plot.curve = CurvePanel{"c", Eigen::MatrixXd::Zero(101, 3), Eigen::MatrixXd::Zero(101, 3), {1}};
    edit(plot);
    EXPECT_THROW(write_selection_plot_png(path, plot), InternalError);
  };
  fails([](SelectionPlot& p) { p.rows.clear(); });
  fails([](SelectionPlot& p) { p.rows[0].r.clear(), p.rows[0].picks.clear(); });
  fails([](SelectionPlot& p) { p.rows.push_back(p.rows[0]), p.rows[1].r.pop_back(); });
  fails([](SelectionPlot& p) { p.rows[0].r[3] = -1.0; });
  fails([](SelectionPlot& p) { p.rows[0].r[3] = std::numeric_limits<double>::quiet_NaN(); });
  fails([](SelectionPlot& p) { p.rows[0].picks.push_back(101); });
  fails([](SelectionPlot& p) { p.key_moments = {{150.0, 2.0}}; });
  fails([](SelectionPlot& p) { p.key_moments = {{50.0, -1.0}}; });
  fails([](SelectionPlot& p) { p.curve->curve = Eigen::MatrixXd::Zero(100, 3); });
  fails([](SelectionPlot& p) { p.curve->curve = p.curve->smooth = Eigen::MatrixXd::Zero(101, 1); });
  fails([](SelectionPlot& p) { p.curve->smooth = Eigen::MatrixXd::Zero(101, 2); });
  fails([](SelectionPlot& p) { p.curve->picks = {-1}; });
  EXPECT_FALSE(fs::exists(path));
}

TEST(SelectionPlot, UnwritablePathIsAnInputError) {
  const fs::path dir = testing::scratch_dir("selection_plot_unwritable");
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(write_selection_plot_png(dir / "file" / "plot.png", one_row_plot()), InputError);
}

}  // namespace
}  // namespace synopsis
