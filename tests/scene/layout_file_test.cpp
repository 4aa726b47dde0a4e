#include "scene/layout_file.h"

#include <filesystem>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <regex>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string error_of(const std::string& text) {
  try {
    parse_layout("layout/l.json", text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

std::string placement_error(const PageTemplate& t, int width, int height) {
  try {
    place_page(t, width, height);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

// x, y, width, height, for readable comparisons.
std::vector<int> r(const PixelRect& p) { return {p.x, p.y, p.width, p.height}; }

// The rect a panel takes on the page: its image and a caption band below it.
PixelRect whole(const PanelPlace& p) {
  PixelRect out = p.image;
  if (p.caption.height > 0 && p.caption.y >= p.image.y + p.image.height) out.height += p.caption.height;
  return out;
}

// Structural checks for any placement: panels inside the margins, no two overlapping, and any
// two neighbours exactly one gutter apart.
void expect_well_formed(const PageTemplate& t, const PagePlacement& p, const std::string& what) {
  const int m = t.page.margin, g = t.page.gutter;
  for (size_t i = 0; i < p.panels.size(); ++i) {
    const PixelRect a = whole(p.panels[i]);
    EXPECT_GE(a.x, m) << what << " panel " << i;
    EXPECT_GE(a.y, m + p.title.height) << what << " panel " << i;
    EXPECT_LE(a.x + a.width, p.width - m) << what << " panel " << i;
    EXPECT_LE(a.y + a.height, p.height - m) << what << " panel " << i;
    EXPECT_GE(p.panels[i].image.width, kMinPanelImage) << what << " panel " << i;
    EXPECT_GE(p.panels[i].image.height, kMinPanelImage) << what << " panel " << i;
    for (size_t j = i + 1; j < p.panels.size(); ++j) {
      const PixelRect b = whole(p.panels[j]);
      const bool apart_x = a.x + a.width + g <= b.x || b.x + b.width + g <= a.x;
      const bool apart_y = a.y + a.height + g <= b.y || b.y + b.height + g <= a.y;
      EXPECT_TRUE(apart_x || apart_y) << what << " panels " << i << " and " << j << " closer than the gutter";
    }
  }
}

// ---- Placement known answers ------------------------------------------------------------------

TEST(LayoutFile, AGridOnAGivenPageKnownAnswer) {
  const PageTemplate t = parse_layout("l.json", R"({"page": {"margin": 20, "gutter": 10}, "caption": {"text": ""},
                                                   "grid": {"rows": 2, "columns": 2}})");
  const PagePlacement p = place_page(t, 1000, 600);
  EXPECT_EQ(p.width, 1000);
  EXPECT_EQ(p.height, 600);
  EXPECT_EQ(r(p.title), (std::vector<int>{0, 0, 0, 0}));  // no title, no band
  ASSERT_EQ(p.panels.size(), 4u);
  // Content 960 x 560 at (20, 20); half a gutter off each interior side: 480 - 5 = 475 wide.
  EXPECT_EQ(r(p.panels[0].image), (std::vector<int>{20, 20, 475, 275}));
  EXPECT_EQ(r(p.panels[1].image), (std::vector<int>{505, 20, 475, 275}));
  EXPECT_EQ(r(p.panels[2].image), (std::vector<int>{20, 305, 475, 275}));
  EXPECT_EQ(r(p.panels[3].image), (std::vector<int>{505, 305, 475, 275}));
  for (const PanelPlace& panel : p.panels) {
    EXPECT_EQ(panel.caption.width, 0);
    EXPECT_EQ(panel.caption_text, "");
  }
}

TEST(LayoutFile, RowsOfOneThreeTwoKnownAnswer) {
  const PageTemplate t = parse_layout("l.json", R"({"page": {"margin": 20, "gutter": 10}, "caption": {"text": ""},
                                                   "rows": [1, 3, 2]})");
  const PagePlacement p = place_page(t, 1000, 620);
  ASSERT_EQ(p.panels.size(), 6u);
  // Panel area 960 x 580, widened by a gutter: 970 x 590. Row edges at 590 / 3 steps less a
  // gutter: 20..206.67, 216.67..403.33, 413.33..600, each edge rounded.
  EXPECT_EQ(r(p.panels[0].image), (std::vector<int>{20, 20, 960, 187}));
  EXPECT_EQ(r(p.panels[1].image), (std::vector<int>{20, 217, 313, 186}));
  EXPECT_EQ(r(p.panels[2].image), (std::vector<int>{343, 217, 314, 186}));  // 343.33..656.67
  EXPECT_EQ(r(p.panels[3].image), (std::vector<int>{667, 217, 313, 186}));
  EXPECT_EQ(r(p.panels[4].image), (std::vector<int>{20, 413, 475, 187}));
  EXPECT_EQ(r(p.panels[5].image), (std::vector<int>{505, 413, 475, 187}));
}

TEST(LayoutFile, NeighboursShareTheExactGutterAndTheOuterPanelsTouchTheMargins) {
  // Odd and even gutters, sizes that do not divide evenly: each edge is rounded, never a width,
  // and a middle panel is as wide as an outer one (within the pixel rounding takes).
  for (int gutter : {0, 1, 7, 10, 15}) {
    const PageTemplate t =
        parse_layout("l.json", R"({"page": {"margin": 13, "gutter": )" + std::to_string(gutter) +
                                   R"(}, "caption": {"text": ""}, "grid": {"rows": 3, "columns": 7}})");
    for (int width = 301; width <= 1700; width += 233) {
      const int height = 200 + width / 3;
      const PagePlacement p = place_page(t, width, height);
      const std::string what =
          std::to_string(width) + "x" + std::to_string(height) + " gutter " + std::to_string(gutter);
      for (int row = 0; row < 3; ++row) {
        const PixelRect first = p.panels[static_cast<size_t>(row * 7)].image,
                        last = p.panels[static_cast<size_t>(row * 7 + 6)].image;
        EXPECT_EQ(first.x, 13) << what;
        EXPECT_EQ(last.x + last.width, width - 13) << what;
        for (int c = 0; c + 1 < 7; ++c) {
          const PixelRect a = p.panels[static_cast<size_t>(row * 7 + c)].image,
                          b = p.panels[static_cast<size_t>(row * 7 + c + 1)].image;
          EXPECT_EQ(b.x - (a.x + a.width), gutter) << what << " row " << row << " column " << c;
          EXPECT_LE(std::abs(a.width - b.width), 1) << what;
        }
      }
      for (int c = 0; c < 7; ++c) {
        EXPECT_EQ(p.panels[static_cast<size_t>(c)].image.y, 13) << what;
        const PixelRect bottom = p.panels[static_cast<size_t>(14 + c)].image;
        EXPECT_EQ(bottom.y + bottom.height, height - 13) << what;
        const PixelRect a = p.panels[static_cast<size_t>(c)].image, b = p.panels[static_cast<size_t>(7 + c)].image;
        EXPECT_EQ(b.y - (a.y + a.height), gutter) << what;
      }
    }
  }
}

TEST(LayoutFile, ACaptionBandBelowComesOutOfThePanelsRect) {
  const std::string grid = R"("page": {"margin": 20, "gutter": 10}, "grid": {"rows": 2, "columns": 2})";
  const PagePlacement none =
      place_page(parse_layout("l.json", "{" + grid + R"(, "caption": {"text": ""}})"), 1000, 600);
  const PagePlacement band =
      place_page(parse_layout("l.json", "{" + grid + R"(, "caption": {"height": 40}})"), 1000, 600);
  for (size_t i = 0; i < 4; ++i) {
    const PixelRect a = none.panels[i].image, b = band.panels[i].image, c = band.panels[i].caption;
    EXPECT_EQ(b.x, a.x);
    EXPECT_EQ(b.y, a.y);
    EXPECT_EQ(b.width, a.width);
    EXPECT_EQ(b.height, a.height - 40);
    EXPECT_EQ(r(c), (std::vector<int>{a.x, b.y + b.height, a.width, 40}));  // right under the image
    EXPECT_EQ(band.panels[i].caption_text, "frame {frame}");                // the default text
  }
  // The default band: 28 px for the default 18 px font.
  const PagePlacement fallback = place_page(parse_layout("l.json", "{" + grid + "}"), 1000, 600);
  EXPECT_EQ(r(fallback.panels[0].image), (std::vector<int>{20, 20, 475, 275 - 28}));
  EXPECT_EQ(r(fallback.panels[0].caption), (std::vector<int>{20, 267, 475, 28}));
}

TEST(LayoutFile, AnInsideCaptionIsDrawnOverTheImageBottom) {
  const PageTemplate t =
      parse_layout("l.json", R"({"page": {"margin": 20, "gutter": 10}, "grid": {"rows": 2, "columns": 2},
                                                   "caption": {"place": "inside", "height": 30, "align": "right"}})");
  EXPECT_EQ(t.caption.place, LayoutCaption::Place::kInside);
  EXPECT_EQ(t.caption.align, TextAlign::kRight);
  const PagePlacement p = place_page(t, 1000, 600);
  EXPECT_EQ(r(p.panels[3].image), (std::vector<int>{505, 305, 475, 275}));  // no band taken
  EXPECT_EQ(r(p.panels[3].caption), (std::vector<int>{505, 305 + 275 - 30, 475, 30}));
}

TEST(LayoutFile, TheTitleBandSitsAtTheTopAndThePanelsShareTheRest) {
  const PageTemplate t = parse_layout("l.json", R"({"page": {"margin": 20, "gutter": 10}, "caption": {"text": ""},
                                                   "title": {"text": "{clip}"}, "grid": {"rows": 2, "columns": 1}})");
  EXPECT_EQ(t.title.height, 56);  // round(1.75 x 32)
  EXPECT_EQ(t.title.align, TextAlign::kCentre);
  EXPECT_TRUE(t.title.bold);
  const PagePlacement p = place_page(t, 1000, 656);
  EXPECT_EQ(r(p.title), (std::vector<int>{20, 20, 960, 56}));
  // Panel area 960 x 560 from y = 76.
  EXPECT_EQ(r(p.panels[0].image), (std::vector<int>{20, 76, 960, 275}));
  EXPECT_EQ(r(p.panels[1].image), (std::vector<int>{20, 361, 960, 275}));
}

TEST(LayoutFile, PanelRectsScaleWithThePageButPixelsStayPixels) {
  const PageTemplate t = read_layout_file(testing::source_path("layout/grid-2x2.json"));
  const PagePlacement a = place_page(t, 1600, 1200), b = place_page(t, 3200, 2400);
  EXPECT_EQ(r(a.title), (std::vector<int>{32, 32, 1536, 56}));
  EXPECT_EQ(r(b.title), (std::vector<int>{32, 32, 3136, 56}));  // band and margin unchanged
  EXPECT_EQ(a.panels[1].image.x - (a.panels[0].image.x + a.panels[0].image.width), 20);
  EXPECT_EQ(b.panels[1].image.x - (b.panels[0].image.x + b.panels[0].image.width), 20);
  EXPECT_EQ(b.panels[0].caption.height, 28);
  EXPECT_EQ(b.panels[0].image.width, 3136 / 2 - 10);
}

TEST(LayoutFile, ExplicitPanelsAndTheirCaptionOverrides) {
  const PageTemplate t = parse_layout("l.json", R"({"page": {"margin": 0, "gutter": 10},
      "panels": [{"rect": [0, 0, 0.5, 1], "caption": "wide {rank}"},
                 {"rect": [0.5, 0, 0.5, 0.5]},
                 {"rect": [0.5, 0.5, 0.5, 0.5], "caption": ""}]})");
  ASSERT_EQ(t.panels.size(), 3u);
  EXPECT_EQ(t.panels[0].caption, std::optional<std::string>("wide {rank}"));
  EXPECT_FALSE(t.panels[1].caption.has_value());
  const PagePlacement p = place_page(t, 1000, 600);
  EXPECT_EQ(p.panels[0].caption_text, "wide {rank}");
  EXPECT_EQ(p.panels[1].caption_text, "frame {frame}");
  EXPECT_EQ(p.panels[2].caption_text, "");
  EXPECT_EQ(r(p.panels[0].image), (std::vector<int>{0, 0, 495, 600 - 28}));
  EXPECT_EQ(r(p.panels[1].image), (std::vector<int>{505, 0, 495, 295 - 28}));
  EXPECT_EQ(r(p.panels[2].image), (std::vector<int>{505, 305, 495, 295}));  // no caption, no band
  EXPECT_EQ(p.panels[2].caption.height, 0);
  // Hand-written fractions that miss by a hairline still meet at one gutter.
  const PageTemplate thirds = parse_layout("l.json", R"({"page": {"margin": 0, "gutter": 9}, "caption": {"text": ""},
      "panels": [{"rect": [0, 0, 0.3333, 1]}, {"rect": [0.3333, 0, 0.6667, 1]}]})");
  const PagePlacement q = place_page(thirds, 901, 300);
  EXPECT_EQ(q.panels[1].image.x - (q.panels[0].image.x + q.panels[0].image.width), 9);
  EXPECT_EQ(q.panels[1].image.x + q.panels[1].image.width, 901);
}

TEST(LayoutFile, AProgrammaticGridHasNoTitleAndTheDefaults) {
  const PageTemplate t = grid_template(1, 7);
  EXPECT_EQ(t.name, "grid-1x7");
  EXPECT_TRUE(t.file.empty());
  EXPECT_TRUE(t.title.text.empty());
  EXPECT_EQ(t.border.width, 2.0);
  EXPECT_EQ(t.caption.text, "frame {frame}");
  const PagePlacement p = place_page(t, 1400, 300);
  ASSERT_EQ(p.panels.size(), 7u);
  EXPECT_EQ(p.title.height, 0);
  EXPECT_EQ(p.panels[0].image.x, 24);
  EXPECT_EQ(p.panels[6].image.x + p.panels[6].image.width, 1400 - 24);
  for (const PanelPlace& panel : p.panels) EXPECT_EQ(panel.image.height, 300 - 48 - 28);
  expect_well_formed(t, p, "grid-1x7");
  EXPECT_EQ(grid_template(9, 7).panels.size(), 63u);
  EXPECT_THROW(grid_template(13, 5), InternalError);  // 65 panels: the caller's bug
}

TEST(LayoutFile, ATooSmallPageSaysWhatItNeeds) {
  const PageTemplate t = read_layout_file(testing::source_path("layout/grid-3x2.json"));
  const std::string file = testing::source_path("layout/grid-3x2.json");
  const std::string e = placement_error(t, 80, 150);
  EXPECT_THAT(e,
              StartsWith(file + ": /page: a page of 80x150 px is too small for the layout (panel 1's image would be "));
  const std::smatch m = [&e] {
    std::smatch found;
    std::regex_search(e, found, std::regex("it needs about ([0-9]+)x([0-9]+) px$"));
    return found;
  }();
  ASSERT_EQ(m.size(), 3u) << e;
  const int need_w = std::stoi(m[1]), need_h = std::stoi(m[2]);
  // "About" is honest: the suggested size fits, and not by much (a few pixels per side).
  const PagePlacement fits = place_page(t, need_w, need_h);
  expect_well_formed(t, fits, "suggested size");
  EXPECT_THAT(placement_error(t, need_w - 4, need_h), HasSubstr("too small"));
  EXPECT_THAT(placement_error(t, need_w, need_h - 4), HasSubstr("too small"));
  // Margins and title alone overflow the page.
  EXPECT_THAT(
      placement_error(t, 60, 1600),
      HasSubstr(
          "a page of 60x1600 px is too small for the layout (the margins and the title leave no room for the panels)"));
  EXPECT_EQ(placement_error(t, 8, 1600), file + ": /page: a page of 8x1600 px: expected sides in [16, 16384]");
  // A programmatic layout is named by its name.
  EXPECT_THAT(placement_error(grid_template(1, 7), 100, 100),
              StartsWith("layout grid-1x7: a page of 100x100 px is too small"));
  // An inside caption must fit its image.
  const PageTemplate inside =
      parse_layout("l.json", R"({"page": {"margin": 0, "gutter": 0}, "grid": {"rows": 4, "columns": 1},
                                                        "caption": {"place": "inside", "height": 30}})");
  EXPECT_THAT(placement_error(inside, 100, 100), HasSubstr("panel 1's image would be 100x25 px, at least 8x30 needed"));
  EXPECT_EQ(placement_error(inside, 100, 120), "<no error>");
}

// ---- The bundled layouts ----------------------------------------------------------------------

TEST(LayoutFile, EveryBundledLayoutParsesAndPlacesAtItsSizeAndAnother) {
  const std::map<std::string, size_t> panels = {
      {"strip-4", 4}, {"strip-6", 6}, {"grid-2x2", 4}, {"grid-3x2", 6}, {"page-3rows", 6}};
  size_t found = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::source_path("layout"))) {
    if (entry.path().extension() != ".json") continue;
    ++found;
    const std::string name = entry.path().stem().string();
    const PageTemplate t = read_layout_file(entry.path().string());
    EXPECT_EQ(t.name, name);
    ASSERT_TRUE(panels.count(name)) << name << ": a bundled layout this test does not know";
    EXPECT_EQ(t.panels.size(), panels.at(name)) << name;
    const PagePlacement own = place_page(t, t.page.width, t.page.height);
    expect_well_formed(t, own, name + " at its size");
    const PagePlacement other = place_page(t, t.page.width * 3 / 4, t.page.height * 2 / 3);
    expect_well_formed(t, other, name + " smaller");
    const PagePlacement large = place_page(t, 4000, 3000);
    expect_well_formed(t, large, name + " at 4000x3000");
    EXPECT_EQ(large.title.height, own.title.height) << name;  // bands stay in pixels
  }
  EXPECT_EQ(found, panels.size());
  // page-3rows: a wide opening panel, then three, then two.
  const PageTemplate page = read_layout_file(testing::source_path("layout/page-3rows.json"));
  const PagePlacement p = place_page(page, 1200, 1600);
  EXPECT_EQ(p.panels[0].image.width, 1200 - 64);
  EXPECT_GT(p.panels[1].image.width * 3, 1200 - 64 - 2 * 20 - 3);
  EXPECT_EQ(p.panels[1].image.y, p.panels[3].image.y);
  EXPECT_EQ(p.panels[4].image.y, p.panels[5].image.y);
  EXPECT_GT(p.panels[4].image.width, p.panels[1].image.width);
}

TEST(LayoutFile, TheReadmeExampleParses) {
  // layout/README.md's full example is a working layout, not an illustration.
  const std::string readme = testing::slurp(testing::source_path("layout/README.md"));
  const size_t start = readme.find("```json\n");
  ASSERT_NE(start, std::string::npos);
  const size_t end = readme.find("```", start + 8);
  ASSERT_NE(end, std::string::npos);
  const PageTemplate t = parse_layout("README.md", readme.substr(start + 8, end - start - 8));
  EXPECT_FALSE(t.panels.empty());
  expect_well_formed(t, place_page(t, t.page.width, t.page.height), "README example");
}

TEST(LayoutFile, EveryFieldIsRead) {
  const PageTemplate t = parse_layout("dir/mine.json", R"({
    "page": {"width": 1000, "height": 800, "margin": 10, "gutter": 4, "background": "#000080"},
    "title": {"text": "{clip} · {style}", "size": 20, "bold": false, "align": "left", "height": 30},
    "border": {"width": 0, "colour": [1, 0, 0]},
    "caption": {"text": "{panel}/{panels}", "size": 12, "align": "center", "place": "inside"},
    "grid": {"columns": 3}})");
  EXPECT_EQ(t.file, "dir/mine.json");
  EXPECT_EQ(t.name, "mine");
  EXPECT_EQ(t.page.width, 1000);
  EXPECT_EQ(t.page.height, 800);
  EXPECT_EQ(t.page.margin, 10);
  EXPECT_EQ(t.page.gutter, 4);
  EXPECT_FLOAT_EQ(t.page.background.z(), 128.0f / 255.0f);
  EXPECT_EQ(t.title.text, "{clip} · {style}");
  EXPECT_EQ(t.title.size, 20.0);
  EXPECT_FALSE(t.title.bold);
  EXPECT_EQ(t.title.align, TextAlign::kLeft);
  EXPECT_EQ(t.title.height, 30);
  EXPECT_EQ(t.border.width, 0.0);
  EXPECT_EQ(t.border.colour, Eigen::Vector3f(1, 0, 0));
  EXPECT_EQ(t.caption.size, 12.0);
  EXPECT_EQ(t.caption.align, TextAlign::kCentre);  // "center" is read as "centre"
  EXPECT_EQ(t.caption.height, 19);                 // round(1.55 x 12)
  EXPECT_EQ(t.caption.place, LayoutCaption::Place::kInside);
  ASSERT_EQ(t.panels.size(), 3u);  // rows default to 1
  EXPECT_DOUBLE_EQ(t.panels[1].x, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(t.panels[1].width, 1.0 / 3.0);
  EXPECT_EQ(t.panels[2].x + t.panels[2].width, 1.0);

  const PageTemplate d = parse_layout("x.json", R"({"name": "plain", "rows": [2]})");
  const PageTemplate defaults;
  EXPECT_EQ(d.name, "plain");
  EXPECT_EQ(d.page.width, defaults.page.width);
  EXPECT_EQ(d.page.height, 900);
  EXPECT_EQ(d.page.margin, 24);
  EXPECT_EQ(d.page.gutter, 16);
  EXPECT_EQ(d.page.background, Eigen::Vector3f::Ones());
  EXPECT_EQ(d.title.text, "");
  EXPECT_EQ(d.border.width, 2.0);
  EXPECT_EQ(d.caption.text, "frame {frame}");
  EXPECT_EQ(d.caption.height, 28);
  EXPECT_EQ(d.caption.place, LayoutCaption::Place::kBelow);
}

// ---- Placeholders -----------------------------------------------------------------------------

TEST(LayoutFile, PlaceholdersExpandKnownAnswer) {
  PanelFacts f;
  f.clip = "scenes/clips/cmu_131_04_start_hop_stop.bvh";
  f.frame = 689;
  f.time = 5.7416;
  f.rank = 1;
  f.panel = 3;
  f.panels = 7;
  f.style = "panels";
  const auto values = placeholder_values(f);
  EXPECT_EQ(expand_placeholders("frame {frame} · {time} s", values), "frame 689 · 5.74 s");
  EXPECT_EQ(expand_placeholders("{clip}", values), "cmu_131_04_start_hop_stop");
  EXPECT_EQ(expand_placeholders("{panel}/{panels}: rank {rank} ({style})", values), "3/7: rank 1 (panels)");
  EXPECT_EQ(expand_placeholders("{{frame}} is {frame}", values), "{frame} is 689");
  EXPECT_EQ(expand_placeholders("}}{{", values), "}{");
  EXPECT_EQ(expand_placeholders("", values), "");
  f.time = 0.004;
  EXPECT_EQ(expand_placeholders("{time}", placeholder_values(f)), "0.00");
  EXPECT_EQ(placeholder_names().size(), values.size());
  // The caller's bug, not the user's: a value missing, or a text never checked.
  EXPECT_THROW(expand_placeholders("{frame}", {{"clip", "x"}}), InternalError);
  EXPECT_THROW(expand_placeholders("{frame", values), InternalError);
  EXPECT_EQ(placeholder_problem("frame {frame}"), "");
  EXPECT_THAT(placeholder_problem("{oops}"), HasSubstr("found \"{oops}\""));
}

// ---- Bad layouts, one by one ------------------------------------------------------------------

TEST(LayoutFile, BadLayoutsNameTheFileTheFieldAndWhatWasExpected) {
  const std::string grid = R"("grid": {"rows": 2, "columns": 2})";
  // Syntax: line and column.
  EXPECT_EQ(error_of("{\n  \"grid\": {\"rows\": 2,}\n}"),
            "layout/l.json:2:22: not valid JSON: syntax error while parsing object key - unexpected '}'; expected "
            "string literal");
  // Unknown keys, at the top and nested.
  EXPECT_EQ(error_of("{" + grid + R"(, "margin": 3})"), "layout/l.json: /margin: unknown key");
  EXPECT_EQ(error_of("{" + grid + R"(, "page": {"colour": "#ffffff"}})"), "layout/l.json: /page/colour: unknown key");
  EXPECT_EQ(error_of(R"({"grid": {"rows": 2, "cols": 2}})"), "layout/l.json: /grid/cols: unknown key");
  EXPECT_EQ(error_of(R"({"panels": [{"rect": [0, 0, 1, 1], "text": "x"}]})"),
            "layout/l.json: /panels/0/text: unknown key");
  // The arrangement: missing, misspelt, twice.
  EXPECT_EQ(error_of("{}"), "layout/l.json: expected a panel arrangement: one of \"grid\", \"rows\" or \"panels\"");
  EXPECT_EQ(error_of(R"({"panel": [{"rect": [0, 0, 1, 1]}]})"), "layout/l.json: /panel: unknown key");
  EXPECT_EQ(error_of("{" + grid + R"(, "rows": [1, 2]})"),
            "layout/l.json: /rows: expected one panel arrangement only, found both \"grid\" and \"rows\"");
  EXPECT_EQ(error_of(R"({"rows": [1], "panels": []})"),
            "layout/l.json: /panels: expected one panel arrangement only, found both \"rows\" and \"panels\"");
  // Rows and columns, at least one panel.
  EXPECT_EQ(error_of(R"({"grid": {"rows": 0, "columns": 2}})"),
            "layout/l.json: /grid/rows: expected a whole number in [1, 1048576]");
  EXPECT_EQ(error_of(R"({"rows": [2, 0]})"),
            "layout/l.json: /rows: expected an array of whole numbers in [1, 1048576]");
  EXPECT_EQ(error_of(R"({"rows": []})"),
            "layout/l.json: /rows: expected the panels of each row, e.g. [1, 3, 2], found []");
  EXPECT_EQ(error_of(R"({"panels": []})"), "layout/l.json: /panels: expected at least one panel, found []");
  // Rects: outside [0, 1], not 4 numbers, empty, past the edge.
  EXPECT_EQ(error_of(R"({"panels": [{"rect": [-0.1, 0, 0.5, 1]}]})"),
            "layout/l.json: /panels/0/rect: expected an array of numbers in [0, 1]");
  EXPECT_EQ(error_of(R"({"panels": [{"rect": [0, 0, 0.5, 1.5]}]})"),
            "layout/l.json: /panels/0/rect: expected an array of numbers in [0, 1]");
  EXPECT_EQ(error_of(R"({"panels": [{"rect": [0, 0, 1]}]})"),
            "layout/l.json: /panels/0/rect: expected [x, y, width, height]: 4 fractions of the panel area");
  EXPECT_EQ(error_of(R"({"panels": [{"caption": "x"}]})"),
            "layout/l.json: /panels/0/rect: expected [x, y, width, height]: 4 fractions of the panel area");
  EXPECT_EQ(error_of(R"({"panels": [{"rect": [0, 0, 0, 1]}]})"),
            "layout/l.json: /panels/0/rect: expected a positive width and height, found 0 x 1");
  EXPECT_EQ(error_of(R"({"panels": [{"rect": [0, 0, 0.5, 1]}, {"rect": [0.5, 0, 0.6, 1]}]})"),
            "layout/l.json: /panels/1/rect: expected x + width <= 1 (inside the panel area), found 1.1");
  EXPECT_EQ(error_of(R"({"panels": [{"rect": [0, 0.7, 1, 0.5]}]})"),
            "layout/l.json: /panels/0/rect: expected y + height <= 1 (inside the panel area), found 1.2");
  // Overlapping panels; a hairline is allowed.
  EXPECT_EQ(
      error_of(R"({"panels": [{"rect": [0, 0, 0.6, 1]}, {"rect": [0, 0, 1, 0.1]}, {"rect": [0.5, 0.2, 0.5, 0.8]}]})"),
      "layout/l.json: /panels/1/rect: expected a rect that does not overlap /panels/0, found them sharing 0.6 x 0.1 of "
      "the panel area");
  EXPECT_EQ(error_of(R"({"panels": [{"rect": [0, 0, 0.6, 0.5]}, {"rect": [0.5, 0, 0.5, 1]}]})"),
            "layout/l.json: /panels/1/rect: expected a rect that does not overlap /panels/0, found them sharing 0.1 x "
            "0.5 of the panel area");
  EXPECT_EQ(error_of(R"({"panels": [{"rect": [0, 0, 0.5005, 1]}, {"rect": [0.5, 0, 0.5, 1]}]})"), "<no error>");
  // 65 panels, each way of writing them.
  EXPECT_EQ(error_of(R"({"grid": {"rows": 5, "columns": 13}})"),
            "layout/l.json: /grid/columns: expected at most 64 panels (SYNOPSIS_MAX_PANELS raises it), found 5 x 13");
  EXPECT_EQ(error_of(R"({"rows": [60, 5]})"),
            "layout/l.json: /rows: expected at most 64 panels (SYNOPSIS_MAX_PANELS raises it), found 65");
  std::string many = R"({"page": {"width": 16384, "gutter": 0, "margin": 0}, "caption": {"text": ""}, "panels": [)";
  for (int i = 0; i < 65; ++i)
    many += (i ? ", " : "") + std::string(R"({"rect": [)") + std::to_string(i / 65.0) + ", 0, 0.015, 1]}";
  EXPECT_EQ(error_of(many + "]}"),
            "layout/l.json: /panels: expected at most 64 panels (SYNOPSIS_MAX_PANELS raises it), found 65");
  EXPECT_EQ(error_of(R"({"grid": {"rows": 8, "columns": 8}})"), "<no error>");  // 64 is fine
  // Placeholders: unknown, unmatched either way, where they are written.
  EXPECT_EQ(error_of("{" + grid + R"(, "caption": {"text": "frame {fram}"}})"),
            "layout/l.json: /caption/text: expected a known placeholder ({clip} {frame} {time} {rank} {panel} {panels} "
            "{style}), "
            "found \"{fram}\"");
  EXPECT_EQ(error_of(R"({"panels": [{"rect": [0, 0, 1, 0.5]}, {"rect": [0, 0.5, 1, 0.5], "caption": "{}"}]})"),
            "layout/l.json: /panels/1/caption: expected a known placeholder ({clip} {frame} {time} {rank} {panel} "
            "{panels} {style}), "
            "found \"{}\"");
  EXPECT_EQ(error_of("{" + grid + R"(, "title": {"text": "{clip"}})"),
            "layout/l.json: /title/text: expected balanced braces (\"{{\" and \"}}\" for literal ones), found an "
            "unmatched \"{\" at character 1");
  EXPECT_EQ(error_of("{" + grid + R"(, "title": {"text": "a } b"}})"),
            "layout/l.json: /title/text: expected balanced braces (\"{{\" and \"}}\" for literal ones), found an "
            "unmatched \"}\" at character 3");
  EXPECT_EQ(error_of("{" + grid + R"(, "caption": {"text": "· {time {frame}"}})"),  // counted in characters, not bytes
            "layout/l.json: /caption/text: expected balanced braces (\"{{\" and \"}}\" for literal ones), found an "
            "unmatched \"{\" at character 3");
  // Values out of range, of the wrong kind, bands lower than their font.
  EXPECT_EQ(error_of("{" + grid + R"(, "page": {"width": 15}})"),
            "layout/l.json: /page/width: expected a whole number in [16, 16384]");
  EXPECT_EQ(error_of("{" + grid + R"(, "page": {"margin": -1}})"),
            "layout/l.json: /page/margin: expected a whole number in [0, 16384]");
  EXPECT_EQ(error_of("{" + grid + R"(, "caption": {"text": 3}})"), "layout/l.json: /caption/text: expected a string");
  EXPECT_EQ(error_of("{" + grid + R"(, "caption": {"place": "above"}})"),
            "layout/l.json: /caption/place: expected one of below|inside, found \"above\"");
  EXPECT_EQ(error_of("{" + grid + R"(, "title": {"align": "middle"}})"),
            "layout/l.json: /title/align: expected one of left|centre|center|right, found \"middle\"");
  EXPECT_EQ(error_of("{" + grid + R"(, "title": {"size": 40, "height": 30}})"),
            "layout/l.json: /title/height: expected at least the font size (40), found 30");
  EXPECT_EQ(error_of("{" + grid + R"(, "border": {"colour": "black"}})"),
            "layout/l.json: /border/colour: expected a colour \"#RRGGBB\" or [r, g, b] in [0, 1]");
  // A layout that cannot fit its own default page fails when read, naming /page.
  EXPECT_THAT(
      error_of(R"({"page": {"width": 200, "height": 100}, "grid": {"rows": 2, "columns": 8}})"),
      StartsWith("layout/l.json: /page: a page of 200x100 px is too small for the layout (panel 1's image would be "));
}

TEST(LayoutFile, AMissingFileIsAnInputError) { EXPECT_THROW(read_layout_file("/nonexistent/layout.json"), InputError); }

// ---- Finding a layout by name -----------------------------------------------------------------

TEST(LayoutFile, ANameIsLookedUpInTheLayoutFolder) {
  const std::string dir = testing::source_path("layout");
  EXPECT_EQ(find_layout("grid-2x2", dir), (std::filesystem::path(dir) / "grid-2x2.json").string());
  EXPECT_EQ(read_layout_file(find_layout("strip-4", dir)).panels.size(), 4u);
  // A path is a path, wherever it points.
  const std::string path = dir + "/strip-6.json";
  EXPECT_EQ(find_layout(path, "/nowhere"), path);
  const std::filesystem::path scratch = testing::scratch_dir("layout_find");
  const std::string mine = (scratch / "mine.json").string();
  std::ofstream(mine) << R"({"rows": [2]})";
  EXPECT_EQ(find_layout(mine, "/nowhere"), mine);
  EXPECT_EQ(read_layout_file(find_layout(mine, dir)).name, "mine");
  EXPECT_EQ(find_layout("mine", scratch.string()), mine);  // any folder the caller names
  // Not found: a path names itself, a name lists what there is.
  EXPECT_THROW(find_layout("mine.json", dir), InputError);  // ".json": a path, and not in the working folder
  EXPECT_EQ(
      [&] {
        try {
          find_layout("grid-9x9", dir);
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string("<no error>");
      }(),
      "no layout named \"grid-9x9\" in " + dir +
          " (the layouts there: grid-2x2, grid-3x2, page-3rows, strip-4, strip-6; or give the path of a .json file)");
  EXPECT_THROW(find_layout("grid-2x2", (scratch / "empty").string()), InputError);
  std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace synopsis
