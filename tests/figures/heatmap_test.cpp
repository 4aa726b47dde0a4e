#include "figures/heatmap.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "figures/colormap.h"
#include "figures/figure_png.h"
#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

using Png = testing::FigurePng;
using testing::read_figure_png;
using testing::slurp;

// 42 samples, 10 pixels each: background 1, zero diagonal, one hot block (rows 30-39, columns 2-11
// and its mirror) of 5 — 11% of entries, so the 99th percentile is 5 and the block is full scale.
Eigen::MatrixXf hot_block_matrix() {
  Eigen::MatrixXf m = Eigen::MatrixXf::Ones(42, 42);
  m.diagonal().setZero();
  m.block(30, 2, 10, 10).setConstant(5);
  m.block(2, 30, 10, 10).setConstant(5);
  return m;
}

// The pixel at the centre of sample (row, column) when each sample is `cell` pixels wide.
Rgb8 sample_pixel(const Png& png, int x0, int y0, int row, int column, int cell) {
  return png.at(x0 + kHeatmapPlotLeft + column * cell + cell / 2, y0 + kHeatmapPlotTop + row * cell + cell / 2);
}

TEST(Heatmap, HotBlockIsHotAndDiagonalIsCold) {
  const fs::path path = testing::scratch_dir("heatmap_hot") / "positions.png";
  const Eigen::MatrixXf m = hot_block_matrix();
  write_heatmap_png(path, {m, "positions"}, {1.0 / 30, 1, 4});
  const Png png = read_figure_png(path);
  ASSERT_EQ(png.width, kHeatmapWidth);
  ASSERT_EQ(png.height, kHeatmapHeight);
  ASSERT_EQ(png.channels, 3);
  EXPECT_EQ(png.software, "synopsis " SYNOPSIS_VERSION);
  for (int i = 0; i < 42; ++i) EXPECT_EQ(sample_pixel(png, 0, 0, i, i, 10), turbo(0.0)) << i;
  EXPECT_EQ(sample_pixel(png, 0, 0, 35, 5, 10), turbo(1.0));
  EXPECT_EQ(sample_pixel(png, 0, 0, 5, 35, 10), turbo(1.0));
  EXPECT_EQ(sample_pixel(png, 0, 0, 20, 0, 10), turbo(0.2));
  // Nearest upsampling keeps cell edges sharp: the last pixel of a hot cell is still hot.
  EXPECT_EQ(png.at(kHeatmapPlotLeft + 11 * 10 + 9, kHeatmapPlotTop + 30 * 10), turbo(1.0));
  EXPECT_EQ(png.at(kHeatmapPlotLeft + 12 * 10, kHeatmapPlotTop + 30 * 10), turbo(0.2));
}

TEST(Heatmap, LargeMatricesAreBoxAveraged) {
  // A one-sample checkerboard at twice the plot size: every 2 x 2 box averages to exactly 0.5,
  // where picking single entries would give 0 or 1.
  const int n = 2 * kHeatmapPlotSize;
  Eigen::MatrixXf m(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m(i, j) = static_cast<float>((i + j) % 2);
  const fs::path path = testing::scratch_dir("heatmap_box") / "checker.png";
  write_heatmap_png(path, {m, "checker"}, {});
  const Png png = read_figure_png(path);
  int wrong = 0;
  for (int y = 0; y < kHeatmapPlotSize; ++y)
    for (int x = 0; x < kHeatmapPlotSize; ++x) wrong += png.at(kHeatmapPlotLeft + x, kHeatmapPlotTop + y) != turbo(0.5);
  EXPECT_EQ(wrong, 0);
}

TEST(Heatmap, GridPlacesFourPanelsInReadingOrder) {
  const Eigen::MatrixXf hot = hot_block_matrix();
  const Eigen::MatrixXf flat = Eigen::MatrixXf::Ones(42, 42);
  const std::array<HeatmapPanel, 4> panels{
      {{hot, "positions"}, {flat, "angles"}, {flat, "velocities"}, {hot, "angular speeds"}}};
  const fs::path path = testing::scratch_dir("heatmap_grid") / "grid.png";
  write_heatmap_grid_png(path, panels, {1.0 / 30, 1, 4}, "walk");
  const Png png = read_figure_png(path);
  ASSERT_EQ(png.width, 2 * kHeatmapWidth);
  ASSERT_EQ(png.height, kHeatmapGridTitleHeight + 2 * kHeatmapHeight);
  const int top = kHeatmapGridTitleHeight;
  EXPECT_EQ(sample_pixel(png, 0, top, 35, 5, 10), turbo(1.0));
  EXPECT_EQ(sample_pixel(png, kHeatmapWidth, top, 35, 5, 10), turbo(1.0));  // constant: its own p99 is 1
  EXPECT_EQ(sample_pixel(png, 0, top + kHeatmapHeight, 0, 0, 10), turbo(1.0));
  EXPECT_EQ(sample_pixel(png, kHeatmapWidth, top + kHeatmapHeight, 0, 0, 10), turbo(0.0));
  EXPECT_EQ(sample_pixel(png, kHeatmapWidth, top + kHeatmapHeight, 35, 5, 10), turbo(1.0));
}

TEST(Heatmap, RerenderingGivesTheSameBytes) {
  const fs::path dir = testing::scratch_dir("heatmap_determinism");
  Eigen::MatrixXf m(300, 300);
  for (int j = 0; j < 300; ++j)
    for (int i = 0; i < 300; ++i) m(i, j) = static_cast<float>(std::abs(std::sin(0.05 * i) - std::cos(0.03 * j)));
  const std::array<HeatmapPanel, 2> panels{{{m, "a"}, {m, "b"}}};
  write_heatmap_png(dir / "1.png", panels[0], {1.0 / 120, 1, 1});
  write_heatmap_png(dir / "2.png", panels[0], {1.0 / 120, 1, 1});
  write_heatmap_grid_png(dir / "g1.png", panels, {}, "clip");
  write_heatmap_grid_png(dir / "g2.png", panels, {}, "clip");
  EXPECT_EQ(slurp(dir / "1.png"), slurp(dir / "2.png"));
  EXPECT_EQ(slurp(dir / "g1.png"), slurp(dir / "g2.png"));
  EXPECT_GT(slurp(dir / "1.png").size(), 1000u);
}

TEST(Heatmap, RejectsMatricesThatAreNotSquareOrFinite) {
  const fs::path path = testing::scratch_dir("heatmap_bad") / "bad.png";
  const Eigen::MatrixXf wide = Eigen::MatrixXf::Zero(3, 4);
  EXPECT_THROW(write_heatmap_png(path, {wide, "wide"}, {}), InternalError);
  Eigen::MatrixXf nan = Eigen::MatrixXf::Zero(3, 3);
  nan(1, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(write_heatmap_png(path, {nan, "nan"}, {}), InternalError);
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace synopsis
