#include "figures/contact_sheet.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cairo.h>
#include <cmath>
#include <cstdint>
#include <vector>

#include "io/figure.h"
#include "io/png.h"
#include "util/error.h"

namespace synopsis {

namespace {

using namespace figure;

constexpr int kMargin = 16, kGutter = 12;
constexpr int kTitleHeight = 32;    // the title line and the space under it
constexpr int kCaptionHeight = 20;  // a caption line under its image box
constexpr int kMinCell = 16;        // image boxes never shrink below this
constexpr double kTitleSize = 16, kCaptionSize = 11, kErrorSize = 14;
constexpr double kErrorGrey = 0.80, kFrameGrey = 0.85;

int sheet_width(int columns, int cell_width) { return 2 * kMargin + columns * cell_width + (columns - 1) * kGutter; }
int sheet_height(int rows, int cell_height) {
  return 2 * kMargin + kTitleHeight + rows * (cell_height + kCaptionHeight) + std::max(rows - 1, 0) * kGutter;
}

bool continuation(char c) { return (static_cast<unsigned char>(c) & 0xc0) == 0x80; }

// s cut with "…" at its end until it is at most `width` wide.
std::string fitted(cairo_t* cr, const std::string& s, double width) {
  if (text_width(cr, s) <= width) return s;
  std::string rest = s;
  while (!rest.empty()) {
    size_t at = rest.size() - 1;
    while (at > 0 && continuation(rest[at])) --at;
    rest.erase(at);
    if (text_width(cr, rest + "\u2026") <= width) return rest + "\u2026";
  }
  return "\u2026";
}

// prefix + name with "…" in the name's middle (keeping how it starts, e.g. CMU's subject and
// trial, and how it ends, its extension), at most `width` wide and keeping at least `keep` code
// points of the name; empty if none fits.
std::string middle_elided(cairo_t* cr, const std::string& prefix, const std::string& name, double width, size_t keep) {
  std::vector<size_t> starts;  // code point boundaries
  for (size_t i = 0; i < name.size(); ++i)
    if (!continuation(name[i])) starts.push_back(i);
  const size_t n = starts.size();
  for (size_t drop = 1; drop < n && n - drop >= keep; ++drop) {
    const size_t head = (n - drop + 1) / 2, tail = n - drop - head;
    const std::string shown =
        prefix + name.substr(0, starts[head]) + "\u2026" + (tail ? name.substr(starts[n - tail]) : "");
    if (text_width(cr, shown) <= width) return shown;
  }
  return {};
}

// A path at most `width` wide: whole if it fits; else its folder (the one holding the file) kept
// and the file name elided in its middle, so that clips of two folders stay apart; else the name
// alone, elided in its middle.
std::string fitted_path(cairo_t* cr, const std::string& path, double width) {
  if (text_width(cr, path) <= width) return path;
  const size_t slash = path.rfind('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (slash != std::string::npos) {
    const size_t before = slash == 0 ? std::string::npos : path.rfind('/', slash - 1);
    const size_t from = before == std::string::npos ? 0 : before + 1;
    const std::string prefix = (from == 0 ? "" : "\u2026/") + path.substr(from, slash - from) + "/";
    if (text_width(cr, prefix + name) <= width) return prefix + name;
    if (std::string shown = middle_elided(cr, prefix, name, width, 8); !shown.empty()) return shown;
  }
  const std::string shown = middle_elided(cr, "", name, width, 1);
  return shown.empty() ? "\u2026" : shown;
}

// s centred on x (by its advance), its baseline at y: captions line up whatever their glyphs.
void centred_on_baseline(cairo_t* cr, const std::string& s, double x, double y) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, std::round(x - e.x_advance / 2), std::round(y));
  cairo_show_text(cr, s.c_str());
}

// A picture file as a cairo ARGB32 surface (premultiplied, as cairo wants it); null if it cannot
// be read.
Surface read_picture(const std::filesystem::path& path) {
  if (path.empty()) return nullptr;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    OIIO::geterror();  // clear it: the cell says "unreadable"
    return nullptr;
  }
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, n = spec.nchannels;
  if (w <= 0 || h <= 0 || n <= 0 || static_cast<long long>(w) * h > (1LL << 28)) return nullptr;
  std::vector<std::uint8_t> pixels(static_cast<size_t>(w) * h * n);
  // OpenImageIO hands alpha over associated (premultiplied), as cairo takes it.
  if (!in->read_image(0, 0, 0, n, OIIO::TypeDesc::UINT8, pixels.data())) return nullptr;
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) return nullptr;
  cairo_surface_flush(s.get());
  unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  const bool grey = n < 3, alpha = n == 2 || n >= 4;
  for (int y = 0; y < h; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = &pixels[(static_cast<size_t>(y) * w + x) * n];
      const std::uint32_t r = p[0], g = grey ? p[0] : p[1], b = grey ? p[0] : p[2];
      const std::uint32_t a = alpha ? p[grey ? 1 : 3] : 255;
      row[x] = a << 24 | r << 16 | g << 8 | b;
    }
  }
  cairo_surface_mark_dirty(s.get());
  return s;
}

// The picture scaled to fit `box` keeping its aspect, centred, on whole pixels.
void draw_picture(cairo_t* cr, cairo_surface_t* picture, const SheetBox& box) {
  const int w = cairo_image_surface_get_width(picture), h = cairo_image_surface_get_height(picture);
  const double scale = std::min(static_cast<double>(box.width) / w, static_cast<double>(box.height) / h);
  const int dw = std::clamp(static_cast<int>(std::lround(w * scale)), 1, box.width);
  const int dh = std::clamp(static_cast<int>(std::lround(h * scale)), 1, box.height);
  const int dx = box.x + (box.width - dw) / 2, dy = box.y + (box.height - dh) / 2;
  cairo_save(cr);
  cairo_rectangle(cr, dx, dy, dw, dh);
  cairo_clip(cr);
  cairo_translate(cr, dx, dy);
  cairo_scale(cr, static_cast<double>(dw) / w, static_cast<double>(dh) / h);
  cairo_set_source_surface(cr, picture, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
  cairo_pattern_set_extend(cairo_get_source(cr), CAIRO_EXTEND_PAD);  // no fade at the edges
  cairo_paint(cr);
  cairo_restore(cr);
  // A hairline just outside the picture: white thumbnails on a white sheet still read as cells.
  cairo_set_source_rgb(cr, kFrameGrey, kFrameGrey, kFrameGrey);
  cairo_set_line_width(cr, 1.0);
  frame(cr, dx, dy, dw, dh);
}

void draw_error_cell(cairo_t* cr, const SheetBox& box, const std::string& word) {
  cairo_set_source_rgb(cr, kErrorGrey, kErrorGrey, kErrorGrey);
  cairo_rectangle(cr, box.x, box.y, box.width, box.height);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  set_font(cr, std::min(kErrorSize, box.height * 0.4), true);
  text(cr, word, box.x + box.width / 2.0, box.y + box.height / 2.0, 0.5, 0.5);
}

}  // namespace

ContactSheetLayout contact_sheet_layout(int count, const ContactSheetOptions& options) {
  SYNOPSIS_CHECK(count >= 0);
  SYNOPSIS_CHECK(options.cell_width >= kMinCell && options.cell_height >= kMinCell && options.columns >= 0);
  ContactSheetLayout l;
  l.count = count;
  l.columns = options.columns > 0 ? std::min(options.columns, std::max(count, 1))
                                  : std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count)))));
  l.rows = (count + l.columns - 1) / l.columns;
  l.cell_width = options.cell_width;
  l.cell_height = options.cell_height;
  if (sheet_width(l.columns, l.cell_width) > kMaxSheetSide || sheet_height(l.rows, l.cell_height) > kMaxSheetSide) {
    // The largest boxes of the same aspect that fit both ways.
    const double fit_w = static_cast<double>(kMaxSheetSide - 2 * kMargin + kGutter) / l.columns - kGutter;
    const double fit_h = l.rows == 0
                             ? fit_w
                             : static_cast<double>(kMaxSheetSide - 2 * kMargin - kTitleHeight + kGutter) / l.rows -
                                   kCaptionHeight - kGutter;
    const double aspect = static_cast<double>(options.cell_width) / options.cell_height;
    const double w = std::floor(std::min(fit_w, fit_h * aspect));
    if (w / aspect < kMinCell || w < kMinCell)
      throw InputError("contact sheet: " + std::to_string(count) + " pictures do not fit on one sheet of at most " +
                       std::to_string(kMaxSheetSide) + " pixels a side; split the batch (--shard)");
    l.cell_width = static_cast<int>(w);
    l.cell_height = static_cast<int>(std::floor(w / aspect));
  }
  l.width = sheet_width(l.columns, l.cell_width);
  l.height = sheet_height(l.rows, l.cell_height);
  l.title = {kMargin, kMargin, l.width - 2 * kMargin, kTitleHeight};
  for (int i = 0; i < count; ++i) {
    const int x = kMargin + (i % l.columns) * (l.cell_width + kGutter);
    const int y = kMargin + kTitleHeight + (i / l.columns) * (l.cell_height + kCaptionHeight + kGutter);
    l.images.push_back({x, y, l.cell_width, l.cell_height});
    l.captions.push_back({x, y + l.cell_height, l.cell_width, kCaptionHeight});
  }
  return l;
}

void write_contact_sheet(const std::filesystem::path& path, const std::vector<ContactSheetEntry>& entries,
                         const ContactSheetOptions& options) {
  const ContactSheetLayout l = contact_sheet_layout(static_cast<int>(entries.size()), options);
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, l.width, l.height));
  Context context = white_canvas(surface.get());
  cairo_t* cr = context.get();

  cairo_set_source_rgb(cr, kInk, kInk, kInk);
  set_font(cr, kTitleSize, true);
  const std::string title = fitted(cr, options.title, l.title.width);
  cairo_move_to(cr, l.title.x, l.title.y + kTitleSize);  // baseline: one size below the top
  cairo_show_text(cr, title.c_str());

  for (size_t i = 0; i < entries.size(); ++i) {
    const ContactSheetEntry& e = entries[i];
    const Surface picture = e.error ? nullptr : read_picture(e.image);
    if (picture) draw_picture(cr, picture.get(), l.images[i]);
    else draw_error_cell(cr, l.images[i], e.error ? "error" : "unreadable");
    cairo_set_source_rgb(cr, kInk, kInk, kInk);
    set_font(cr, kCaptionSize);
    const SheetBox& c = l.captions[i];
    centred_on_baseline(cr, fitted_path(cr, e.name, c.width), c.x + c.width / 2.0, c.y + 4 + kCaptionSize);
  }
  write_png(path, surface.get(), options.title);
}

std::string contact_sheet_caption(const std::string& name, double width) {
  const Surface scratch(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
  const Context cr = canvas(scratch.get());
  set_font(cr.get(), kCaptionSize);
  return fitted_path(cr.get(), name, width);
}

std::optional<ImageMetadata> read_image_metadata(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    OIIO::geterror();
    return std::nullopt;
  }
  ImageMetadata out;
  for (const OIIO::ParamValue& p : in->spec().extra_attribs)
    if (p.type() == OIIO::TypeString) out.emplace_back(p.name().string(), p.get_string());
  return out;
}

}  // namespace synopsis
