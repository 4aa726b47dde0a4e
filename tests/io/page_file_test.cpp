#include "io/page_file.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <vector>

#include "io/exr.h"
#include "io/srgb8.h"
#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

constexpr float kInf = std::numeric_limits<float>::infinity();

// ---- Pages made by hand

// A w x h frame of one linear premultiplied colour, every AOV constant.
Frame solid(int w, int h, std::array<float, 4> rgba, int id, float depth) {
  Frame f;
  f.width = w;
  f.height = h;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  for (size_t i = 0; i < n; ++i) f.rgba.insert(f.rgba.end(), rgba.begin(), rgba.end());
  f.depth.assign(n, depth);
  f.id.assign(n, id);
  f.rank.assign(n, id + 100);
  f.normal.assign(n, Eigen::Vector3f(0, 1, 0));
  f.mask.assign(n, std::uint64_t{1} << id);
  return f;
}

// sRGB 0.5 is linear 0.214 (IEC 61966-2-1).
const Eigen::Vector3f kBackground(0.5f, 1.0f, 0.0f);
const Eigen::Vector3f kBackgroundLinear(0.21404f, 1.0f, 0.0f);

// 20 x 10: an opaque 4 x 3 panel at (1, 1) and a half-covered 5 x 3 panel at (8, 2).
Page two_panels() {
  Page page;
  page.width = 20;
  page.height = 10;
  page.background = kBackground;
  page.panels.push_back({{1, 1, 4, 3}, solid(4, 3, {0.2f, 0.4f, 0.6f, 1.0f}, 7, 2.5f)});
  page.panels.push_back({{8, 2, 5, 3}, solid(5, 3, {0.1f, 0.05f, 0.0f, 0.5f}, 9, 4.0f)});
  return page;
}

// A plain page with nothing on it, for the marks and texts.
Page blank(int w, int h) {
  Page page;
  page.width = w;
  page.height = h;
  return page;
}

bool inside(const PageRect& r, int x, int y) { return x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height; }

// The pixels where two composed pages differ in colour.
std::vector<std::pair<int, int>> changed(const Frame& a, const Frame& b) {
  std::vector<std::pair<int, int>> out;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 4; ++c)
        if (a.rgba[4 * a.index(x, y) + static_cast<size_t>(c)] != b.rgba[4 * b.index(x, y) + static_cast<size_t>(c)]) {
          out.emplace_back(x, y);
          break;
        }
  return out;
}

struct Box {
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1, y1 = -1;
};
Box bounds(const std::vector<std::pair<int, int>>& pixels) {
  Box b;
  for (const auto& [x, y] : pixels) {
    b.x0 = std::min(b.x0, x);
    b.y0 = std::min(b.y0, y);
    b.x1 = std::max(b.x1, x);
    b.y1 = std::max(b.y1, y);
  }
  return b;
}

// ---- Composition

TEST(PageCompose, PanelsLandAtTheirRectsOverTheBackground) {
  const Page page = two_panels();
  const Frame f = compose_page(page);
  ASSERT_EQ(f.width, 20);
  ASSERT_EQ(f.height, 10);
  ASSERT_EQ(f.mask.size(), 200u);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) {
      const size_t i = f.index(x, y);
      const float* p = &f.rgba[4 * i];
      SCOPED_TRACE(::testing::Message() << "pixel " << x << ", " << y);
      if (inside(page.panels[0].rect, x, y)) {
        EXPECT_EQ(p[0], 0.2f);
        EXPECT_EQ(p[1], 0.4f);
        EXPECT_EQ(p[2], 0.6f);
        EXPECT_EQ(p[3], 1.0f);
        EXPECT_EQ(f.id[i], 7);
        EXPECT_EQ(f.rank[i], 107);
        EXPECT_EQ(f.depth[i], 2.5f);
        EXPECT_EQ(f.normal[i], Eigen::Vector3f(0, 1, 0));
        EXPECT_EQ(f.mask[i], std::uint64_t{1} << 7);
      } else if (inside(page.panels[1].rect, x, y)) {
        // Flattened over the page background: 0.1 + 0.5 x 0.214, 0.05 + 0.5 x 1, 0 + 0.5 x 0.
        EXPECT_NEAR(p[0], 0.1f + 0.5f * kBackgroundLinear[0], 1e-5);
        EXPECT_NEAR(p[1], 0.55f, 1e-6);
        EXPECT_EQ(p[2], 0.0f);
        EXPECT_EQ(p[3], 1.0f);
        EXPECT_EQ(f.id[i], 9);
        EXPECT_EQ(f.rank[i], 109);
        EXPECT_EQ(f.depth[i], 4.0f);
        EXPECT_EQ(f.mask[i], std::uint64_t{1} << 9);
      } else {
        EXPECT_NEAR(p[0], kBackgroundLinear[0], 1e-5);
        EXPECT_EQ(p[1], 1.0f);
        EXPECT_EQ(p[2], 0.0f);
        EXPECT_EQ(p[3], 1.0f);
        EXPECT_EQ(f.id[i], -1);
        EXPECT_EQ(f.rank[i], -1);
        EXPECT_EQ(f.depth[i], kInf);
        EXPECT_EQ(f.normal[i], Eigen::Vector3f::Zero());
        EXPECT_EQ(f.mask[i], 0u);
      }
    }
}

TEST(PageCompose, AlphaPageKeepsGuttersTransparentAndPanelsTheirAlpha) {
  Page page = two_panels();
  page.alpha = true;
  const Frame f = compose_page(page);
  const float* gutter = &f.rgba[4 * f.index(0, 0)];
  EXPECT_EQ(std::vector<float>(gutter, gutter + 4), (std::vector<float>{0, 0, 0, 0}));
  const float* edge = &f.rgba[4 * f.index(19, 9)];
  EXPECT_EQ(std::vector<float>(edge, edge + 4), (std::vector<float>{0, 0, 0, 0}));
  const float* half = &f.rgba[4 * f.index(10, 3)];
  EXPECT_EQ(std::vector<float>(half, half + 4), (std::vector<float>{0.1f, 0.05f, 0.0f, 0.5f}));
  EXPECT_EQ(f.id[f.index(10, 3)], 9);
  EXPECT_EQ(f.depth[f.index(0, 0)], kInf);
}

TEST(PageCompose, BorderCoversTheRectEdgeOnlyAndLeavesTheAovs) {
  Page page = blank(20, 14);
  page.panels.push_back({{4, 3, 12, 8}, solid(12, 8, {0.5f, 0.5f, 0.5f, 1.0f}, 3, 1.0f)});
  const Frame plain = compose_page(page);
  page.panels[0].border_width = 2.0;
  page.panels[0].border_colour = Eigen::Vector3f(1, 0, 0);
  const Frame framed = compose_page(page);
  // Centred on the edge, 2 pixels wide: one pixel row outside the rect and one inside, pure red.
  for (const auto& [x, y] :
       std::vector<std::pair<int, int>>{{3, 6}, {4, 6}, {15, 6}, {16, 6}, {9, 2}, {9, 3}, {9, 10}, {9, 11}}) {
    SCOPED_TRACE(::testing::Message() << "pixel " << x << ", " << y);
    const float* p = &framed.rgba[4 * framed.index(x, y)];
    EXPECT_EQ(std::vector<float>(p, p + 4), (std::vector<float>{1, 0, 0, 1}));
  }
  for (const auto& [x, y] : changed(plain, framed)) {
    const bool on_edge = (x >= 3 && x <= 16 && (y == 2 || y == 3 || y == 10 || y == 11)) ||
                         (y >= 2 && y <= 11 && (x == 3 || x == 4 || x == 15 || x == 16));
    EXPECT_TRUE(on_edge) << "pixel " << x << ", " << y;
  }
  EXPECT_EQ(framed.id, plain.id);
  EXPECT_EQ(framed.depth, plain.depth);
  EXPECT_EQ(framed.id[framed.index(4, 6)], 3);  // under the border, still the panel's
}

TEST(PageCompose, ClippedMarksAndTextsLeaveEverythingOutsideTheClipUntouched) {
  Page page = two_panels();
  const Frame plain = compose_page(page);
  const PageRect clip = page.panels[0].rect;
  PageMark diagonal;
  diagonal.points = {{0, 0}, {20, 10}};
  diagonal.width = 3.0;
  diagonal.colour = Eigen::Vector3f(0, 0, 1);
  diagonal.clip = clip;
  page.marks.push_back(diagonal);
  PageText caption;
  caption.text = "WWWW";
  caption.x = 0;
  caption.y = 4;
  caption.size = 9;
  caption.clip = clip;
  page.texts.push_back(caption);
  const auto touched = changed(plain, compose_page(page));
  EXPECT_FALSE(touched.empty());
  for (const auto& [x, y] : touched) EXPECT_TRUE(inside(clip, x, y)) << "pixel " << x << ", " << y;
}

TEST(PageCompose, MarkerIsADiscAroundItsCentreWithItsLabelInWhite) {
  Page page = blank(40, 30);
  page.background = Eigen::Vector3f(0.5f, 0.5f, 0.5f);
  const Frame plain = compose_page(page);
  PageMark marker;
  marker.kind = PageMark::Kind::kMarker;
  marker.points = {{20, 15}};
  marker.radius = 9;
  marker.colour = Eigen::Vector3f(0, 0, 1);
  page.marks.push_back(marker);
  const Frame disc = compose_page(page);
  const auto touched = changed(plain, disc);
  EXPECT_GT(touched.size(), 200u);  // pi 9^2 = 254 pixels
  for (const auto& [x, y] : touched) EXPECT_LE(std::hypot(x + 0.5 - 20, y + 0.5 - 15), 9 + 1.5) << x << ", " << y;
  // Inside, the colour itself: sRGB blue is linear blue.
  const float* centre = &disc.rgba[4 * disc.index(20, 15)];
  EXPECT_EQ(std::vector<float>(centre, centre + 4), (std::vector<float>{0, 0, 1, 1}));
  // The ring is white: on the disc's edge, right of the centre (pixel 28 is half ring), red shows.
  EXPECT_EQ(disc.rgba[4 * disc.index(26, 15)], 0.0f);
  EXPECT_GT(disc.rgba[4 * disc.index(28, 15)], 0.2f);

  page.marks[0].label = "2";
  const Frame labelled = compose_page(page);
  int white = 0;
  for (const auto& [x, y] : changed(disc, labelled)) {
    EXPECT_LE(std::hypot(x + 0.5 - 20, y + 0.5 - 15), 7.0) << x << ", " << y;  // the label stays on the disc
    white += labelled.rgba[4 * labelled.index(x, y)] > 0.9f;
  }
  EXPECT_GT(white, 5);
}

TEST(PageCompose, TranslucentMarkerBlendsInLinearLight) {
  Page page = blank(20, 20);
  page.background = Eigen::Vector3f(0, 0, 0);
  PageMark marker;
  marker.kind = PageMark::Kind::kMarker;
  marker.points = {{10, 10}};
  marker.radius = 6;
  marker.colour = Eigen::Vector3f(1, 1, 1);
  marker.opacity = 0.5;
  page.marks.push_back(marker);
  const Frame f = compose_page(page);
  // Overlay alpha 128/255 of white over black: linear 0.502, not the 0.214 of sRGB 0.5.
  EXPECT_NEAR(f.rgba[4 * f.index(10, 10)], 128.0f / 255.0f, 1e-6);
  EXPECT_EQ(f.rgba[4 * f.index(10, 10) + 3], 1.0f);
}

TEST(PageCompose, ArrowEndsInAHeadAndDashedLinesHaveGaps) {
  Page page = blank(60, 30);
  const Frame plain = compose_page(page);
  PageMark arrow;
  arrow.kind = PageMark::Kind::kArrow;
  arrow.points = {{5, 15}, {30, 15}, {50, 15}};
  arrow.width = 2.0;
  page.marks.push_back(arrow);
  const auto touched = changed(plain, compose_page(page));
  const Box all = bounds(touched);
  EXPECT_LE(all.x1, 50);  // the tip is the last point
  EXPECT_GE(all.x0, 3);
  auto rows_at = [&](int column) {
    return std::count_if(touched.begin(), touched.end(), [&](const auto& p) { return p.first == column; });
  };
  // The head is 4 x 2 + 6 = 14 long, its base at x = 36, 12.6 wide there; the line 2 wide.
  EXPECT_LE(rows_at(20), 3);
  EXPECT_GE(rows_at(38), 9);
  EXPECT_GT(rows_at(38), rows_at(47));

  Page dashed = blank(60, 30);
  PageMark line;
  line.points = {{5, 15}, {55, 15}};
  line.width = 2.0;
  line.dashed = true;
  dashed.marks.push_back(line);
  const auto dashes = changed(plain, compose_page(dashed));
  int gaps = 0;
  bool ink_before = false;
  for (int x = 5; x < 55; ++x) {
    const bool ink = std::any_of(dashes.begin(), dashes.end(), [&](const auto& p) { return p.first == x; });
    gaps += ink_before && !ink;
    ink_before = ink;
  }
  // Dashes and gaps of 6 (the round caps make it 8 of ink and 4 of gap): 4 gaps in 50 pixels.
  EXPECT_EQ(gaps, 4);
}

TEST(PageCompose, TextInksOnlyItsBoxAtTheAnchor) {
  const Page page = blank(80, 30);
  const Frame plain = compose_page(page);
  const PageText::Align aligns[3] = {PageText::Align::kLeft, PageText::Align::kCentre, PageText::Align::kRight};
  Box box[3];
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    Page with_text = page;
    PageText t;
    t.text = "Hop 1";
    t.x = 40;
    t.y = 20;
    t.size = 14;
    t.align = aligns[k];
    with_text.texts.push_back(t);
    box[k] = bounds(changed(plain, compose_page(with_text)));
    ASSERT_GE(box[k].x1, 0) << "no ink";
    // Capitals reach about 0.73 of the size above the baseline, the p's tail 0.24 below it.
    EXPECT_GE(box[k].y0, 20 - 12);
    EXPECT_LE(box[k].y0, 20 - 9);
    EXPECT_GE(box[k].y1, 20 + 2);
    EXPECT_LE(box[k].y1, 20 + 4);
  }
  const int width = box[0].x1 - box[0].x0;
  EXPECT_GT(width, 25);  // five glyphs of about 0.6 x 14
  EXPECT_LT(width, 45);
  // Left: the ink starts at the anchor (H's side bearing is about a pixel); right: it ends there.
  EXPECT_GE(box[0].x0, 40);
  EXPECT_LE(box[0].x0, 42);
  EXPECT_LE(box[2].x1, 40);
  EXPECT_GE(box[2].x1, 36);
  EXPECT_NEAR((box[1].x0 + box[1].x1) / 2.0, 40.0, 2.0);
  for (int k = 1; k < 3; ++k) EXPECT_NEAR(box[k].x1 - box[k].x0, width, 1);
}

// ---- Files

std::vector<unsigned char> png_pixels(const fs::path& path, int* channels) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  EXPECT_TRUE(in);
  if (!in) return {};
  *channels = in->spec().nchannels;
  std::vector<unsigned char> px(static_cast<size_t>(in->spec().width * in->spec().height * *channels));
  EXPECT_TRUE(in->read_image(0, 0, 0, *channels, OIIO::TypeDesc::UINT8, px.data()));
  return px;
}

// two_panels() with a border, a clipped trajectory, a marker, a title and a caption.
Page full_page() {
  Page page = two_panels();
  page.panels[0].border_width = 1.0;
  PageMark path;
  path.kind = PageMark::Kind::kArrow;
  path.points = {{1, 8}, {10, 7}, {18, 8}};
  path.width = 1.0;
  path.opacity = 0.7;
  path.dashed = true;
  path.clip = PageRect{0, 5, 20, 5};
  page.marks.push_back(path);
  PageMark marker;
  marker.kind = PageMark::Kind::kMarker;
  marker.points = {{15, 5}};
  marker.radius = 4;
  marker.colour = Eigen::Vector3f(0.9f, 0.4f, 0.1f);
  marker.label = "1";
  page.marks.push_back(marker);
  page.texts.push_back({"hop & <stop>", 10, 9, 6, true, PageText::Align::kCentre, Eigen::Vector3f(0, 0, 0), {}});
  return page;
}

const ImageMetadata kMetadata = {{"ImageDescription", "hop & <stop>"}, {"synopsis:clip", "walk.bvh"}};

TEST(PageFile, PngIsTheComposedPageIn8BitSrgb) {
  const auto dir = testing::scratch_dir("page_png");
  Page page = full_page();
  write_page(dir / "page.PNG", page, kMetadata);
  int channels = 0;
  EXPECT_EQ(png_pixels(dir / "page.PNG", &channels), srgb8_from_linear(compose_page(page).rgba, false));
  EXPECT_EQ(channels, 3);

  page.alpha = true;
  write_page(dir / "alpha.png", page, {});
  const std::vector<unsigned char> rgba = png_pixels(dir / "alpha.png", &channels);
  EXPECT_EQ(channels, 4);
  EXPECT_EQ(rgba, srgb8_from_linear(compose_page(page).rgba, true));
  EXPECT_EQ(rgba[4 * 19 + 3], 0);  // the top-right gutter
}

TEST(PageFile, ExrIsTheComposedPageWithEveryPanelsAovs) {
  const auto dir = testing::scratch_dir("page_exr");
  const Page page = full_page();
  write_page(dir / "page.exr", page, kMetadata);
  const Frame f = compose_page(page);
  const FloatImage r = read_exr(dir / "page.exr");
  ASSERT_EQ(r.width, 20);
  ASSERT_EQ(r.height, 10);
  for (const char* name : {"R", "G", "B", "A", "Z", "id", "rank", "normal.X", "normal.Y", "normal.Z"})
    ASSERT_NE(r.find(name), nullptr) << name;
  const char* colour[4] = {"R", "G", "B", "A"};
  for (size_t i = 0; i < 200; ++i) {
    for (size_t c = 0; c < 4; ++c) EXPECT_NEAR(r.find(colour[c])->values[i], f.rgba[4 * i + c], 1e-3) << i;
    EXPECT_EQ(r.find("Z")->values[i], f.depth[i]) << i;
    EXPECT_EQ(r.find("id")->values[i], static_cast<float>(f.id[i])) << i;
  }
  EXPECT_EQ(r.find("id")->values[f.index(2, 2)], 7.0f);
  EXPECT_EQ(r.find("id")->values[f.index(9, 3)], 9.0f);
  EXPECT_EQ(r.find("Z")->values[f.index(9, 3)], 4.0f);
  EXPECT_TRUE(std::isinf(r.find("Z")->values[0]));
  bool clip = false;
  for (const auto& [k, v] : r.metadata) clip |= k == "synopsis:clip" && v == "walk.bvh";
  EXPECT_TRUE(clip);
}

TEST(PageFile, PdfIsAPdfWithFixedDatesAndTheTitle) {
  const auto dir = testing::scratch_dir("page_pdf");
  write_page(dir / "page.pdf", full_page(), kMetadata);
  const std::string pdf = testing::slurp(dir / "page.pdf");
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  // cairo 1.16.0 leaves out the "D:" prefix (later versions write it); readers take both.
  for (const std::string key : {"/CreationDate (", "/ModDate ("}) {
    const size_t at = pdf.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    EXPECT_NE(pdf.substr(at + key.size(), 18).find("20000101000000"), std::string::npos) << key;
  }
  EXPECT_NE(pdf.find("/Title (hop & <stop>)"), std::string::npos);
  EXPECT_NE(pdf.find("/Creator (synopsis " SYNOPSIS_VERSION ")"), std::string::npos);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 20 10 ]"), std::string::npos);
  EXPECT_NE(pdf.find("/Subtype /Image"), std::string::npos);  // the panels
}

TEST(PageFile, SvgHasTheTitleTheSizeAndTheEmbeddedPanels) {
  const auto dir = testing::scratch_dir("page_svg");
  write_page(dir / "page.svg", full_page(), kMetadata);
  const std::string svg = testing::slurp(dir / "page.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"20px\" height=\"10px\""), std::string::npos);
  EXPECT_NE(svg.find("<title>hop &amp; &lt;stop&gt;</title>"), std::string::npos);
  EXPECT_NE(svg.find("<image"), std::string::npos);
  EXPECT_NE(svg.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  // Text stays text (selectable, searchable), at whole pixels, bold, in its colour.
  const size_t text = svg.find("<text ");
  ASSERT_NE(text, std::string::npos);
  const std::string element = svg.substr(text, svg.find("</text>", text) - text);
  EXPECT_NE(element.find("font-family=\"DejaVu Sans, sans-serif\""), std::string::npos) << element;
  EXPECT_NE(element.find("font-weight=\"bold\""), std::string::npos) << element;
  EXPECT_NE(element.find("fill=\"#000000\""), std::string::npos) << element;
  EXPECT_NE(element.find("y=\"9.00\""), std::string::npos) << element;
  EXPECT_NE(element.find(">hop &amp; &lt;stop&gt;"), std::string::npos) << element;
  // Every element opened is closed: a crude well-formedness check without an XML parser.
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '<'), std::count(svg.begin(), svg.end(), '>'));
}

TEST(PageFile, TheSamePageGivesTheSameBytesInEveryFormat) {
  const auto dir = testing::scratch_dir("page_same");
  const Page page = full_page();
  for (const char* ext : {".png", ".exr", ".pdf", ".svg"}) {
    SCOPED_TRACE(ext);
    write_page(dir / (std::string("a") + ext), page, kMetadata);
    write_page(dir / (std::string("b") + ext), page, kMetadata);
    const std::string a = testing::slurp(dir / (std::string("a") + ext));
    EXPECT_GT(a.size(), 100u);
    EXPECT_EQ(a, testing::slurp(dir / (std::string("b") + ext)));
  }
}

TEST(PageFile, OtherExtensionsAreInputErrorsAndWriteNothing) {
  const auto dir = testing::scratch_dir("page_ext");
  EXPECT_TRUE(is_page_file("p.png"));
  EXPECT_TRUE(is_page_file("p.EXR"));
  EXPECT_TRUE(is_page_file("p.Pdf"));
  EXPECT_TRUE(is_page_file("dir/p.svg"));
  EXPECT_FALSE(is_page_file("p.jpg"));
  EXPECT_FALSE(is_page_file("pdf"));
  try {
    write_page(dir / "p.jpg", full_page(), {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "p.jpg").string() + ": expected an output file ending in .png, .exr, .pdf or .svg");
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(PageFile, PanelsThatDoNotFitTheirRectsAreBugs) {
  Page page = two_panels();
  page.panels[1].rect.width = 4;  // the frame is 5 wide
  EXPECT_THROW(compose_page(page), InternalError);
  page = two_panels();
  page.panels[1].rect.x = 16;  // 16 + 5 > 20
  EXPECT_THROW(compose_page(page), InternalError);
  const auto dir = testing::scratch_dir("page_bug");
  EXPECT_THROW(write_page(dir / "p.svg", page, {}), InternalError);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace synopsis
