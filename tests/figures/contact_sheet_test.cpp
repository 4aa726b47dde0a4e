// The contact sheet: its grid for N entries, each picture in its own cell (solid-colour inputs
// make the cell's pixels say whose picture landed there), error cells, and the same bytes on
// every drawing. Also the metadata read-back the batch relies on.
#include "figures/contact_sheet.h"

#include <OpenImageIO/imageio.h>
#include <array>
#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

#include "io/png.h"
#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;
using Rgb = std::array<int, 3>;

void solid_png(const fs::path& path, int w, int h, Rgb c, const ImageMetadata& metadata = {}) {
  std::vector<std::uint8_t> pixels;
  for (int i = 0; i < w * h; ++i)
    for (int k = 0; k < 3; ++k) pixels.push_back(static_cast<std::uint8_t>(c[static_cast<size_t>(k)]));
  write_png(path, PngImage{w, h, 3, pixels}, "", metadata);
}

struct Picture {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;
  Rgb at(int x, int y) const {
    const size_t i = (static_cast<size_t>(y) * width + x) * channels;
    return {pixels[i], pixels[i + 1], pixels[i + 2]};
  }
};

Picture read(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error("cannot read " + path.string());
  Picture p{in->spec().width, in->spec().height, in->spec().nchannels, {}};
  p.pixels.resize(static_cast<size_t>(p.width) * p.height * p.channels);
  EXPECT_TRUE(in->read_image(0, 0, 0, p.channels, OIIO::TypeDesc::UINT8, p.pixels.data()));
  return p;
}

void expect_near(Rgb got, Rgb want, const std::string& what) {
  for (size_t k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1) << what << " channel " << k;
}

TEST(ContactSheet, GridHasAboutAsManyRowsAsColumns) {
  const ContactSheetOptions o;
  const std::array<std::array<int, 3>, 8> cases = {
      {{0, 1, 0}, {1, 1, 1}, {2, 2, 1}, {3, 2, 2}, {4, 2, 2}, {5, 3, 2}, {10, 4, 3}, {11, 4, 3}}};
  for (const auto& [n, columns, rows] : cases) {
    const ContactSheetLayout l = contact_sheet_layout(n, o);
    EXPECT_EQ(l.columns, columns) << n;
    EXPECT_EQ(l.rows, rows) << n;
    ASSERT_EQ(l.images.size(), static_cast<size_t>(n));
    ASSERT_EQ(l.captions.size(), static_cast<size_t>(n));
  }
  ContactSheetOptions two = o;
  two.columns = 2;
  const ContactSheetLayout l = contact_sheet_layout(5, two);
  EXPECT_EQ(l.columns, 2);
  EXPECT_EQ(l.rows, 3);
  // Left to right, then top to bottom; inside the sheet, below the title, never overlapping.
  EXPECT_EQ(l.images[0].y, l.images[1].y);
  EXPECT_LT(l.images[0].x, l.images[1].x);
  EXPECT_EQ(l.images[0].x, l.images[2].x);
  EXPECT_LT(l.images[1].y + l.images[1].height, l.images[2].y);
  for (int i = 0; i < 5; ++i) {
    const SheetBox& b = l.images[static_cast<size_t>(i)];
    const SheetBox& c = l.captions[static_cast<size_t>(i)];
    EXPECT_EQ(b.width, o.cell_width);
    EXPECT_EQ(b.height, o.cell_height);
    EXPECT_GE(b.y, l.title.y + l.title.height);
    EXPECT_EQ(c.y, b.y + b.height);
    EXPECT_LE(b.x + b.width, l.width);
    EXPECT_LE(c.y + c.height, l.height);
  }
}

TEST(ContactSheet, AHugeLibraryShrinksItsCellsToFitOrIsRefused) {
  const ContactSheetLayout l = contact_sheet_layout(20000, {});
  EXPECT_LE(l.width, kMaxSheetSide);
  EXPECT_LE(l.height, kMaxSheetSide);
  EXPECT_LT(l.cell_width, 240);
  EXPECT_NEAR(static_cast<double>(l.cell_width) / l.cell_height, 240.0 / 135.0, 0.1);
  EXPECT_THROW(contact_sheet_layout(10'000'000, {}), InputError);
}

TEST(ContactSheet, EachPictureLandsInItsCellAndErrorsAreGreyBoxes) {
  const fs::path dir = testing::scratch_dir("contact_sheet");
  const std::array<Rgb, 5> colours = {{{220, 30, 30}, {30, 160, 40}, {0, 0, 0}, {40, 60, 210}, {250, 200, 0}}};
  solid_png(dir / "wide.png", 64, 36, colours[0]);
  solid_png(dir / "tall.png", 36, 64, colours[1]);
  solid_png(dir / "square.png", 100, 100, colours[3]);
  solid_png(dir / "big.png", 960, 540, colours[4]);
  const std::vector<ContactSheetEntry> entries = {{dir / "wide.png", "a/wide.bvh", false},
                                                  {dir / "tall.png", "a/tall.bvh", false},
                                                  {{}, "broken.bvh", true},
                                                  {dir / "square.png", "b/square.amc", false},
                                                  {dir / "big.png", "big.bvh", false},
                                                  {dir / "missing.png", "gone.bvh", false}};
  ContactSheetOptions o;
  o.title = "library \u2014 6 clips";
  write_contact_sheet(dir / "sheet.png", entries, o);
  const ContactSheetLayout l = contact_sheet_layout(6, o);
  const Picture sheet = read(dir / "sheet.png");
  ASSERT_EQ(sheet.width, l.width);
  ASSERT_EQ(sheet.height, l.height);
  EXPECT_EQ(sheet.channels, 3);
  EXPECT_EQ(l.columns, 3);

  const auto centre = [&](size_t i) {
    const SheetBox& b = l.images[i];
    return sheet.at(b.x + b.width / 2, b.y + b.height / 2);
  };
  for (size_t i : {0u, 1u, 3u, 4u}) expect_near(centre(i), colours[i], "cell " + std::to_string(i));
  // Aspect kept: the wide picture fills its 16:9 box, the tall one and the square leave white
  // beside them, and nothing spills into the gutter.
  const SheetBox& wide = l.images[0];
  expect_near(sheet.at(wide.x + 1, wide.y + 1), colours[0], "wide picture's corner");
  for (size_t i : {1u, 3u}) {
    const SheetBox& b = l.images[i];
    expect_near(sheet.at(b.x + 2, b.y + b.height / 2), {255, 255, 255}, "beside picture " + std::to_string(i));
  }
  expect_near(sheet.at(wide.x + wide.width + 4, wide.y + wide.height / 2), {255, 255, 255}, "gutter");
  // The error entry and the unreadable file: grey boxes, grey to their corners.
  for (size_t i : {2u, 5u}) {
    const SheetBox& b = l.images[i];
    expect_near(sheet.at(b.x + 1, b.y + 1), {204, 204, 204}, "error cell " + std::to_string(i));
    expect_near(sheet.at(b.x + b.width - 2, b.y + b.height - 2), {204, 204, 204}, "error cell " + std::to_string(i));
  }
  // Captions put ink under every cell.
  for (size_t i = 0; i < entries.size(); ++i) {
    const SheetBox& c = l.captions[i];
    int darkest = 255;
    for (int y = c.y; y < c.y + c.height; ++y)
      for (int x = c.x; x < c.x + c.width; ++x) darkest = std::min(darkest, sheet.at(x, y)[0]);
    EXPECT_LT(darkest, 128) << "caption " << i;
  }
}

TEST(ContactSheet, ALongCaptionKeepsItsFolderAndBothEndsOfItsName) {
  const std::string name = "sub/cmu_14_06_jumping_jacks_jog_squats_side_twists_stretches.amc";
  EXPECT_EQ(contact_sheet_caption("sub/walk.bvh", 240), "sub/walk.bvh") << "a name that fits is whole";
  const std::string shown = contact_sheet_caption(name, 240);
  EXPECT_EQ(shown.rfind("sub/cmu_14_06", 0), 0u) << shown;
  EXPECT_NE(shown.find("\u2026"), std::string::npos) << shown;
  EXPECT_EQ(shown.substr(shown.size() - 4), ".amc") << shown;
  EXPECT_EQ(contact_sheet_caption("a/b/" + name.substr(4), 240).rfind("\u2026/b/cmu_", 0), 0u)
      << "deeper folders: the one holding the file";
  const std::string narrow = contact_sheet_caption(name, 60);
  EXPECT_EQ(narrow.find("sub/"), std::string::npos) << "too narrow for the folder: the name alone, " << narrow;
  EXPECT_NE(narrow.find("\u2026"), std::string::npos);
}

TEST(ContactSheet, SameEntriesGiveTheSameBytes) {
  const fs::path dir = testing::scratch_dir("contact_sheet_bytes");
  solid_png(dir / "a.png", 80, 45, {10, 120, 200});
  const std::vector<ContactSheetEntry> entries = {{dir / "a.png", "a.bvh", false}, {{}, "b.bvh", true}};
  write_contact_sheet(dir / "one.png", entries, {"lib \u2014 2 clips", 0, 120, 68});
  write_contact_sheet(dir / "two.png", entries, {"lib \u2014 2 clips", 0, 120, 68});
  const std::string one = testing::slurp(dir / "one.png");
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(one, testing::slurp(dir / "two.png"));
}

TEST(ContactSheet, AnEmptySheetHasItsTitleOnly) {
  const fs::path dir = testing::scratch_dir("contact_sheet_empty");
  write_contact_sheet(dir / "empty.png", {}, {"shard 3 of 4 \u2014 0 clips", 0, 240, 135});
  const Picture sheet = read(dir / "empty.png");
  EXPECT_EQ(sheet.width, contact_sheet_layout(0, {}).width);
  EXPECT_GT(sheet.height, 0);
}

TEST(ContactSheet, ReadsImageMetadataBack) {
  const fs::path dir = testing::scratch_dir("contact_sheet_meta");
  solid_png(dir / "m.png", 8, 8, {1, 2, 3}, {{"synopsis:settings", "{\"spp\":8}"}, {"synopsis:ranks", "[1, 2]"}});
  const auto meta = read_image_metadata(dir / "m.png");
  ASSERT_TRUE(meta);
  const auto value = [&](const std::string& key) {
    for (const auto& [k, v] : *meta)
      if (k == key) return v;
    return std::string("(none)");
  };
  EXPECT_EQ(value("synopsis:settings"), "{\"spp\":8}");
  EXPECT_EQ(value("synopsis:ranks"), "[1, 2]");
  EXPECT_EQ(value("Software"), "synopsis " SYNOPSIS_VERSION);
  EXPECT_FALSE(read_image_metadata(dir / "none.png"));
  std::ofstream(dir / "junk.png") << "not a picture";
  EXPECT_FALSE(read_image_metadata(dir / "junk.png"));
}

}  // namespace
}  // namespace synopsis
