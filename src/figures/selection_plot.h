// selection_plot.h — how the key poses were chosen, drawn like Figures 6 and 11 of the paper.
//
// What the figure shows, top to bottom:
//   header       the figure's title and a legend of the marks.
//   method rows  one per selection method, as in Figure 11: r_p, the distance from the motion
//                curve C to its smoothed curve C̄ (Eq. 7), as a line over time; the picked poses
//                as red dots on that line, each with its rank; and, behind the line, the
//                annotated key moments (e.g. a user study's choices, the paper's cyan "ground
//                truth") as translucent cyan bars, one per moment, as wide as its tolerance. Each
//                row has its own r scale: different embeddings measure in different units.
//   time caption the rows share one time axis: seconds since sample 0 with a caption naming the
//                file frame of sample 0, or file frames when there is no sample time (as the
//                heatmaps, heatmap.h).
//   curve panel  optional, as in Figure 6(a): the embedded curve C as a line coloured by time
//                (colorbar: start to end), C̄ in purple, and the picked points as red dots with
//                their rank, each joined to its point on C̄ by a thin grey line (the distance r_p
//                measures, as projected). Two views share one scale and their vertical axis, like
//                a front and a side elevation: dimension 1 across and 2 up, then dimension 3
//                across and 2 up (the first view only, for a 2-D curve).
//
// Output: 8-bit sRGB PNG, kSelectionPlotWidth pixels wide, with the title as its Description
// (png.h); the bytes depend only on the inputs.
//
// Errors: SYNOPSIS_CHECK (these inputs come from synopsis itself) fails for no rows; an r that is
// empty, of another length than the first row's, negative or not finite; a stress that is not
// finite; a pick outside the time line; a key moment that is not finite, has a negative
// half-width or lies wholly outside the time line; a curve panel whose curve has fewer than 2
// dimensions (a 1-D curve has no plane to draw: leave the panel out), another number of samples
// than the rows, a smoothed curve of another shape, or values that are not finite. Output
// failures throw InputError.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "figures/colormap.h"
#include "figures/heatmap.h"

namespace synopsis {

// ---- Inputs

// One selection method's result. The title reads "method · d dimensions · stress s · k poses",
// leaving out what is not given.
struct SelectionPlotRow {
  std::string method;            // e.g. "RMDS", "PCA", "original data"
  int dimensions = 0;            // of the curve it ran on; 0 = not shown
  std::optional<double> stress;  // of that embedding, when there is one
  std::vector<double> r;         // r_p per analysis sample, >= 0
  std::vector<int> picks;        // analysis samples by rank: picks[0] is rank 1
};

// The motion curve C and its smoothed curve C̄, one row per analysis sample.
struct CurvePanel {
  std::string title;       // e.g. "motion curve of RMDS · 9 dimensions"
  Eigen::MatrixXd curve;   // C: samples x dimensions, at least 2 dimensions
  Eigen::MatrixXd smooth;  // C̄: the same shape
  std::vector<int> picks;  // analysis samples by rank
};

// A moment someone marked as key, in analysis samples (fractional is fine; convert from file
// frames as (frame - first_frame) / frames_per_sample). The bar spans sample ± half_width, and is
// at least 3 pixels wide so that a tolerance of 0 still shows.
struct KeyMoment {
  double sample = 0.0;
  double half_width = 0.0;
};

// The clip's time line: the same mapping as the heatmaps.
using SelectionPlotTime = HeatmapTime;

struct SelectionPlot {
  std::string title;  // e.g. the clip's name
  SelectionPlotTime time;
  std::vector<SelectionPlotRow> rows;  // at least one, all over the same samples
  std::vector<KeyMoment> key_moments;  // drawn in every row
  std::optional<CurvePanel> curve;
};

// ---- Layout, in pixels
//
// The figure is kSelectionPlotWidth wide: the header, then row i at
// y0 = kSelectionPlotHeaderHeight + i * kSelectionRowHeight, then the time caption band, then
// the curve panel (if any).
//
// In a row, the plot area is kSelectionRowPlotWidth x kSelectionRowPlotHeight at
// (kSelectionRowPlotLeft, y0 + kSelectionRowPlotTop). Sample s of n is at
//   x = kSelectionRowPlotLeft + s / (n - 1) * kSelectionRowPlotWidth   (the middle when n = 1)
// and r at
//   y = y0 + kSelectionRowPlotTop + (1 - r / (kSelectionRowHeadroom * r_max)) * kSelectionRowPlotHeight
// with r_max the row's largest r (1 if that is 0): the room above the highest pick holds its rank.
//
// In the curve panel, starting at py0, view v (0: dimensions 1 across and 2 up; 1: 3 across and
// 2 up) is a kCurveViewSize square at (kCurveViewLeft + v * kCurveViewStride, py0 + kCurveViewTop).
// Both views use one scale: kCurveViewFill * kCurveViewSize over the largest range, over C and C̄,
// of the dimensions shown. Each view centres the middle of its two dimensions' ranges.
inline constexpr int kSelectionPlotWidth = 1400;
inline constexpr int kSelectionPlotHeaderHeight = 84;
inline constexpr int kSelectionRowHeight = 252;
inline constexpr int kSelectionRowPlotLeft = 100;
inline constexpr int kSelectionRowPlotTop = 36;
inline constexpr int kSelectionRowPlotWidth = 1264;
inline constexpr int kSelectionRowPlotHeight = 180;
inline constexpr double kSelectionRowHeadroom = 1.15;
inline constexpr int kSelectionTimeCaptionHeight = 30;
inline constexpr int kCurvePanelHeight = 600;
inline constexpr int kCurveViewLeft = 100;
inline constexpr int kCurveViewTop = 56;
inline constexpr int kCurveViewSize = 480;
inline constexpr int kCurveViewStride = 570;
inline constexpr double kCurveViewFill = 0.9;

// The marks' colours: the key moments' bars are kKeyMomentColour at kKeyMomentOpacity over the
// white background.
inline constexpr Rgb8 kPickColour{214, 39, 40};
inline constexpr Rgb8 kSmoothCurveColour{128, 48, 160};
inline constexpr Rgb8 kKeyMomentColour{0, 190, 230};
inline constexpr double kKeyMomentOpacity = 0.35;

// ---- Output

void write_selection_plot_png(const std::filesystem::path& path, const SelectionPlot& plot);

}  // namespace synopsis
