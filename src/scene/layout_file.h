// layout_file.h — comic-page layout templates as a user writes them: layout/*.json.
//
// A template says where the panels of a page go, as fractions of the page's panel area, and
// how the page around them looks (margins, gutters, title, borders, captions). Every key is
// optional except the panel arrangement (exactly one of "grid", "rows", "panels"). Unknown keys
// are errors. The format, with the defaults (layout/README.md documents it for users):
//
//   {
//     "name": "grid-2x2",                         default: the file's name without ".json"
//     "page":    {"width": 1600, "height": 900,   the default page size, pixels, 16..16384 (limits.h)
//                 "margin": 24, "gutter": 16,     around everything / between neighbouring panels
//                 "background": "#ffffff"},
//     "title":   {"text": "", "size": 32, "bold": true, "align": "centre",   "" = no title
//                 "height": 56},                  the band at the top; default round(1.75 x size)
//     "border":  {"width": 2, "colour": "#1e1e1e"},                          width 0 = none
//     "caption": {"text": "frame {frame}", "size": 18, "align": "left",     "" = none
//                 "height": 28,                   default round(1.55 x size)
//                 "place": "below"},              below: a band under the image, taken out of the
//                                                 panel's rect; inside: over the image's bottom
//     "grid":   {"rows": 2, "columns": 2}         equal panels
//     "rows":   [1, 3, 2]                         panels per row: rows of equal height, panels of
//                                                 equal width within a row
//     "panels": [{"rect": [x, y, w, h], "caption": "..."}]   fractions of the panel area in
//                                                 [0, 1]; "caption" overrides the template's text
//   }
// align: left | centre | right. The content area is the page less its margins, the panel area
// the content area less the title band. At most 64 panels; explicit panels may not overlap by
// more than a hairline (0.001 of the panel area in both directions).
//
// Placeholders, in title and caption texts: {clip} (the clip's file name without extension),
// {frame} (file frame), {time} (seconds, 2 decimals), {rank}, {panel} (1-based), {panels} (how
// many), {style}; "{{" and "}}" are literal braces. An unknown placeholder or an unmatched brace
// is an error when the file is read; the caller expands the texts at draw time.
//
// Placement (place_page): the page may be placed at another size than the template's; margins,
// gutters, bands, fonts and borders stay in pixels and only the panel rects scale, with the
// panel area (the renderer first scales those by the size ratio, scaled_template, so a page
// drawn smaller or larger keeps its look). Each rect spans its fractions of the panel area widened by one gutter, less
// one gutter: the outermost panels touch the margins exactly, neighbours are exactly one gutter apart (the gutter is
// only ever between panels), and equal fractions give equal panels, a middle one as wide as an outer one. Edges are
// computed in double and each edge is rounded, not each width, so the gutters stay exact whatever the page size.
//
// Errors: InputError naming the file and the JSON Pointer of the field (json_reader.h); a page
// too small for the layout (a panel's image under 8 px either way, or lower than its inside
// caption) names "/page" and roughly the size the layout needs. parse_layout places the template
// at its own size, so a template that cannot fit its default page is an error when it is read.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace synopsis {

// A page's sides are at least kMinPageSide and at most limits.h kImageSide pixels, its area at most
// kImagePixels; a layout has at most kPanels panels.
constexpr int kMinPageSide = 16;   // pixels
constexpr int kMinPanelImage = 8;  // pixels, either direction

// Page pixels: x from the left edge, y down from the top; illustrate's PageRect, one for one.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

enum class TextAlign { kLeft, kCentre, kRight };

// ---- The template, as read --------------------------------------------------------------------

struct LayoutPage {
  int width = 1600, height = 900;  // the default page size
  int margin = 24, gutter = 16;
  Eigen::Vector3f background = Eigen::Vector3f::Ones();  // sRGB
};

struct LayoutTitle {
  std::string text;    // "" = no title (and no band)
  double size = 32.0;  // font size, pixels
  bool bold = true;
  TextAlign align = TextAlign::kCentre;
  int height = 56;  // the band, pixels
};

struct LayoutBorder {
  double width = 2.0;                                                 // pixels; 0 = none
  Eigen::Vector3f colour = Eigen::Vector3f::Constant(0x1e / 255.0f);  // sRGB
};

struct LayoutCaption {
  enum class Place { kBelow, kInside };
  std::string text = "frame {frame}";  // "" = none
  double size = 18.0;
  TextAlign align = TextAlign::kLeft;
  int height = 28;  // below: the band under the image; inside: the box over the image's bottom
  Place place = Place::kBelow;
};

// One panel: a rect in fractions of the panel area, (0, 0) its top-left corner.
struct PanelSlot {
  double x = 0.0, y = 0.0, width = 1.0, height = 1.0;
  std::optional<std::string> caption;  // overrides the template's caption text ("" = none)
};

struct PageTemplate {
  std::string file;  // the layout file; empty for a programmatic template
  std::string name;
  LayoutPage page;
  LayoutTitle title;
  LayoutBorder border;
  LayoutCaption caption;
  std::vector<PanelSlot> panels;  // in reading order: the order poses fill them
};

PageTemplate read_layout_file(const std::string& path);
PageTemplate parse_layout(const std::string& file, const std::string& text);  // file: for messages

// rows x columns equal panels, no title, the default page, border and caption (storyboard strips
// are 1 x K). The caller keeps rows, columns >= 1 and rows x columns <= the panel limit (limits.h kPanels).
PageTemplate grid_template(int rows, int columns);

// The template with its pixel sizes (margin, gutter, bands, fonts, border) times factor > 0: a
// generated layout drawn at another size than its own keeps its proportions.
PageTemplate scaled_template(PageTemplate layout, double factor);

// A layout name ("grid-2x2") is layout_dir/NAME.json; anything with a '/' or ending in ".json"
// is a path, returned as given. Throws InputError for a name not in layout_dir, listing the
// ones that are, or for a path that does not exist.
std::string find_layout(const std::string& name_or_path, const std::string& layout_dir);

// The layout names in layout_dir (its .json files), sorted; none if it is missing.
std::vector<std::string> layout_names(const std::string& layout_dir);

// ---- Placement on a page of given pixels ------------------------------------------------------

struct PanelPlace {
  PixelRect image;           // where the panel's picture goes
  PixelRect caption;         // below: the band under the image; inside: the image's bottom strip;
                             // 0 x 0 when the panel has no caption
  std::string caption_text;  // the panel's caption, placeholders not yet expanded
};

struct PagePlacement {
  int width = 0, height = 0;
  PixelRect title;                 // the title band; 0 x 0 when there is no title
  std::vector<PanelPlace> panels;  // one per template panel, in its order
};

// Throws InputError if the page is outside kMinPageSide..kImageSide (or over kImagePixels), or too small for the
// layout (saying roughly what size it needs).
PagePlacement place_page(const PageTemplate& layout, int width, int height);

// ---- Placeholders -----------------------------------------------------------------------------

// The placeholders' names, without braces: clip, frame, time, rank, panel, panels, style.
const std::vector<std::string>& placeholder_names();

// "" if `text` is a valid title or caption, otherwise what was expected, to follow "expected "
// in a message (e.g. a --title flag checked by its caller).
std::string placeholder_problem(const std::string& text);

// What one panel shows, for its placeholders.
struct PanelFacts {
  std::string clip;   // the clip's path
  int frame = 0;      // file frame
  double time = 0.0;  // seconds
  int rank = 0;
  int panel = 0;  // 1-based
  int panels = 0;
  std::string style;
};

// The values of every placeholder, formatted as documented above.
std::map<std::string, std::string> placeholder_values(const PanelFacts& facts);

// `text` with each {name} replaced by values.at(name) and "{{", "}}" by single braces. The text
// must be valid (placeholder_problem() == "") and `values` must hold every name it uses.
std::string expand_placeholders(const std::string& text, const std::map<std::string, std::string>& values);

}  // namespace synopsis
