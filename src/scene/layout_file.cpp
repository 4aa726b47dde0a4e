#include "scene/layout_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "util/error.h"
#include "util/json_reader.h"
#include "util/limits.h"
#include "util/text_scanner.h"

namespace synopsis {

namespace {

// Fractions closer than this are the same edge: 1/3 + 1/3 and 2/3 differ in the last bit, and a
// user's 0.3 + 0.4 is not quite 0.7. Without snapping, the two sides of one gutter could round
// to different pixels.
constexpr double kSnap = 1e-9;
// Explicit panels may overlap by this much (fractions of the panel area) in both directions, so
// hand-written rects like 0.333 and 0.3333 are not an error.
constexpr double kHairline = 1e-3;

std::string shown(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

TextAlign align_of(const JsonObject& o, TextAlign fallback) {
  const char* d = fallback == TextAlign::kLeft ? "left" : fallback == TextAlign::kRight ? "right" : "centre";
  const std::string a = o.choice("align", d, {"left", "centre", "center", "right"});
  return a == "left" ? TextAlign::kLeft : a == "right" ? TextAlign::kRight : TextAlign::kCentre;
}

// A band's height: given, or a multiple of the font size; never lower than the font.
int band_height(const JsonObject& o, double size, double factor) {
  if (!o.has("height")) return static_cast<int>(std::lround(factor * size));
  const int h = o.integer("height", 1, 1, int_limit(Limit::kImageSide));
  if (h < size) o.fail("height", "at least the font size (" + shown(size) + "), found " + std::to_string(h));
  return h;
}

void check_placeholders(const JsonObject& o, const std::string& key, const std::string& text) {
  const std::string problem = placeholder_problem(text);
  if (!problem.empty()) o.fail(key, problem);
}

// Equal panels in `counts.size()` rows of equal height, counts[r] panels in row r. Widths are
// differences of the edges (not 1 / n) so x + width is exactly the next panel's x.
std::vector<PanelSlot> row_slots(const std::vector<int>& counts) {
  std::vector<PanelSlot> out;
  const double rows = static_cast<double>(counts.size());
  for (size_t r = 0; r < counts.size(); ++r) {
    const double y0 = static_cast<double>(r) / rows, y1 = static_cast<double>(r + 1) / rows;
    for (int c = 0; c < counts[r]; ++c) {
      const double x0 = c / static_cast<double>(counts[r]), x1 = (c + 1) / static_cast<double>(counts[r]);
      out.push_back(PanelSlot{x0, y0, x1 - x0, y1 - y0, std::nullopt});
    }
  }
  return out;
}

// The distinct edges of the panels along one axis, so edges within kSnap of each other (or of
// the area's border) become one value.
class EdgeSnap {
 public:
  double operator()(double f) {
    if (f < kSnap) return 0.0;
    if (f > 1.0 - kSnap) return 1.0;
    for (double e : edges_)
      if (std::abs(e - f) < kSnap) return e;
    edges_.push_back(f);
    return f;
  }

 private:
  std::vector<double> edges_;
};

int pixel(double v) { return static_cast<int>(std::floor(v + 0.5)); }  // ties one way, so gutters stay exact

// The first part of a placement error: the file and field, or the programmatic layout's name.
std::string page_prefix(const PageTemplate& layout) {
  return layout.file.empty() ? "layout " + layout.name + ": " : layout.file + ": /page: ";
}

}  // namespace

// ---- Reading ----------------------------------------------------------------------------------

PageTemplate parse_layout(const std::string& file, const std::string& text) {
  const JsonReader reader(file, text);
  const JsonObject root = reader.root();
  PageTemplate t;
  t.file = file;
  t.name = root.string("name", std::filesystem::path(file).stem().string());

  const JsonObject page = root.object("page");
  t.page.width = page.integer("width", t.page.width, kMinPageSide, int_limit(Limit::kImageSide));
  t.page.height = page.integer("height", t.page.height, kMinPageSide, int_limit(Limit::kImageSide));
  t.page.margin = page.integer("margin", t.page.margin, 0, int_limit(Limit::kImageSide));
  t.page.gutter = page.integer("gutter", t.page.gutter, 0, int_limit(Limit::kImageSide));
  if (auto c = page.colour("background")) t.page.background = *c;
  page.reject_unknown_keys();

  const JsonObject title = root.object("title");
  t.title.text = title.text("text", "");
  check_placeholders(title, "text", t.title.text);
  t.title.size = title.number("size", t.title.size, 1.0, 1024.0);
  t.title.bold = title.boolean("bold", t.title.bold);
  t.title.align = align_of(title, t.title.align);
  t.title.height = band_height(title, t.title.size, 1.75);
  title.reject_unknown_keys();

  const JsonObject border = root.object("border");
  t.border.width = border.number("width", t.border.width, 0.0, 256.0);
  if (auto c = border.colour("colour")) t.border.colour = *c;
  border.reject_unknown_keys();

  const JsonObject caption = root.object("caption");
  t.caption.text = caption.text("text", t.caption.text);
  check_placeholders(caption, "text", t.caption.text);
  t.caption.size = caption.number("size", t.caption.size, 1.0, 1024.0);
  t.caption.align = align_of(caption, t.caption.align);
  t.caption.height = band_height(caption, t.caption.size, 1.55);
  t.caption.place = caption.choice("place", "below", {"below", "inside"}) == "inside" ? LayoutCaption::Place::kInside
                                                                                      : LayoutCaption::Place::kBelow;
  caption.reject_unknown_keys();

  // The arrangement keys are looked at before unknown keys are rejected, and the count checked
  // after, so a typo ("panel") is reported as the unknown key it is, not as a missing arrangement.
  const std::vector<std::string> kinds = {"grid", "rows", "panels"};
  std::vector<std::string> given;
  for (const std::string& k : kinds)
    if (root.has(k)) given.push_back(k);
  root.reject_unknown_keys();
  if (given.empty()) throw InputError(file + ": expected a panel arrangement: one of \"grid\", \"rows\" or \"panels\"");
  if (given.size() > 1)
    root.fail(given[1], "one panel arrangement only, found both \"" + given[0] + "\" and \"" + given[1] + "\"");

  const int max_panels = int_limit(Limit::kPanels);
  const std::string most = std::to_string(max_panels) + " panels (" + limit_variable(Limit::kPanels) + " raises it)";
  if (given[0] == "grid") {
    const JsonObject grid = root.object("grid");
    const int rows = grid.integer("rows", 1, 1, 1 << 20);
    const int columns = grid.integer("columns", 1, 1, 1 << 20);
    grid.reject_unknown_keys();
    if (static_cast<std::int64_t>(rows) * columns > max_panels)
      grid.fail("columns", "at most " + most + ", found " + std::to_string(rows) + " x " + std::to_string(columns));
    t.panels = row_slots(std::vector<int>(static_cast<size_t>(rows), columns));
  } else if (given[0] == "rows") {
    const std::vector<int> counts = root.integers("rows", 1, 1 << 20);
    if (counts.empty()) root.fail("rows", "the panels of each row, e.g. [1, 3, 2], found []");
    std::int64_t total = 0;
    for (int n : counts) total += n;
    if (total > max_panels) root.fail("rows", "at most " + most + ", found " + std::to_string(total));
    t.panels = row_slots(counts);
  } else {
    const std::vector<JsonObject> panels = root.objects("panels");
    if (panels.empty()) root.fail("panels", "at least one panel, found []");
    if (panels.size() > static_cast<size_t>(max_panels))
      root.fail("panels", "at most " + most + ", found " + std::to_string(panels.size()));
    for (const JsonObject& p : panels) {
      const char* rect_form = "[x, y, width, height]: 4 fractions of the panel area";
      if (!p.has("rect")) p.fail("rect", rect_form);
      const std::vector<double> r = p.numbers("rect", 0.0, 1.0);
      if (r.size() != 4) p.fail("rect", rect_form);
      if (r[2] <= 0.0 || r[3] <= 0.0)
        p.fail("rect", "a positive width and height, found " + shown(r[2]) + " x " + shown(r[3]));
      if (r[0] + r[2] > 1.0 + kSnap)
        p.fail("rect", "x + width <= 1 (inside the panel area), found " + shown(r[0] + r[2]));
      if (r[1] + r[3] > 1.0 + kSnap)
        p.fail("rect", "y + height <= 1 (inside the panel area), found " + shown(r[1] + r[3]));
      PanelSlot slot{r[0], r[1], std::min(r[2], 1.0 - r[0]), std::min(r[3], 1.0 - r[1]), std::nullopt};
      if (p.has("caption")) {
        slot.caption = p.text("caption", "");
        check_placeholders(p, "caption", *slot.caption);
      }
      p.reject_unknown_keys();
      for (size_t j = 0; j < t.panels.size(); ++j) {
        const PanelSlot& q = t.panels[j];
        const double ox = std::min(slot.x + slot.width, q.x + q.width) - std::max(slot.x, q.x);
        const double oy = std::min(slot.y + slot.height, q.y + q.height) - std::max(slot.y, q.y);
        if (ox > kHairline && oy > kHairline)
          p.fail("rect", "a rect that does not overlap /panels/" + std::to_string(j) + ", found them sharing " +
                             shown(ox) + " x " + shown(oy) + " of the panel area");
      }
      t.panels.push_back(slot);
    }
  }

  // A template that cannot fit its own page is broken as written: say so now, not at draw time.
  place_page(t, t.page.width, t.page.height);
  return t;
}

PageTemplate read_layout_file(const std::string& path) {
  return parse_layout(path, read_text_file(path, Limit::kSettingsBytes));
}

PageTemplate grid_template(int rows, int columns) {
  SYNOPSIS_CHECK(rows >= 1 && columns >= 1 && rows * columns <= int_limit(Limit::kPanels));
  PageTemplate t;
  t.name = "grid-" + std::to_string(rows) + "x" + std::to_string(columns);
  t.panels = row_slots(std::vector<int>(static_cast<size_t>(rows), columns));
  return t;
}

PageTemplate scaled_template(PageTemplate t, double factor) {
  SYNOPSIS_CHECK(std::isfinite(factor) && factor > 0.0);
  const auto scale = [&](int v, int low) { return std::max(low, static_cast<int>(std::lround(v * factor))); };
  t.page.margin = scale(t.page.margin, 0);
  t.page.gutter = scale(t.page.gutter, 0);
  t.title.size *= factor;
  t.title.height = scale(t.title.height, 1);
  t.caption.size *= factor;
  t.caption.height = scale(t.caption.height, 1);
  t.border.width *= factor;
  return t;
}

std::vector<std::string> layout_names(const std::string& layout_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<std::string> names;
  if (fs::is_directory(layout_dir, ec))
    for (const fs::directory_entry& e : fs::directory_iterator(layout_dir, ec))
      if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string find_layout(const std::string& name_or_path, const std::string& layout_dir) {
  namespace fs = std::filesystem;
  const std::string& n = name_or_path;
  const bool is_path = n.find('/') != std::string::npos || (n.size() >= 5 && n.compare(n.size() - 5, 5, ".json") == 0);
  std::error_code ec;
  if (is_path) {
    if (!fs::is_regular_file(n, ec)) throw InputError(n, 0, 0, "no such layout file");
    return n;
  }
  const fs::path candidate = fs::path(layout_dir) / (n + ".json");
  if (fs::is_regular_file(candidate, ec)) return candidate.string();
  std::string list;
  for (const std::string& s : layout_names(layout_dir)) list += (list.empty() ? "" : ", ") + s;
  throw InputError("no layout named \"" + n + "\" in " + layout_dir + " (" +
                   (list.empty() ? std::string("none there") : "the layouts there: " + list) +
                   "; or give the path of a .json file)");
}

// ---- Placement --------------------------------------------------------------------------------

PagePlacement place_page(const PageTemplate& layout, int width, int height) {
  SYNOPSIS_CHECK(!layout.panels.empty());
  const int largest = int_limit(Limit::kImageSide);
  if (width < kMinPageSide || height < kMinPageSide || width > largest || height > largest)
    throw InputError(page_prefix(layout) + "a page of " + size_text(width, height) + " px: expected sides in [" +
                     std::to_string(kMinPageSide) + ", " + std::to_string(largest) + "]" +
                     (width > largest || height > largest
                          ? std::string(" (") + limit_variable(Limit::kImageSide) + " raises the largest)"
                          : ""));
  if (static_cast<std::int64_t>(width) * height > limit(Limit::kImagePixels))
    throw InputError(page_prefix(layout) + "a page of " + size_text(width, height) +
                     " px has too many pixels: " + over_limit(Limit::kImagePixels));
  const int margin = layout.page.margin;
  const double gutter = layout.page.gutter;
  const int title_height = layout.title.text.empty() ? 0 : layout.title.height;
  const bool below = layout.caption.place == LayoutCaption::Place::kBelow;
  // The panel area; may be empty or negative on a page too small, which the size check reports.
  const double area_x = margin, area_y = margin + title_height;
  const double area_w = width - 2.0 * margin, area_h = height - 2.0 * margin - title_height;

  PagePlacement out;
  out.width = width;
  out.height = height;
  if (title_height > 0) out.title = PixelRect{margin, margin, width - 2 * margin, title_height};

  EdgeSnap snap_x, snap_y;
  double need_w = 0.0, need_h = 0.0;  // the panel area each panel needs, to report a page too small
  int worst = -1, worst_min_h = 0;    // the first panel that does not fit, and its least height
  for (size_t i = 0; i < layout.panels.size(); ++i) {
    const PanelSlot& s = layout.panels[i];
    const double x0 = snap_x(s.x), x1 = snap_x(s.x + s.width);
    const double y0 = snap_y(s.y), y1 = snap_y(s.y + s.height);
    SYNOPSIS_CHECK(x1 > x0 && y1 > y0);
    // Each rect spans its fractions of the panel area widened by one gutter, less one gutter.
    const int left = pixel(area_x + x0 * (area_w + gutter)), right = pixel(area_x + x1 * (area_w + gutter) - gutter);
    const int top = pixel(area_y + y0 * (area_h + gutter)), bottom = pixel(area_y + y1 * (area_h + gutter) - gutter);

    PanelPlace p;
    p.caption_text = s.caption.value_or(layout.caption.text);
    const int band = p.caption_text.empty() ? 0 : layout.caption.height;
    p.image = PixelRect{left, top, right - left, bottom - top - (below ? band : 0)};
    if (band > 0) p.caption = PixelRect{left, below ? p.image.y + p.image.height : bottom - band, right - left, band};

    // An inside caption must fit in its image; a band below is part of the rect.
    const int min_image_h = below ? kMinPanelImage : std::max(kMinPanelImage, band);
    need_w = std::max(need_w, (kMinPanelImage + gutter) / (x1 - x0) - gutter);
    need_h = std::max(need_h, (min_image_h + (below ? band : 0) + gutter) / (y1 - y0) - gutter);
    if (worst < 0 && (p.image.width < kMinPanelImage || p.image.height < min_image_h)) {
      worst = static_cast<int>(i);
      worst_min_h = min_image_h;
    }
    out.panels.push_back(p);
  }

  if (area_w <= 0.0 || area_h <= 0.0 || worst >= 0) {
    // Rounding loses less than a pixel per edge pair, so the ceiling of what the fractions need
    // is enough; the epsilon keeps an exact need from landing a hair under.
    const auto side = [](double need, double fixed, int current) {
      const double s = std::ceil(std::min(need, 1e8) + 1e-6) + fixed;
      return std::max({current, kMinPageSide, static_cast<int>(s)});
    };
    const int need_width = side(need_w, 2.0 * margin, width),
              need_height = side(need_h, 2.0 * margin + title_height, height);
    std::string why;
    if (area_w <= 0.0 || area_h <= 0.0) {
      why = "the margins" + std::string(title_height > 0 ? " and the title" : "") + " leave no room for the panels";
    } else {
      const PanelPlace& p = out.panels[static_cast<size_t>(worst)];
      why = "panel " + std::to_string(worst + 1) + "'s image would be " +
            size_text(std::max(0, p.image.width), std::max(0, p.image.height)) + " px, at least " +
            size_text(kMinPanelImage, worst_min_h) + " needed";
    }
    throw InputError(page_prefix(layout) + "a page of " + size_text(width, height) +
                     " px is too small for the layout (" + why + "); it needs about " +
                     size_text(need_width, need_height) + " px");
  }
  return out;
}

// ---- Placeholders -----------------------------------------------------------------------------

const std::vector<std::string>& placeholder_names() {
  static const std::vector<std::string> names = {"clip", "frame", "time", "rank", "panel", "panels", "style"};
  return names;
}

namespace {

// Walks `text`, calling literal(piece) for plain text and placeholder(name) for each {name};
// returns "" or what was expected (the first problem).
template <class Literal, class Placeholder>
std::string scan(const std::string& text, Literal literal, Placeholder placeholder) {
  const auto at = [&text](size_t i) {  // 1-based position in characters (UTF-8 code points)
    size_t n = 0;
    for (size_t k = 0; k <= i; ++k) n += (static_cast<unsigned char>(text[k]) & 0xC0) != 0x80;
    return std::to_string(n);
  };
  const std::string unmatched = "balanced braces (\"{{\" and \"}}\" for literal ones), found an unmatched \"";
  size_t i = 0;
  while (i < text.size()) {
    const size_t brace = text.find_first_of("{}", i);
    literal(text.substr(i, brace == std::string::npos ? std::string::npos : brace - i));
    if (brace == std::string::npos) break;
    const char c = text[brace];
    if (brace + 1 < text.size() && text[brace + 1] == c) {  // "{{" or "}}"
      literal(std::string(1, c));
      i = brace + 2;
      continue;
    }
    if (c == '}') return unmatched + "}\" at character " + at(brace);
    const size_t close = text.find_first_of("{}", brace + 1);
    if (close == std::string::npos || text[close] != '}') return unmatched + "{\" at character " + at(brace);
    const std::string name = text.substr(brace + 1, close - brace - 1);
    const std::vector<std::string>& names = placeholder_names();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "{" : " {") + n + "}";
      return "a known placeholder (" + list + "), found \"{" + name + "}\"";
    }
    placeholder(name);
    i = close + 1;
  }
  return "";
}

}  // namespace

std::string placeholder_problem(const std::string& text) {
  return scan(
      text, [](const std::string&) {}, [](const std::string&) {});
}

std::map<std::string, std::string> placeholder_values(const PanelFacts& f) {
  char time[32];
  std::snprintf(time, sizeof time, "%.2f", f.time);
  return {{"clip", std::filesystem::path(f.clip).stem().string()},
          {"frame", std::to_string(f.frame)},
          {"time", time},
          {"rank", std::to_string(f.rank)},
          {"panel", std::to_string(f.panel)},
          {"panels", std::to_string(f.panels)},
          {"style", f.style}};
}

std::string expand_placeholders(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out;
  const std::string problem = scan(
      text, [&out](const std::string& piece) { out += piece; },
      [&out, &values](const std::string& name) {
        const auto it = values.find(name);
        SYNOPSIS_CHECK(it != values.end());
        out += it->second;
      });
  SYNOPSIS_CHECK(problem.empty());
  return out;
}

}  // namespace synopsis
