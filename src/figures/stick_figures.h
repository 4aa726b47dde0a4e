// stick_figures.h — key poses as 2-D stick figures on one sheet, to check them by eye.
//
// What a pose sheet shows:
//   cells   one cell per pose, in the order given, side by side (wrapped after `columns`), each
//           labelled underneath (e.g. "rank 1 · frame 715 · 5.96 s"). All cells share one scale
//           and one ground line: the lowest joint over all poses stands on it. Each pose is
//           centred across its cell (the middle of its own extent), so the cells compare shapes,
//           not where in the room the poses were.
//   strobe  optional, a full-width row below the cells: every pose superimposed at its true
//           position, like a stroboscopic photograph (the paper's Figure 1). The most important
//           pose is opaque and on top; the others fade with rank (ties: in the order given),
//           linearly down to kStrobeMinOpacity for the last. The row uses the cells' scale, or a
//           smaller one if the motion travels wider than the row.
//   bones   a line from each joint's parent to the joint, in the joint's side colour: centre
//           ink, left teal, right purple (not the renders' rank colours, orange and blue, so
//           that sides and ranks are never confused); drawn far to near (depth along right x
//           up, towards the viewer), so near limbs cross over far ones. The head joint, if
//           given, is a white disc outlined in ink (radius 6 % of the tallest pose), beyond the
//           joint along its bone. The ground line is light grey.
//   ranks   in the strobe row, each pose's rank number above its highest joint, faded as it is.
//   legend  a last line saying which colour is which side.
//   view    orthographic: a point p lands at screen x = p · view.right and screen y = p · view.up
//           (y up). The caller picks the axes, e.g. y = up and x along the principal motion
//           axis, so that the camera looks perpendicular to it (paper section 6).
//
// Layout, in pixels: the sheet is columns x kPoseCellWidth wide (wider if the title or the legend needs it,
// the cells then centred), a title band of kPoseSheetTitleHeight, then rows of cells, each
// kPoseCellHeight for the figure plus kPoseLabelHeight for its label, then the strobe row (as
// tall as a row of cells, its ground line at the same height within it), then the legend line
// (kPoseLabelHeight). With the pose's
// x-middle m, the lowest joint height g over all poses and the scale s:
//   pixel x = cell left + kPoseCellWidth / 2 + (x - m) s
//   pixel y = cell top + kPoseCellHeight - kPoseCellMargin - (y - g) s
// s makes the widest pose and the tallest (above g; with a head, 1.7 disc radii taller) fit inside
// kPoseCellMargin of the cell. The
// strobe row maps the same way with m the middle of all poses together, centred on the sheet.
//
// Output: 8-bit sRGB PNG with the title as its Description (png.h); the bytes depend only on the
// inputs.
//
// Errors: SYNOPSIS_CHECK (these inputs come from synopsis itself) fails for no poses; a skeleton
// with no joints, or whose parents do not precede their joints or whose sides are not 0, 1 or 2, one per joint, or
// whose head is not -1 or a joint with a parent; a
// pose with another number of joints or a position that is not finite; a rank below 1; view axes
// that are not orthogonal unit vectors; columns < 0. Output failures throw InputError.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace synopsis {

// ---- Inputs

struct StickSkeleton {
  std::vector<int> parents;  // per joint: -1 for a root, else a joint before it
  std::vector<int> sides;    // per joint: 0 centre, 1 left, 2 right; empty = all centre
  int head = -1;             // the joint drawn as a head, or -1
};

struct StickPose {
  std::vector<Eigen::Vector3d> joints;  // world positions, one per skeleton joint
  std::string label;
  int rank = 1;  // 1 = most important; sets the strobe's opacity and drawing order
};

// Unit, orthogonal screen axes in world space.
struct StickView {
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
};

struct PoseSheet {
  std::string title;
  StickSkeleton skeleton;
  std::vector<StickPose> poses;  // at least one
  StickView view;
  int columns = 0;  // cells per row; 0 = all in one row
  bool strobe = false;
};

// ---- Layout and style

inline constexpr int kPoseCellWidth = 220;
inline constexpr int kPoseCellHeight = 300;
inline constexpr int kPoseCellMargin = 20;
inline constexpr int kPoseLabelHeight = 30;
inline constexpr int kPoseSheetTitleHeight = 44;
inline constexpr double kPoseBoneWidth = 3.0;
inline constexpr double kStrobeMinOpacity = 0.25;

// ---- Output

void write_pose_sheet_png(const std::filesystem::path& path, const PoseSheet& sheet);

}  // namespace synopsis
