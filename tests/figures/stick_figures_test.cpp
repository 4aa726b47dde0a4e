#include "figures/stick_figures.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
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

bool is(Rgb8 c, int r, int g, int b, int tolerance = 2) {
  return std::abs(c.r - r) <= tolerance && std::abs(c.g - g) <= tolerance && std::abs(c.b - b) <= tolerance;
}
bool white(Rgb8 c) { return is(c, 255, 255, 255, 0); }
constexpr int kInk = 31;  // 0.12 of 255

// The layout of stick_figures.h for a sheet of one row: cell c's centre column and ground row.
constexpr int kGroundY = kPoseSheetTitleHeight + kPoseCellHeight - kPoseCellMargin;
constexpr int kFigureHeight = kPoseCellHeight - 2 * kPoseCellMargin;  // pixels of the tallest pose
int centre_x(int cell) { return cell * kPoseCellWidth + kPoseCellWidth / 2; }

// A single vertical bone, from (x, 0, 0) up to (x, height, 0).
StickPose upright(double x, double height, int rank = 1) {
  return {{{x, 0, 0}, {x, height, 0}}, "rank " + std::to_string(rank), rank};
}

PoseSheet two_joint_sheet() {
  PoseSheet sheet;
  sheet.title = "two";
  sheet.skeleton.parents = {-1, 0};
  sheet.poses = {upright(0.0, 1.0)};
  return sheet;
}

TEST(StickFigures, TwoJointPoseIsADarkSegmentOnWhite) {
  const fs::path path = testing::scratch_dir("sticks_segment") / "sheet.png";
  write_pose_sheet_png(path, two_joint_sheet());
  const Png png = read_figure_png(path);
  ASSERT_EQ(png.width, kPoseCellWidth);
  ASSERT_EQ(png.height, kPoseSheetTitleHeight + kPoseCellHeight + kPoseLabelHeight + kPoseLabelHeight)
      << "a row of cells and the legend";
  EXPECT_EQ(png.description, "two");
  // The bone, kPoseBoneWidth = 3 pixels wide, from the ground line up to the tallest height:
  // the two columns either side of the centre are ink along its whole length.
  const int x = centre_x(0), top = kGroundY - kFigureHeight;
  for (int y = top + 2; y < kGroundY - 1; ++y) {
    EXPECT_TRUE(is(png.at(x - 1, y), kInk, kInk, kInk)) << y;
    EXPECT_TRUE(is(png.at(x, y), kInk, kInk, kInk)) << y;
    EXPECT_TRUE(white(png.at(x - 40, y))) << y;
    EXPECT_TRUE(white(png.at(x + 40, y))) << y;
  }
  EXPECT_TRUE(white(png.at(x, top - 4)));  // past the round cap
  // The ground line: light grey either side of the figure.
  EXPECT_TRUE(is(png.at(x - 60, kGroundY), 191, 191, 191));
}

TEST(StickFigures, SidesHaveTheirColours) {
  PoseSheet sheet = two_joint_sheet();
  sheet.skeleton = {{-1, 0, 0}, {0, 1, 2}};
  // A "V": the left arm up-left, the right arm up-right; 1 wide and 1 tall, so the width limits.
  sheet.poses = {{{{0, 0, 0}, {-0.5, 1, 0}, {0.5, 1, 0}}, "v", 1}};
  const fs::path path = testing::scratch_dir("sticks_sides") / "sheet.png";
  write_pose_sheet_png(path, sheet);
  const Png png = read_figure_png(path);
  const double scale = kPoseCellWidth - 2.0 * kPoseCellMargin;  // pixels per unit
  const int x = centre_x(0), dx = static_cast<int>(scale / 4), y = kGroundY - static_cast<int>(scale / 2);
  EXPECT_TRUE(is(png.at(x - dx, y), 27, 158, 119));   // midpoint of the left bone: teal
  EXPECT_TRUE(is(png.at(x + dx, y), 117, 112, 179));  // of the right bone: purple
  EXPECT_TRUE(white(png.at(x, y)));
}

TEST(StickFigures, TheHeadIsADiscBeyondItsJointAndTheLegendSaysSo) {
  PoseSheet sheet = two_joint_sheet();
  sheet.skeleton = {{-1, 0}, {0, 0}, 1};
  const fs::path path = testing::scratch_dir("sticks_head") / "sheet.png";
  write_pose_sheet_png(path, sheet);
  const Png png = read_figure_png(path);
  // With a head the figure shrinks to leave the disc room: 1.7 radii of 6 % of its height.
  const double height = kFigureHeight / (1.0 + 1.7 * 0.06), r = 0.06 * height;
  const int x = kPoseCellWidth / 2 + (png.width - kPoseCellWidth) / 2;  // the legend widens the sheet
  const double top = kGroundY - height, centre_y = top - 0.7 * r;
  const auto dark = [&](double px, double py) {
    return png.at(static_cast<int>(std::floor(px)), static_cast<int>(std::floor(py))).r < 128;
  };
  EXPECT_TRUE(white(png.at(x, static_cast<int>(centre_y)))) << "filled white";
  EXPECT_TRUE(dark(x + 0.5, centre_y - r)) << "outlined in ink";
  EXPECT_TRUE(dark(x + r, centre_y));
  EXPECT_FALSE(dark(x + 0.5, centre_y - r - 4.0)) << "nothing beyond the outline";
  EXPECT_GT(centre_y - r, kPoseSheetTitleHeight) << "the disc stays in its cell";
  int ink = 0;  // the legend: a line of text in the last band
  for (int y = png.height - kPoseLabelHeight; y < png.height; ++y)
    for (int x2 = 0; x2 < png.width; ++x2) ink += png.at(x2, y).r < 128;
  EXPECT_GT(ink, 100);
}

TEST(StickFigures, CellsShareOneScaleAndGroundLine) {
  PoseSheet sheet = two_joint_sheet();
  sheet.poses = {upright(5.0, 2.0), upright(-3.0, 1.0)};  // world x does not matter in a cell
  const fs::path path = testing::scratch_dir("sticks_scale") / "sheet.png";
  write_pose_sheet_png(path, sheet);
  const Png png = read_figure_png(path);
  ASSERT_EQ(png.width, 2 * kPoseCellWidth);
  const int half = kGroundY - kFigureHeight / 2;  // the short pose is half as tall
  EXPECT_TRUE(is(png.at(centre_x(0), kGroundY - kFigureHeight + 3), kInk, kInk, kInk));
  EXPECT_TRUE(is(png.at(centre_x(1), half + 3), kInk, kInk, kInk));
  EXPECT_TRUE(white(png.at(centre_x(1), half - 6)));
  EXPECT_TRUE(is(png.at(centre_x(1), kGroundY - 3), kInk, kInk, kInk));
}

TEST(StickFigures, StrobeShowsTruePositionsFadingWithRank) {
  PoseSheet sheet = two_joint_sheet();
  sheet.poses = {upright(1.0, 1.0, 2), upright(0.0, 1.0, 1)};
  sheet.strobe = true;
  const fs::path path = testing::scratch_dir("sticks_strobe") / "sheet.png";
  write_pose_sheet_png(path, sheet);
  const Png png = read_figure_png(path);
  const int row = kPoseCellHeight + kPoseLabelHeight;
  ASSERT_EQ(png.height, kPoseSheetTitleHeight + 2 * row + kPoseLabelHeight);
  // The poses are 1 unit apart: at the cells' scale (the strobe row is wide enough), centred.
  const int y = kGroundY + row - kFigureHeight / 2;
  const int x_rank1 = kPoseCellWidth - kFigureHeight / 2, x_rank2 = kPoseCellWidth + kFigureHeight / 2;
  EXPECT_TRUE(is(png.at(x_rank1, y), kInk, kInk, kInk));
  const int faded = static_cast<int>(std::lround(255 - kStrobeMinOpacity * (255 - kInk)));
  EXPECT_TRUE(is(png.at(x_rank2, y), faded, faded, faded));
  EXPECT_TRUE(white(png.at(kPoseCellWidth, y)));
}

TEST(StickFigures, RerenderingGivesTheSameBytes) {
  const fs::path dir = testing::scratch_dir("sticks_determinism");
  PoseSheet sheet = two_joint_sheet();
  sheet.skeleton = {{-1, 0, 1, 0}, {0, 1, 1, 2}};
  sheet.poses.clear();
  for (int k = 0; k < 5; ++k)
    sheet.poses.push_back({{{0.3 * k, 1, 0}, {0.3 * k + 0.2, 0.5, 0.1}, {0.3 * k, 0, 0.2}, {0.3 * k - 0.3, 1.5, 0}},
                           "p" + std::to_string(k),
                           5 - k});
  sheet.columns = 3;
  sheet.strobe = true;
  sheet.view = {Eigen::Vector3d(0.6, 0, 0.8), Eigen::Vector3d::UnitY()};
  write_pose_sheet_png(dir / "1.png", sheet);
  write_pose_sheet_png(dir / "2.png", sheet);
  EXPECT_EQ(slurp(dir / "1.png"), slurp(dir / "2.png"));
  EXPECT_EQ(read_figure_png(dir / "1.png").width, 3 * kPoseCellWidth);
}

TEST(StickFigures, BadInputsFailChecks) {
  const fs::path path = testing::scratch_dir("sticks_bad") / "sheet.png";
  const auto fails = [&](const auto& edit) {
    PoseSheet sheet = two_joint_sheet();
    edit(sheet);
    EXPECT_THROW(write_pose_sheet_png(path, sheet), InternalError);
  };
  fails([](PoseSheet& s) { s.poses.clear(); });
  fails([](PoseSheet& s) { s.poses[0].joints.pop_back(); });
  fails([](PoseSheet& s) { s.skeleton.parents.clear(), s.poses[0].joints.clear(); });
  fails([](PoseSheet& s) { s.skeleton.parents = {1, -1}; });
  fails([](PoseSheet& s) { s.skeleton.sides = {0}; });
  fails([](PoseSheet& s) { s.skeleton.sides = {0, 3}; });
  fails([](PoseSheet& s) { s.poses[0].rank = 0; });
  fails([](PoseSheet& s) { s.poses[0].joints[1].x() = std::numeric_limits<double>::infinity(); });
  fails([](PoseSheet& s) { s.view.right = Eigen::Vector3d(2, 0, 0); });
  fails([](PoseSheet& s) { s.view.up = Eigen::Vector3d(1, 0, 0); });
  fails([](PoseSheet& s) { s.columns = -1; });
  EXPECT_FALSE(fs::exists(path));
}

TEST(StickFigures, UnwritablePathIsAnInputError) {
  const fs::path dir = testing::scratch_dir("sticks_unwritable");
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(write_pose_sheet_png(dir / "file" / "sheet.png", two_joint_sheet()), InputError);
}

}  // namespace
}  // namespace synopsis
