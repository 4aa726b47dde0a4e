#include "io/page_file.h"

#include <algorithm>
#include <array>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "io/figure.h"
#include "io/frame_file.h"
#include "io/srgb8.h"
#include "util/error.h"

namespace synopsis {

namespace {

using figure::Context;
using figure::Surface;

std::string extension(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// ---- Colour

// 8-bit sRGB -> linear, for the overlay's every byte.
const std::array<float, 256>& decode_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (size_t i = 0; i < t.size(); ++i) t[i] = static_cast<float>(srgb_decode(static_cast<double>(i) / 255.0));
    return t;
  }();
  return table;
}

// ---- Panels

size_t pixels(int width, int height) { return static_cast<size_t>(width) * static_cast<size_t>(height); }

void check_page(const Page& page) {
  SYNOPSIS_CHECK(page.width > 0 && page.height > 0);
  for (const PagePanel& panel : page.panels) {
    const PageRect& r = panel.rect;
    const Frame& f = panel.frame;
    SYNOPSIS_CHECK(f.width == r.width && f.height == r.height);
    SYNOPSIS_CHECK(r.x >= 0 && r.y >= 0 && r.width >= 0 && r.height >= 0);
    SYNOPSIS_CHECK(r.x + r.width <= page.width && r.y + r.height <= page.height);
    const size_t n = pixels(f.width, f.height);
    SYNOPSIS_CHECK(f.rgba.size() == 4 * n && f.depth.size() == n && f.id.size() == n && f.rank.size() == n &&
                   f.normal.size() == n);
    // A frame made without silhouettes may leave the mask out; it then reads as no instance.
    SYNOPSIS_CHECK(f.mask.empty() || f.mask.size() == n);
  }
  for (const PageMark& mark : page.marks) SYNOPSIS_CHECK(mark.kind != PageMark::Kind::kMarker || !mark.points.empty());
}

// Pixel i of a panel's frame as it lands on the page: linear premultiplied RGBA, flattened over
// the page background unless the page keeps alpha.
std::array<float, 4> page_pixel(const Frame& frame, size_t i, bool alpha, const Eigen::Vector3f& background) {
  const float* p = &frame.rgba[4 * i];
  if (alpha) return {p[0], p[1], p[2], p[3]};
  const float under = 1.0f - p[3];
  return {p[0] + under * background[0], p[1] + under * background[1], p[2] + under * background[2], 1.0f};
}

// The panel as a cairo image (premultiplied 8-bit sRGB), for the vector files. The colour is
// unpremultiplied before the sRGB curve and premultiplied after it: encoding premultiplied values
// would darken every partly covered edge pixel.
Surface panel_image(const PagePanel& panel, bool alpha, const Eigen::Vector3f& background) {
  const Frame& f = panel.frame;
  Surface image(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, f.width, f.height));
  SYNOPSIS_CHECK_EQ(cairo_surface_status(image.get()), CAIRO_STATUS_SUCCESS);
  cairo_surface_flush(image.get());
  unsigned char* data = cairo_image_surface_get_data(image.get());
  const int stride = cairo_image_surface_get_stride(image.get());
  for (int y = 0; y < f.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < f.width; ++x) {
      const std::array<float, 4> p = page_pixel(f, f.index(x, y), alpha, background);
      const double a = std::clamp(static_cast<double>(p[3]), 0.0, 1.0);
      const auto a8 = static_cast<std::uint32_t>(std::lround(255.0 * a));
      std::uint32_t word = 0;
      if (a8 > 0) {
        word = a8 << 24;
        for (int c = 0; c < 3; ++c) {
          const auto s8 = static_cast<std::uint32_t>(std::lround(255.0 * srgb_encode(p[static_cast<size_t>(c)] / a)));
          word |= ((s8 * a8 + 127) / 255) << (16 - 8 * c);
        }
      }
      row[x] = word;  // native-endian 0xAARRGGBB, cairo's ARGB32
    }
  }
  cairo_surface_mark_dirty(image.get());
  return image;
}

// ---- Drawing (one function for the raster overlay and the vector files)

void set_colour(cairo_t* cr, const Eigen::Vector3f& srgb) { cairo_set_source_rgb(cr, srgb[0], srgb[1], srgb[2]); }

void clip_to(cairo_t* cr, const std::optional<PageRect>& clip) {
  if (!clip) return;
  cairo_rectangle(cr, clip->x, clip->y, clip->width, clip->height);
  cairo_clip(cr);
}

void draw_border(cairo_t* cr, const PagePanel& panel) {
  if (panel.border_width <= 0.0) return;
  const PageRect& r = panel.rect;
  cairo_set_line_width(cr, panel.border_width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  set_colour(cr, panel.border_colour);
  cairo_rectangle(cr, r.x, r.y, r.width, r.height);
  cairo_stroke(cr);
}

// kLine and kArrow, in full colour (the caller applies the opacity).
void draw_polyline(cairo_t* cr, const PageMark& mark) {
  std::vector<Eigen::Vector2d> points = mark.points;
  // Repeated points at the end say nothing about the direction the arrow points.
  while (points.size() >= 2 && (points.back() - points[points.size() - 2]).norm() < 1e-9)
    points.erase(points.end() - 2);
  if (points.size() < 2) return;
  set_colour(cr, mark.colour);
  if (mark.kind == PageMark::Kind::kArrow) {
    const Eigen::Vector2d tip = points.back();
    const Eigen::Vector2d along = (tip - points[points.size() - 2]).normalized();
    const Eigen::Vector2d across(-along.y(), along.x());
    const double length = 4.0 * mark.width + 6.0, half = 0.45 * length;
    const Eigen::Vector2d base = tip - length * along;
    cairo_move_to(cr, tip.x(), tip.y());
    cairo_line_to(cr, base.x() + half * across.x(), base.y() + half * across.y());
    cairo_line_to(cr, base.x() - half * across.x(), base.y() - half * across.y());
    cairo_close_path(cr);
    cairo_fill(cr);
    // The line ends under the head's base, so its round cap cannot poke through the tip.
    points.back() = base;
  }
  cairo_set_line_width(cr, mark.width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  if (mark.dashed) {
    const double dash[2] = {3.0 * mark.width, 3.0 * mark.width};
    cairo_set_dash(cr, dash, 2, 0.0);
  }
  cairo_move_to(cr, points[0].x(), points[0].y());
  for (size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x(), points[i].y());
  cairo_stroke(cr);
}

void draw_marker(cairo_t* cr, const PageMark& mark) {
  const Eigen::Vector2d& c = mark.points[0];
  const double r = mark.radius;
  if (r <= 0.0) return;
  cairo_new_sub_path(cr);
  cairo_arc(cr, c.x(), c.y(), r, 0.0, 2.0 * std::numbers::pi);
  set_colour(cr, mark.colour);
  cairo_fill_preserve(cr);
  // The ring keeps a dark marker readable on a dark panel.
  cairo_set_line_width(cr, std::max(1.0, 0.1 * r));
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_stroke(cr);
  if (mark.label.empty()) return;
  figure::set_font(cr, 1.1 * r, true);
  figure::text(cr, mark.label, c.x(), c.y(), 0.5, 0.5);
}

void draw_mark(cairo_t* cr, const PageMark& mark) {
  const double opacity = std::clamp(mark.opacity, 0.0, 1.0);
  if (opacity <= 0.0) return;
  cairo_save(cr);
  clip_to(cr, mark.clip);
  // A translucent mark is drawn opaque into a group and faded as a whole, so the arrowhead, the
  // dashes' caps and the marker's ring do not show darker where they overlap.
  if (opacity < 1.0) cairo_push_group(cr);
  if (mark.kind == PageMark::Kind::kMarker) draw_marker(cr, mark);
  else draw_polyline(cr, mark);
  if (opacity < 1.0) {
    cairo_pop_group_to_source(cr);
    cairo_paint_with_alpha(cr, opacity);
  }
  cairo_restore(cr);
}

// Where a text's baseline starts, in whole pixels (as figure::text places its text: the glyphs
// come out the same wherever the anchor falls); the font set on cr.
Eigen::Vector2d text_origin(cairo_t* cr, const PageText& text) {
  figure::set_font(cr, text.size, text.bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.text.c_str(), &e);
  const double f = text.align == PageText::Align::kLeft ? 0.0 : text.align == PageText::Align::kCentre ? 0.5 : 1.0;
  return {std::round(text.x - f * e.x_advance), std::round(text.y)};
}

void draw_text(cairo_t* cr, const PageText& text) {
  if (text.text.empty() || text.size <= 0.0) return;
  cairo_save(cr);
  clip_to(cr, text.clip);
  const Eigen::Vector2d at = text_origin(cr, text);
  set_colour(cr, text.colour);
  cairo_move_to(cr, at.x(), at.y());
  cairo_show_text(cr, text.text.c_str());
  cairo_restore(cr);
}

bool has_overlay(const Page& page) {
  return !page.marks.empty() || !page.texts.empty() ||
         std::any_of(page.panels.begin(), page.panels.end(), [](const PagePanel& p) { return p.border_width > 0.0; });
}

// Everything of the page that is not a panel's pixels, in page.h's order (the texts last, unless
// the caller writes them itself).
void draw_overlay(cairo_t* cr, const Page& page, bool texts = true) {
  for (const PagePanel& panel : page.panels) draw_border(cr, panel);
  for (const PageMark& mark : page.marks) draw_mark(cr, mark);
  if (texts)
    for (const PageText& text : page.texts) draw_text(cr, text);
  SYNOPSIS_CHECK_EQ(cairo_status(cr), CAIRO_STATUS_SUCCESS);
}

// ---- Raster

void composite_overlay(Frame& out, const Page& page) {
  const Surface overlay(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, page.width, page.height));
  SYNOPSIS_CHECK_EQ(cairo_surface_status(overlay.get()), CAIRO_STATUS_SUCCESS);
  {
    const Context cr = figure::canvas(overlay.get());  // a new image surface is transparent
    draw_overlay(cr.get(), page);
  }
  cairo_surface_flush(overlay.get());
  const unsigned char* data = cairo_image_surface_get_data(overlay.get());
  const int stride = cairo_image_surface_get_stride(overlay.get());
  const std::array<float, 256>& decode = decode_table();
  for (int y = 0; y < page.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < page.width; ++x) {
      const std::uint32_t v = row[x];
      const std::uint32_t a = v >> 24;
      if (a == 0) continue;  // cairo keeps colour <= alpha: nothing drawn here
      const float ao = static_cast<float>(a) / 255.0f, under = 1.0f - ao;
      float* p = &out.rgba[4 * out.index(x, y)];
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t premultiplied = (v >> (16 - 8 * c)) & 0xff;
        const std::uint32_t straight = std::min<std::uint32_t>(255, (premultiplied * 255 + a / 2) / a);
        p[c] = decode[straight] * ao + under * p[c];
      }
      p[3] = ao + under * p[3];
    }
  }
}

// ---- Vector

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string description(const ImageMetadata& metadata) {
  for (const auto& [key, value] : metadata)
    if (key == "ImageDescription") return value;
  return {};
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// cairo 1.16 names an embedded image's surface after its process-wide serial number
// ("surface7"), so the same page written twice would differ. Each surface (and image) name, where
// it follows a quote, '#' or '(' (id="surface7", xlink:href="#surface7", url(#surface7)), becomes
// surface<n> for the n-th one named in the document.
std::string renumber_svg_surfaces(const std::string& svg) {
  static constexpr std::string_view kKinds[2] = {"surface", "image"};
  std::vector<std::string> seen[2];  // by kind, the old names in order of first appearance
  std::string out;
  out.reserve(svg.size());
  size_t copied = 0;
  // The base64 of the images holds none of these characters, so the search skips it quickly.
  for (size_t i = svg.find_first_of("\"#("); i != std::string::npos; i = svg.find_first_of("\"#(", i + 1)) {
    const size_t start = i + 1;
    for (size_t k = 0; k < 2; ++k) {
      const std::string_view kind = kKinds[k];
      size_t end = start + kind.size();
      if (svg.compare(start, kind.size(), kind) != 0) continue;
      while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
      if (end == start + kind.size()) continue;  // e.g. "image/png"
      const std::string name = svg.substr(start, end - start);
      auto it = std::find(seen[k].begin(), seen[k].end(), name);
      if (it == seen[k].end()) it = seen[k].insert(it, name);
      out.append(svg, copied, start - copied).append(kind).append(std::to_string(it - seen[k].begin() + 1));
      copied = end;
      i = end - 1;
      break;
    }
  }
  return out.append(svg, copied, std::string::npos);
}

// cairo's SVG surface draws text as glyph outlines; a figure's text should be selectable and
// searchable, so the page's texts are written as <text> elements (on top, as they are drawn last)
// at the places cairo would put them.
std::string with_svg_texts(const std::string& svg, const Page& page) {
  const size_t end = svg.rfind("</svg>");
  if (end == std::string::npos || page.texts.empty()) return svg;
  const Surface scratch(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
  const Context measure = figure::canvas(scratch.get());
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  int clips = 0;
  for (const PageText& text : page.texts) {
    if (text.text.empty() || text.size <= 0.0) continue;
    const Eigen::Vector2d at = text_origin(measure.get(), text);
    std::string clip;
    if (text.clip) {
      const std::string id = "text-clip" + std::to_string(++clips);
      out << "<clipPath id=\"" << id << "\"><rect x=\"" << text.clip->x << "\" y=\"" << text.clip->y << "\" width=\""
          << text.clip->width << "\" height=\"" << text.clip->height << "\"/></clipPath>\n";
      clip = " clip-path=\"url(#" + id + ")\"";
    }
    const auto byte = [](float c) { return static_cast<int>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); };
    char fill[8];
    std::snprintf(fill, sizeof fill, "#%02x%02x%02x", byte(text.colour[0]), byte(text.colour[1]), byte(text.colour[2]));
    out << "<text x=\"" << at.x() << "\" y=\"" << at.y() << "\" font-family=\"" << figure::kFont
        << ", sans-serif\" font-size=\"" << text.size << "px\"" << (text.bold ? " font-weight=\"bold\"" : "")
        << " fill=\"" << fill << "\"" << clip << " xml:space=\"preserve\">" << xml_escaped(text.text) << "</text>\n";
  }
  return svg.substr(0, end) + out.str() + svg.substr(end);
}

std::string with_svg_title(const std::string& svg, const std::string& title) {
  if (title.empty()) return svg;
  const size_t open = svg.find("<svg");
  const size_t close = open == std::string::npos ? open : svg.find('>', open);
  SYNOPSIS_CHECK(close != std::string::npos);
  return svg.substr(0, close + 1) + "\n<title>" + xml_escaped(title) + "</title>" + svg.substr(close + 1);
}

std::string vector_page(const Page& page, const ImageMetadata& metadata, bool pdf) {
  const Eigen::Vector3f background = linear_from_srgb(page.background);
  const std::string title = description(metadata);
  std::string bytes;
  // The panels' images live until the document is finished: cairo may read them that late.
  std::vector<Surface> images;
  const Surface surface(pdf ? cairo_pdf_surface_create_for_stream(append, &bytes, page.width, page.height)
                            : cairo_svg_surface_create_for_stream(append, &bytes, page.width, page.height));
  SYNOPSIS_CHECK_EQ(cairo_surface_status(surface.get()), CAIRO_STATUS_SUCCESS);
  if (pdf) {
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "synopsis " SYNOPSIS_VERSION);
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, kPdfDate);
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, kPdfDate);
    if (!title.empty()) cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, title.c_str());
  } else {
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
  }
  {
    const Context cr = figure::canvas(surface.get());
    if (!page.alpha) {
      set_colour(cr.get(), page.background);
      cairo_paint(cr.get());
    }
    for (const PagePanel& panel : page.panels) {
      if (panel.rect.width == 0 || panel.rect.height == 0) continue;
      images.push_back(panel_image(panel, page.alpha, background));
      cairo_set_source_surface(cr.get(), images.back().get(), panel.rect.x, panel.rect.y);
      cairo_rectangle(cr.get(), panel.rect.x, panel.rect.y, panel.rect.width, panel.rect.height);
      cairo_fill(cr.get());
    }
    draw_overlay(cr.get(), page, pdf);
  }
  cairo_surface_finish(surface.get());
  SYNOPSIS_CHECK_EQ(cairo_surface_status(surface.get()), CAIRO_STATUS_SUCCESS);
  if (pdf) return bytes;
  return with_svg_title(with_svg_texts(renumber_svg_surfaces(bytes), page), title);
}

// A picture that is its one panel, with nothing drawn over it, is written as rendered: an EXR
// keeps the render's alpha for compositing.
bool is_bare(const Page& page) {
  return page.panels.size() == 1 && page.marks.empty() && page.texts.empty() && page.panels[0].border_width <= 0.0 &&
         page.panels[0].rect.x == 0 && page.panels[0].rect.y == 0 && page.panels[0].frame.width == page.width &&
         page.panels[0].frame.height == page.height;
}

FrameFileOptions frame_options(const Page& page, const ImageMetadata& metadata) {
  FrameFileOptions options;
  options.background = linear_from_srgb(page.background);
  options.alpha = page.alpha;
  options.metadata = metadata;
  return options;
}

}  // namespace

Frame compose_page(const Page& page) {
  check_page(page);
  const Eigen::Vector3f background = linear_from_srgb(page.background);
  const size_t n = pixels(page.width, page.height);
  Frame out;
  out.width = page.width;
  out.height = page.height;
  // The buffers are written once each, row by row: on a 1920 x 1080 page they are 100 MB, and
  // filling them twice would cost as much as everything else.
  const std::array<float, 4> gutter = page.alpha ? std::array<float, 4>{0, 0, 0, 0}
                                                 : std::array<float, 4>{background[0], background[1], background[2], 1};
  std::vector<float> row;
  for (int x = 0; x < page.width; ++x) row.insert(row.end(), gutter.begin(), gutter.end());
  out.rgba.reserve(4 * n);
  for (int y = 0; y < page.height; ++y) out.rgba.insert(out.rgba.end(), row.begin(), row.end());
  out.depth.assign(n, std::numeric_limits<float>::infinity());
  out.id.assign(n, -1);
  out.rank.assign(n, -1);
  out.normal.assign(n, Eigen::Vector3f::Zero());
  out.mask.assign(n, 0);

  for (const PagePanel& panel : page.panels) {
    const Frame& f = panel.frame;
    for (int y = 0; y < f.height; ++y) {
      const size_t from = f.index(0, y), to = out.index(panel.rect.x, panel.rect.y + y);
      const auto w = static_cast<std::ptrdiff_t>(f.width);
      for (std::ptrdiff_t x = 0; x < w; ++x) {
        const std::array<float, 4> p = page_pixel(f, from + static_cast<size_t>(x), page.alpha, background);
        std::copy(p.begin(), p.end(), out.rgba.begin() + 4 * (static_cast<std::ptrdiff_t>(to) + x));
      }
      const auto at = [](auto& v, size_t i) { return v.begin() + static_cast<std::ptrdiff_t>(i); };
      std::copy(at(f.depth, from), at(f.depth, from) + w, at(out.depth, to));
      std::copy(at(f.id, from), at(f.id, from) + w, at(out.id, to));
      std::copy(at(f.rank, from), at(f.rank, from) + w, at(out.rank, to));
      std::copy(at(f.normal, from), at(f.normal, from) + w, at(out.normal, to));
      if (!f.mask.empty()) std::copy(at(f.mask, from), at(f.mask, from) + w, at(out.mask, to));
    }
  }
  if (has_overlay(page)) composite_overlay(out, page);
  return out;
}

bool is_page_file(const std::filesystem::path& path) {
  const std::string e = extension(path);
  return e == ".png" || e == ".exr" || e == ".pdf" || e == ".svg";
}

void write_page(const std::filesystem::path& path, const Page& page, const ImageMetadata& metadata) {
  const std::string e = extension(path);
  if (e == ".png" || e == ".exr") {
    // A bare page is written from its panel's frame itself: no copy.
    write_frame(path, is_bare(page) ? page.panels[0].frame : compose_page(page), frame_options(page, metadata));
    return;
  }
  if (e == ".pdf" || e == ".svg") {
    check_page(page);
    write_file_atomically(path, vector_page(page, metadata, e == ".pdf"));
    return;
  }
  throw InputError(path.string() + ": expected an output file ending in .png, .exr, .pdf or .svg");
}

RasterPage raster_page(const Page& page, const ImageMetadata& metadata) {
  return {is_bare(page) ? page.panels[0].frame : compose_page(page), frame_options(page, metadata)};
}

}  // namespace synopsis
