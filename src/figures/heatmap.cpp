#include "figures/heatmap.h"

#include <algorithm>
#include <cairo.h>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <vector>

#include "figures/colormap.h"
#include "io/figure.h"
#include "io/png.h"
#include "util/error.h"

namespace synopsis {

namespace {

using namespace figure;

constexpr int P = kHeatmapPlotSize;
constexpr int kColorbarGap = 16, kColorbarWidth = 16;

// ---- Values to colours

float percentile99(const Eigen::MatrixXf& m) {
  std::vector<float> v(m.data(), m.data() + m.size());
  const auto k = static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<size_t>(k)];
}

// The entries [begin, end) that make pixel p of P along an axis of n entries.
std::pair<int, int> source_range(int p, int n) {
  if (n >= P)
    return {static_cast<int>(static_cast<long long>(p) * n / P),
            static_cast<int>(static_cast<long long>(p + 1) * n / P)};
  const int i = static_cast<int>((2LL * p + 1) * n / (2LL * P));
  return {i, i + 1};
}

// P x P box averages (or nearest entries) of m, row-major.
std::vector<double> resample(const Eigen::MatrixXf& m) {
  const int n = static_cast<int>(m.rows());
  std::vector<double> rows(static_cast<size_t>(P) * n);  // [p * n + column]: rows collapsed first
  for (int j = 0; j < n; ++j)
    for (int p = 0; p < P; ++p) {
      const auto [b, e] = source_range(p, n);
      double sum = 0.0;
      for (int i = b; i < e; ++i) sum += m(i, j);
      rows[static_cast<size_t>(p) * n + j] = sum / (e - b);
    }
  std::vector<double> out(static_cast<size_t>(P) * P);
  for (int p = 0; p < P; ++p)
    for (int q = 0; q < P; ++q) {
      const auto [b, e] = source_range(q, n);
      double sum = 0.0;
      for (int j = b; j < e; ++j) sum += rows[static_cast<size_t>(p) * n + j];
      out[static_cast<size_t>(p) * P + q] = sum / (e - b);
    }
  return out;
}

// An RGB24 surface coloured by value(x, y) in [0, 1].
template <typename F>
Surface color_surface(int width, int height, F value) {
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  cairo_surface_flush(s.get());
  unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  for (int y = 0; y < height; ++y) {
    auto* row = reinterpret_cast<uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < width; ++x) {
      const Rgb8 c = turbo(value(x, y));
      row[x] = uint32_t{c.r} << 16 | uint32_t{c.g} << 8 | c.b;
    }
  }
  cairo_surface_mark_dirty(s.get());
  return s;
}

// ---- Text and ticks

std::string significant(double v, int digits) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, digits);
  return std::string(buffer, r.ptr);
}

int decimals_for(double step) { return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9))); }

struct Tick {
  double offset;  // pixels from the plot's first edge
  std::string label;
};

std::vector<Tick> time_ticks(int n, const HeatmapTime& time) {
  const auto pixel = [n](double sample) { return (sample + 0.5) * P / n; };
  std::vector<Tick> ticks;
  if (time.seconds_per_sample > 0.0) {
    const double span = (n - 1) * time.seconds_per_sample;
    if (span <= 0.0) return {{pixel(0), "0"}};
    const double step = nice_step(span, 6);
    for (int i = 0; i * step <= span * (1 + 1e-9); ++i)
      ticks.push_back({pixel(i * step / time.seconds_per_sample), fixed(i * step, decimals_for(step))});
    return ticks;
  }
  const long long first = time.first_frame, stride = std::max(1, time.frames_per_sample);
  const long long last = first + (n - 1) * stride;
  const auto step =
      static_cast<long long>(std::max(1.0, nice_step(std::max<double>(1, static_cast<double>(last - first)), 6)));
  for (long long f = (first + step - 1) / step * step; f <= last; f += step)
    ticks.push_back({pixel(static_cast<double>(f - first) / static_cast<double>(stride)), std::to_string(f)});
  return ticks;
}

std::string time_caption(const HeatmapTime& time) {
  return time.seconds_per_sample > 0.0 ? "time (s) from frame " + std::to_string(time.first_frame) : "frame";
}

// ---- One panel

void draw_panel(cairo_t* cr, double x0, double y0, const HeatmapPanel& panel, const HeatmapTime& time) {
  const Eigen::MatrixXf& m = panel.matrix;
  SYNOPSIS_CHECK(m.rows() > 0 && m.rows() == m.cols());
  SYNOPSIS_CHECK(m.allFinite());
  const int n = static_cast<int>(m.rows());
  const float p99 = percentile99(m);
  const double scale = p99 > 0.0f ? p99 : 1.0;
  const double left = x0 + kHeatmapPlotLeft, top = y0 + kHeatmapPlotTop, bottom = top + P;

  const std::vector<double> cells = resample(m);
  const Surface plot = color_surface(P, P, [&](int x, int y) { return cells[static_cast<size_t>(y) * P + x] / scale; });
  cairo_set_source_surface(cr, plot.get(), left, top);
  cairo_rectangle(cr, left, top, P, P);
  cairo_fill(cr);

  const double bar = left + P + kColorbarGap;
  const Surface gradient = color_surface(kColorbarWidth, P, [](int, int y) { return (P - 0.5 - y) / P; });
  cairo_set_source_surface(cr, gradient.get(), bar, top);
  cairo_rectangle(cr, bar, top, kColorbarWidth, P);
  cairo_fill(cr);

  cairo_set_source_rgb(cr, kInk, kInk, kInk);
  cairo_set_line_width(cr, 1.0);
  frame(cr, left, top, P, P);
  frame(cr, bar, top, kColorbarWidth, P);

  set_font(cr, 15, true);
  text(cr, panel.title, left + P / 2.0, y0 + kHeatmapPlotTop / 2.0, 0.5, 0.5);

  set_font(cr, 11);
  for (const Tick& t : time_ticks(n, time)) {
    line(cr, left + t.offset, bottom + 1, left + t.offset, bottom + 5);
    text(cr, t.label, left + t.offset, bottom + 9, 0.5, 0.0);
    line(cr, left - 6, top + t.offset, left - 2, top + t.offset);
    text(cr, t.label, left - 9, top + t.offset, 1.0, 0.5);
  }
  text(cr, time_caption(time), left + P / 2.0, bottom + 30, 0.5, 0.0);
  vertical_text(cr, time_caption(time), x0 + 14, top + P / 2.0);

  // Colorbar ticks: round values below p99, then p99 itself at the top ("at least": it saturates).
  const double step = nice_step(scale, 5);
  const double bar_right = bar + kColorbarWidth;
  for (int i = 0; i * step < scale; ++i) {
    const double y = bottom - i * step / scale * P;
    if (y < top + 16) break;
    line(cr, bar_right + 1, y, bar_right + 4, y);
    text(cr, fixed(i * step, decimals_for(step)), bar_right + 7, y, 0.0, 0.5);
  }
  line(cr, bar_right + 1, top, bar_right + 4, top);
  text(cr, "\u2265 " + significant(scale, 3), bar_right + 7, top, 0.0, 0.5);
  vertical_text(cr, "dissimilarity, scale 0 to 99th percentile", bar_right + 60, top + P / 2.0);
}

}  // namespace

void write_heatmap_png(const std::filesystem::path& path, const HeatmapPanel& panel, const HeatmapTime& time) {
  const Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, kHeatmapWidth, kHeatmapHeight));
  const Context cr = white_canvas(surface.get());
  draw_panel(cr.get(), 0, 0, panel, time);
  write_png(path, surface.get());
}

void write_heatmap_grid_png(const std::filesystem::path& path, std::span<const HeatmapPanel> panels,
                            const HeatmapTime& time, const std::string& title) {
  SYNOPSIS_CHECK(!panels.empty());
  const int rows = static_cast<int>((panels.size() + 1) / 2);
  const int columns = panels.size() > 1 ? 2 : 1;
  const Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, columns * kHeatmapWidth,
                                                   kHeatmapGridTitleHeight + rows * kHeatmapHeight));
  const Context cr = white_canvas(surface.get());
  cairo_set_source_rgb(cr.get(), kInk, kInk, kInk);
  set_font(cr.get(), 18, true);
  text(cr.get(), title, columns * kHeatmapWidth / 2.0, kHeatmapGridTitleHeight / 2.0 + 4, 0.5, 0.5);
  for (size_t i = 0; i < panels.size(); ++i)
    draw_panel(cr.get(), static_cast<double>(i % 2) * kHeatmapWidth,
               kHeatmapGridTitleHeight + static_cast<double>(i / 2) * kHeatmapHeight, panels[i], time);
  write_png(path, surface.get());
}

}  // namespace synopsis
