// heatmap.h — dissimilarity matrices drawn as labelled PNGs, like Figure 4 of the paper.
//
// What a heatmap shows:
//   layout     entry (i, j) at row i (top to bottom) and column j (left to right): sample 0 is the
//              top-left corner and the diagonal runs down to the bottom-right.
//   colour     turbo (colormap.h) over [0, p99], p99 being the 99th percentile of all entries:
//              dark blue = similar, dark red = dissimilar. The few entries above p99 saturate
//              rather than squeeze everything else into the blues; the colorbar says so and gives
//              p99. Negative entries show as 0.
//   resampling the matrix fills a square of kHeatmapPlotSize pixels. A larger matrix is averaged
//              over boxes (each pixel is the mean of its block of entries, each entry in exactly
//              one block); a smaller one is repeated (nearest entry), so cells stay sharp.
//   axes       both axes are time: ticks in seconds since sample 0, with a caption naming the file
//              frame of sample 0; without a sample time, ticks in file frames.
//
// Output: 8-bit sRGB PNG with metadata Software = "synopsis <version>", written atomically
// (atomic_file.h). The bytes depend only on the inputs, so re-rendering gives the same file.
//
// Errors: a matrix that is empty, not square or not finite fails SYNOPSIS_CHECK (matrices come
// from synopsis itself, not from the user); output failures throw InputError.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <span>
#include <string>

namespace synopsis {

// One matrix and its title (e.g. the aspect's name).
struct HeatmapPanel {
  const Eigen::MatrixXf& matrix;
  std::string title;
};

// How matrix indices map to the clip's time line.
struct HeatmapTime {
  double seconds_per_sample = 0.0;  // > 0: ticks in seconds since sample 0; 0: ticks in frames
  int first_frame = 0;              // file frame of sample 0
  int frames_per_sample = 1;        // file frames between samples (frame ticks only)
};

// Layout, in pixels. A single heatmap is kHeatmapWidth x kHeatmapHeight, its matrix square at
// (kHeatmapPlotLeft, kHeatmapPlotTop). A grid sets panels two abreast, in reading order, below a
// band of kHeatmapGridTitleHeight for the figure's title.
inline constexpr int kHeatmapPlotSize = 420;
inline constexpr int kHeatmapPlotLeft = 70;
inline constexpr int kHeatmapPlotTop = 34;
inline constexpr int kHeatmapWidth = 610;
inline constexpr int kHeatmapHeight = 504;
inline constexpr int kHeatmapGridTitleHeight = 44;

void write_heatmap_png(const std::filesystem::path& path, const HeatmapPanel& panel, const HeatmapTime& time);

// The paper's Figure 4: e.g. the four aspects in a 2 x 2 grid, each with its own scale.
void write_heatmap_grid_png(const std::filesystem::path& path, std::span<const HeatmapPanel> panels,
                            const HeatmapTime& time, const std::string& title);

}  // namespace synopsis
