// figure.h — the cairo drawing pieces shared by the page files' marks and texts (page_file.h)
// and by the figures stage (heatmaps, selection plots, pose sheets, contact sheets).
//
// Not part of the public surface: cairo handles that clean up after themselves, the font and ink, text
// placed by its ink box, crisp 1-pixel lines and frames, and tick steps. One definition each, so
// every figure of synopsis sets its text and lines the same way.
#pragma once

#include <cairo.h>
#include <memory>
#include <string>

namespace synopsis::figure {

inline constexpr char kFont[] = "DejaVu Sans";
inline constexpr double kInk = 0.12;  // text and lines: near black, softer on white

struct CairoDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, CairoDeleter>;
using Context = std::unique_ptr<cairo_t, CairoDeleter>;

// A context drawing on `surface`, with the figures' text rendering: grey antialiasing and no
// hinting, of outlines or metrics. Hinted glyphs come out of FreeType's and cairo's caches
// differently depending on what was drawn before in the process (a page drawn after another
// moved its labels by a pixel); unhinted, a glyph is the font's outline scaled, so a figure is
// the same bytes whether it is the first drawn or the hundredth (batch), on every machine.
Context canvas(cairo_surface_t* surface);
// canvas() with the surface painted white first.
Context white_canvas(cairo_surface_t* surface);
void set_font(cairo_t* cr, double size, bool bold = false);
double text_width(cairo_t* cr, const std::string& s);
// Draws s with the point (ax, ay) of its ink box at (x, y): (0, 0) top-left, (0.5, 0.5) centre.
void text(cairo_t* cr, const std::string& s, double x, double y, double ax, double ay);
// s turned a quarter anticlockwise, centred at (x, y): for vertical axis labels.
void vertical_text(cairo_t* cr, const std::string& s, double x, double y);
// A 1-pixel line between pixel centres, crisp on the pixel grid.
void line(cairo_t* cr, double x0, double y0, double x1, double y1);
// The outline just outside a w x h box at (x, y), so it never covers the box's own pixels.
void frame(cairo_t* cr, double x, double y, double w, double h);
// v with exactly `decimals` decimals, locale-independent.
std::string fixed(double v, int decimals);
// 1, 2 or 5 times a power of ten, giving about `count` steps over `span`.
double nice_step(double span, int count);

}  // namespace synopsis::figure
