// Every style of a bundled scene, small, against its picture in tests/golden/ within a tolerance
// that admits another CPU's rounding but not a changed picture. On failure the new picture and
// the diff are left in the build folder to look at.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "illustrate/render_job.h"
#include "io/page_file.h"
#include "test_paths.h"

namespace synopsis {
namespace {

SceneSpec small(const std::string& scene_file, const std::string& style, int width, int height, int spp) {
  SceneSpec scene = with_style(read_scene_file(testing::source_path("scenes/" + scene_file)), *find_style(style));
  scene.image.width = width;
  scene.image.height = height;
  scene.image.spp = spp;
  return scene;
}

void expect_golden(const std::string& scene_file, const std::string& style, int width, int height, int spp = 8) {
  const RenderJobResult r = run_render_job(small(scene_file, style, width, height, spp), {});
  const std::string name = style + "_" + std::filesystem::path(scene_file).stem().string() + "_" + std::to_string(width) + "x" +
                           std::to_string(height);
  write_page(name + ".png", r.page, {});
  OIIO::ImageBuf golden(testing::source_path("tests/golden/" + name + ".png")), fresh(name + ".png");
  ASSERT_TRUE(golden.read()) << "missing golden image; the new one is build/" << name << ".png";
  ASSERT_TRUE(fresh.read());
  const OIIO::ImageBufAlgo::CompareResults c = OIIO::ImageBufAlgo::compare(fresh, golden, 0.1f, 0.1f);
  EXPECT_LT(c.meanerror, 2.0 / 255.0) << "see build/" << name << ".png";
  EXPECT_LE(c.nfail, 24u) << "pixels off by more than 0.1; see build/" << name << ".png";
  if (c.meanerror >= 2.0 / 255.0 || c.nfail > 24) {
    OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(fresh, golden);
    diff = OIIO::ImageBufAlgo::mul(diff, 4.0f);
    diff.write(name + "_diff.png");
  }
}

TEST(Golden, Strobe) { expect_golden("default.json", "strobe", 240, 90); }
TEST(Golden, Plain) { expect_golden("default.json", "plain", 240, 90); }
TEST(Golden, Expanded) { expect_golden("makehuman_jumps.json", "expanded", 240, 105); }
TEST(Golden, Thumbnail) { expect_golden("default.json", "thumbnail", 160, 90); }
TEST(Golden, Strip) { expect_golden("default.json", "strip", 480, 150); }
TEST(Golden, Rows) { expect_golden("default.json", "rows", 420, 320); }
TEST(Golden, Panels) { expect_golden("default.json", "panels", 400, 300); }
TEST(Golden, Segments) { expect_golden("navigate.json", "segments", 400, 225, 4); }

// A batch draws many pages in one process: what was drawn before must not change a page (hinted
// glyphs once came out of the font caches a pixel off after a panels page's title and captions).
TEST(Golden, SegmentsDrawnAfterAPanelsPageMatchTheirGolden) {
  write_page("after_panels.png", run_render_job(small("default.json", "panels", 400, 300, 1), {}).page, {});
  expect_golden("navigate.json", "segments", 400, 225, 4);
}

}  // namespace
}  // namespace synopsis
