#include "figures/selection_plot.h"

#include <algorithm>
#include <array>
#include <cairo.h>
#include <charconv>
#include <cmath>
#include <memory>
#include <numbers>

#include "io/figure.h"
#include "io/png.h"
#include "util/error.h"

namespace synopsis {

namespace {

using namespace figure;

constexpr Rgb8 kRColour{31, 84, 160};
constexpr double kGrid = 0.9;
constexpr double kPickRadius = 4.5;

void set_colour(cairo_t* cr, Rgb8 c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, alpha);
}
void set_ink(cairo_t* cr) { cairo_set_source_rgb(cr, kInk, kInk, kInk); }

// C's colour at time t in [0, 1]: blue, teal, ochre. It avoids the red of the picks and the
// purple of C̄, and every stop stays dark enough to read on white.
Rgb8 time_colour(double t) {
  constexpr std::array<std::array<double, 3>, 3> stops{{{33, 78, 168}, {22, 150, 130}, {214, 160, 20}}};
  const double u = std::clamp(t, 0.0, 1.0) * 2.0;
  const int i = std::min(1, static_cast<int>(u));
  const double f = u - i;
  const auto mix = [&](int c) {
    return static_cast<uint8_t>(std::lround(stops[i][c] + f * (stops[i + 1][c] - stops[i][c])));
  };
  return {mix(0), mix(1), mix(2)};
}

// ---- Lines

// ---- Text

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// The ink box of s drawn with its point (ax, ay) at (x, y): (0, 0) top-left, (0.5, 0.5) centre.
Box text_box(cairo_t* cr, const std::string& s, double x, double y, double ax, double ay) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  const double left = std::round(x - ax * e.width), top = std::round(y - ay * e.height);
  return {left, top, left + e.width, top + e.height};
}

// Ink text with a white halo, so that it stays readable over lines and bars.
void halo_text(cairo_t* cr, const std::string& s, const Box& at) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, at.x0 - e.x_bearing, at.y0 - e.y_bearing);
  cairo_text_path(cr, s.c_str());
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 3.0);
  cairo_stroke_preserve(cr);
  set_ink(cr);
  cairo_fill(cr);
}

// before + "C̄" + after, left-middle at (x, y). The toy text API cannot place a combining
// macron over the C, so the bar is drawn.
void text_with_c_bar(cairo_t* cr, const std::string& before, const std::string& after, double x, double y) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, (before + "C" + after).c_str(), &e);
  cairo_move_to(cr, std::round(x - e.x_bearing), std::round(y - e.y_bearing - 0.5 * e.height));
  cairo_show_text(cr, before.c_str());
  double cx, baseline;
  cairo_get_current_point(cr, &cx, &baseline);
  cairo_text_extents_t c;
  cairo_text_extents(cr, "C", &c);
  cairo_show_text(cr, "C");
  cairo_show_text(cr, after.c_str());
  cairo_set_line_width(cr, 1.0);
  line(cr, cx + c.x_bearing, baseline + c.y_bearing - 2, cx + c.x_bearing + c.width, baseline + c.y_bearing - 2);
}

// ---- Marks

void dot(cairo_t* cr, double x, double y) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, kPickRadius, 0, 2 * std::numbers::pi);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 3.0);
  cairo_stroke_preserve(cr);
  set_colour(cr, kPickColour);
  cairo_fill(cr);
}

// Red dots at `points` (by rank), then each rank beside its dot: the first of a few places
// around it that stays inside `area` and clear of every dot and earlier label.
void draw_picks(cairo_t* cr, const std::vector<Eigen::Vector2d>& points, const Box& area) {
  std::vector<Box> taken;
  for (const Eigen::Vector2d& p : points) {
    dot(cr, p.x(), p.y());
    taken.push_back({p.x() - kPickRadius, p.y() - kPickRadius, p.x() + kPickRadius, p.y() + kPickRadius});
  }
  set_font(cr, 12, true);
  constexpr double g = kPickRadius + 4;  // gap from the dot's centre
  constexpr std::array<std::array<double, 4>, 6> places{
      {{0, -g, 0.5, 1}, {g, -g + 2, 0, 1}, {-g, -g + 2, 1, 1}, {g, 0, 0, 0.5}, {-g, 0, 1, 0.5}, {0, g, 0.5, 0}}};
  for (size_t k = 0; k < points.size(); ++k) {
    const std::string label = std::to_string(k + 1);
    Box chosen =
        text_box(cr, label, points[k].x() + places[0][0], points[k].y() + places[0][1], places[0][2], places[0][3]);
    for (const auto& [dx, dy, ax, ay] : places) {
      const Box b = text_box(cr, label, points[k].x() + dx, points[k].y() + dy, ax, ay);
      const bool inside = b.x0 >= area.x0 && b.x1 <= area.x1 && b.y0 >= area.y0 && b.y1 <= area.y1;
      if (inside && std::none_of(taken.begin(), taken.end(), [&](const Box& t) { return t.overlaps(b); })) {
        chosen = b;
        break;
      }
    }
    taken.push_back(chosen);
    halo_text(cr, label, chosen);
  }
}

// ---- Ticks

int decimals_for(double step) { return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9))); }

struct Tick {
  double value;
  std::string label;
};

// Round values in [lo, hi], about `count` steps apart, no step below min_step.
std::vector<Tick> ticks_between(double lo, double hi, int count, double min_step = 0.0) {
  if (!(hi > lo)) return {{lo, fixed(lo, 2)}};
  const double step = std::max(min_step, nice_step(hi - lo, count));
  std::vector<Tick> ticks;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * (hi - lo); ++k) {
    const double v = k * step + 0.0;  // + 0.0 turns the -0 of ceil(-0.3) into 0, labelled "0"
    ticks.push_back({v, fixed(v, decimals_for(step))});
  }
  return ticks;
}

// Time ticks for n samples, at fractional sample positions.
std::vector<Tick> sample_ticks(int n, const SelectionPlotTime& time) {
  std::vector<Tick> ticks;
  if (time.seconds_per_sample > 0.0) {
    for (Tick t : ticks_between(0.0, (n - 1) * time.seconds_per_sample, 10)) {
      t.value /= time.seconds_per_sample;
      ticks.push_back(t);
    }
    return ticks;
  }
  const double stride = std::max(1, time.frames_per_sample);
  for (Tick t : ticks_between(time.first_frame, time.first_frame + (n - 1) * stride, 10, 1.0)) {
    t.value = (t.value - time.first_frame) / stride;
    ticks.push_back(t);
  }
  return ticks;
}

std::string time_caption(const SelectionPlotTime& time) {
  return time.seconds_per_sample > 0.0 ? "time (s) from frame " + std::to_string(time.first_frame) : "frame";
}

// ---- Method rows

std::string row_title(const SelectionPlotRow& row) {
  std::string s = row.method;
  if (row.dimensions > 0)
    s += " \u00b7 " + std::to_string(row.dimensions) + (row.dimensions == 1 ? " dimension" : " dimensions");
  if (row.stress) s += " \u00b7 stress " + fixed(*row.stress, 3);
  return s + " \u00b7 " + std::to_string(row.picks.size()) + (row.picks.size() == 1 ? " pose" : " poses");
}

double sample_x(int n, double sample) {
  const double t = n > 1 ? sample / (n - 1) : 0.5;
  return kSelectionRowPlotLeft + t * kSelectionRowPlotWidth;
}

void draw_row(cairo_t* cr, double y0, const SelectionPlotRow& row, const SelectionPlot& plot) {
  const int n = static_cast<int>(row.r.size());
  const double left = kSelectionRowPlotLeft, top = y0 + kSelectionRowPlotTop;
  const double width = kSelectionRowPlotWidth, height = kSelectionRowPlotHeight, bottom = top + height;
  const double r_max = *std::max_element(row.r.begin(), row.r.end());
  const double r_top = kSelectionRowHeadroom * (r_max > 0.0 ? r_max : 1.0);
  const auto y_of = [&](double r) { return top + (1.0 - r / r_top) * height; };

  set_ink(cr);
  set_font(cr, 14, true);
  text(cr, row_title(row), left, y0 + kSelectionRowPlotTop / 2.0, 0.0, 0.5);

  set_font(cr, 11);
  cairo_set_line_width(cr, 1.0);
  for (const Tick& t : ticks_between(0.0, r_top, 4)) {
    const double y = y_of(t.value);
    cairo_set_source_rgb(cr, kGrid, kGrid, kGrid);
    line(cr, left, y, left + width - 1, y);
    set_ink(cr);
    line(cr, left - 6, y, left - 2, y);
    text(cr, t.label, left - 9, y, 1.0, 0.5);
  }
  vertical_text(cr, "r_p (distance to smoothed curve)", left - 62, top + height / 2.0);

  for (const KeyMoment& m : plot.key_moments) {
    double x0 = sample_x(n, m.sample - m.half_width), x1 = sample_x(n, m.sample + m.half_width);
    if (x1 - x0 < 3.0) x0 = (x0 + x1) / 2.0 - 1.5, x1 = x0 + 3.0;
    x0 = std::max(x0, left), x1 = std::min(x1, left + width);
    if (x1 <= x0) continue;
    set_colour(cr, kKeyMomentColour, kKeyMomentOpacity);
    cairo_rectangle(cr, x0, top, x1 - x0, height);
    cairo_fill(cr);
  }

  set_colour(cr, kRColour);
  cairo_set_line_width(cr, 1.5);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_new_path(cr);  // text leaves a current point, which the first line_to would join
  for (int i = 0; i < n; ++i) cairo_line_to(cr, sample_x(n, i), y_of(row.r[i]));
  cairo_stroke(cr);

  set_ink(cr);
  cairo_set_line_width(cr, 1.0);
  frame(cr, left, top, width, height);
  for (const Tick& t : sample_ticks(n, plot.time)) {
    const double x = sample_x(n, t.value);
    line(cr, x, bottom + 1, x, bottom + 5);
    text(cr, t.label, x, bottom + 9, 0.5, 0.0);
  }

  std::vector<Eigen::Vector2d> points;
  for (int p : row.picks) points.emplace_back(sample_x(n, p), y_of(row.r[p]));
  draw_picks(cr, points, {left, top, left + width, bottom});
}

// ---- Curve panel

struct View {
  int across, up;  // curve dimensions
  double left, top;
};

void draw_view(cairo_t* cr, const View& v, const CurvePanel& panel, const Eigen::VectorXd& mid, double scale) {
  constexpr double S = kCurveViewSize;
  const auto at = [&](const Eigen::MatrixXd& m, Eigen::Index i) {
    return Eigen::Vector2d(v.left + S / 2 + (m(i, v.across) - mid[v.across]) * scale,
                           v.top + S / 2 - (m(i, v.up) - mid[v.up]) * scale);
  };
  const Eigen::Index n = panel.curve.rows();

  set_ink(cr);
  set_font(cr, 11);
  cairo_set_line_width(cr, 1.0);
  for (int axis = 0; axis < 2; ++axis) {
    const int d = axis == 0 ? v.across : v.up;
    for (const Tick& t : ticks_between(mid[d] - S / 2 / scale, mid[d] + S / 2 / scale, 5)) {
      const double offset = (t.value - mid[d]) * scale;
      if (axis == 0) {
        line(cr, v.left + S / 2 + offset, v.top + S + 1, v.left + S / 2 + offset, v.top + S + 5);
        text(cr, t.label, v.left + S / 2 + offset, v.top + S + 9, 0.5, 0.0);
      } else {
        line(cr, v.left - 6, v.top + S / 2 - offset, v.left - 2, v.top + S / 2 - offset);
        text(cr, t.label, v.left - 9, v.top + S / 2 - offset, 1.0, 0.5);
      }
    }
  }
  set_font(cr, 12);
  text(cr, "dimension " + std::to_string(v.across + 1), v.left + S / 2, v.top + S + 28, 0.5, 0.0);
  vertical_text(cr, "dimension " + std::to_string(v.up + 1), v.left - 62, v.top + S / 2);
  frame(cr, v.left, v.top, S, S);

  cairo_save(cr);
  cairo_rectangle(cr, v.left, v.top, S, S);
  cairo_clip(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_width(cr, 1.8);
  for (Eigen::Index i = 0; i + 1 < n; ++i) {  // one colour per segment: its start's time
    set_colour(cr, time_colour(n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0));
    const Eigen::Vector2d a = at(panel.curve, i), b = at(panel.curve, i + 1);
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
    cairo_stroke(cr);
  }
  set_colour(cr, kSmoothCurveColour);
  cairo_set_line_width(cr, 2.2);
  cairo_new_path(cr);
  for (Eigen::Index i = 0; i < n; ++i) cairo_line_to(cr, at(panel.smooth, i).x(), at(panel.smooth, i).y());
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
  cairo_set_line_width(cr, 1.0);
  for (int p : panel.picks) {
    cairo_move_to(cr, at(panel.curve, p).x(), at(panel.curve, p).y());
    cairo_line_to(cr, at(panel.smooth, p).x(), at(panel.smooth, p).y());
    cairo_stroke(cr);
  }
  cairo_restore(cr);

  std::vector<Eigen::Vector2d> points;
  for (int p : panel.picks) points.push_back(at(panel.curve, p));
  draw_picks(cr, points, {v.left, v.top, v.left + S, v.top + S});
}

// The panel's legend and time colorbar, in the column right of the views.
void draw_curve_legend(cairo_t* cr, double x, double y, int n, const SelectionPlotTime& time) {
  set_ink(cr);
  set_font(cr, 12, true);
  text(cr, "time along C", x, y, 0.0, 0.0);
  constexpr int kBarWidth = 180, kBarHeight = 14;
  for (int i = 0; i < kBarWidth; ++i) {
    set_colour(cr, time_colour((i + 0.5) / kBarWidth));
    cairo_rectangle(cr, x + i, y + 22, 1, kBarHeight);
    cairo_fill(cr);
  }
  set_ink(cr);
  cairo_set_line_width(cr, 1.0);
  frame(cr, x, y + 22, kBarWidth, kBarHeight);
  set_font(cr, 11);
  const bool seconds = time.seconds_per_sample > 0.0;
  const double end =
      seconds ? (n - 1) * time.seconds_per_sample : time.first_frame + (n - 1.0) * std::max(1, time.frames_per_sample);
  text(cr, "start " + (seconds ? std::string("0 s") : std::to_string(time.first_frame)), x, y + 42, 0.0, 0.0);
  text(cr, "end " + (seconds ? fixed(end, 2) + " s" : fixed(end, 0)), x + kBarWidth, y + 42, 1.0, 0.0);

  set_font(cr, 12);
  const double ly = y + 90;
  cairo_set_line_width(cr, 2.2);
  for (int k = 0; k < 4; ++k) {  // C's swatch runs through its colours
    set_colour(cr, time_colour(k / 3.0));
    line(cr, x + 7 * k, ly, x + 7 * k + 7, ly);
  }
  set_colour(cr, kSmoothCurveColour);
  line(cr, x, ly + 24, x + 28, ly + 24);
  cairo_set_line_width(cr, 1.0);
  cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
  line(cr, x, ly + 72, x + 28, ly + 72);
  dot(cr, x + 14, ly + 48.5);
  set_ink(cr);
  text(cr, "C, the motion curve", x + 38, ly, 0.0, 0.5);
  text_with_c_bar(cr, "", ", its smoothed curve", x + 38, ly + 24);
  text(cr, "picked pose (rank)", x + 38, ly + 48, 0.0, 0.5);
  text_with_c_bar(cr, "from C to ", " at a pick", x + 38, ly + 72);
}

void draw_curve_panel(cairo_t* cr, double y0, const CurvePanel& panel, const SelectionPlotTime& time) {
  const int dims = panel.curve.cols() >= 3 ? 3 : 2;
  std::vector<View> views{{0, 1, kCurveViewLeft, y0 + kCurveViewTop}};
  if (dims == 3) views.push_back({2, 1, kCurveViewLeft + kCurveViewStride, y0 + kCurveViewTop});

  Eigen::VectorXd mid(dims);
  double range = 0.0;
  for (int d = 0; d < dims; ++d) {
    const double lo = std::min(panel.curve.col(d).minCoeff(), panel.smooth.col(d).minCoeff());
    const double hi = std::max(panel.curve.col(d).maxCoeff(), panel.smooth.col(d).maxCoeff());
    mid[d] = (lo + hi) / 2;
    range = std::max(range, hi - lo);
  }
  const double scale = kCurveViewFill * kCurveViewSize / (range > 0.0 ? range : 1.0);

  set_ink(cr);
  set_font(cr, 14, true);
  text(cr, panel.title, kCurveViewLeft, y0 + kCurveViewTop / 2.0, 0.0, 0.5);
  for (const View& v : views) draw_view(cr, v, panel, mid, scale);
  draw_curve_legend(cr, views.back().left + kCurveViewSize + 40, y0 + kCurveViewTop,
                    static_cast<int>(panel.curve.rows()), time);
}

// ---- Header

void draw_header(cairo_t* cr, const SelectionPlot& plot) {
  set_ink(cr);
  set_font(cr, 20, true);
  text(cr, plot.title, kSelectionPlotWidth / 2.0, 30, 0.5, 0.5);

  // Legend: centred as a whole under the title.
  set_font(cr, 12);
  std::vector<std::string> labels{"r_p over time (each row has its own scale)", "picked pose, numbered by rank"};
  if (!plot.key_moments.empty()) labels.push_back("annotated key moment \u00b1 tolerance");
  constexpr double kSwatch = 28, kPad = 10, kSpacing = 36;
  double total = 0.0;
  for (const std::string& s : labels) total += kSwatch + kPad + text_width(cr, s) + kSpacing;
  double x = (kSelectionPlotWidth - (total - kSpacing)) / 2.0;
  const double y = 64;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (i == 0) {
      set_colour(cr, kRColour);
      cairo_set_line_width(cr, 1.5);
      line(cr, x, y, x + kSwatch, y);
    } else if (i == 1) {
      dot(cr, x + kSwatch / 2, y + 0.5);
    } else {
      set_colour(cr, kKeyMomentColour, kKeyMomentOpacity);
      cairo_rectangle(cr, x + 8, y - 9, kSwatch - 16, 19);
      cairo_fill(cr);
    }
    set_ink(cr);
    text(cr, labels[i], x + kSwatch + kPad, y, 0.0, 0.5);
    x += kSwatch + kPad + text_width(cr, labels[i]) + kSpacing;
  }
}

// ---- Checks

void check_inputs(const SelectionPlot& plot) {
  SYNOPSIS_CHECK(!plot.rows.empty());
  const size_t n = plot.rows.front().r.size();
  SYNOPSIS_CHECK(n > 0);
  const auto in_time_line = [n](int p) { return p >= 0 && static_cast<size_t>(p) < n; };
  for (const SelectionPlotRow& row : plot.rows) {
    SYNOPSIS_CHECK_EQ(row.r.size(), n);
    SYNOPSIS_CHECK(std::all_of(row.r.begin(), row.r.end(), [](double r) { return std::isfinite(r) && r >= 0.0; }));
    SYNOPSIS_CHECK(std::all_of(row.picks.begin(), row.picks.end(), in_time_line));
    SYNOPSIS_CHECK(!row.stress || std::isfinite(*row.stress));
  }
  for (const KeyMoment& m : plot.key_moments) {
    SYNOPSIS_CHECK(std::isfinite(m.sample) && std::isfinite(m.half_width) && m.half_width >= 0.0);
    SYNOPSIS_CHECK(m.sample + m.half_width >= 0.0 && m.sample - m.half_width <= static_cast<double>(n - 1));
  }
  if (const auto& c = plot.curve) {
    SYNOPSIS_CHECK(c->curve.rows() == static_cast<Eigen::Index>(n) && c->curve.cols() >= 2);
    SYNOPSIS_CHECK(c->smooth.rows() == c->curve.rows() && c->smooth.cols() == c->curve.cols());
    SYNOPSIS_CHECK(c->curve.allFinite() && c->smooth.allFinite());
    SYNOPSIS_CHECK(std::all_of(c->picks.begin(), c->picks.end(), in_time_line));
  }
}

}  // namespace

void write_selection_plot_png(const std::filesystem::path& path, const SelectionPlot& plot) {
  check_inputs(plot);
  const int rows = static_cast<int>(plot.rows.size());
  const int rows_end = kSelectionPlotHeaderHeight + rows * kSelectionRowHeight;
  const int height = rows_end + kSelectionTimeCaptionHeight + (plot.curve ? kCurvePanelHeight : 0);
  const Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, kSelectionPlotWidth, height));
  const Context context = white_canvas(surface.get());
  cairo_t* cr = context.get();

  draw_header(cr, plot);
  for (int i = 0; i < rows; ++i) draw_row(cr, kSelectionPlotHeaderHeight + i * kSelectionRowHeight, plot.rows[i], plot);
  set_ink(cr);
  set_font(cr, 12);
  text(cr, time_caption(plot.time), kSelectionRowPlotLeft + kSelectionRowPlotWidth / 2.0, rows_end + 4, 0.5, 0.0);
  if (plot.curve) draw_curve_panel(cr, rows_end + kSelectionTimeCaptionHeight, *plot.curve, plot.time);
  write_png(path, surface.get(), plot.title);
}

}  // namespace synopsis
