// Every style of a bundled scene, small, against its picture in tests/golden/, pixel for pixel:
// with the portable kernels (render/renderer.h Kernels) a picture is the same bytes on every CPU
// with AVX2. On failure the new picture and the diff (x 4) are left in the build folder to look
// at; SYNOPSIS_UPDATE_GOLDEN=1 writes the new pictures over the goldens instead.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>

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
  const std::string name = style + "_" + std::filesystem::path(scene_file).stem().string() + "_" +
                           std::to_string(width) + "x" + std::to_string(height);
  write_page(name + ".png", r.page, {});
  const std::string golden_path = testing::source_path("tests/golden/" + name + ".png");
  if (std::getenv("SYNOPSIS_UPDATE_GOLDEN"))
    std::filesystem::copy_file(name + ".png", golden_path, std::filesystem::copy_options::overwrite_existing);
  OIIO::ImageBuf golden(golden_path), fresh(name + ".png");
  ASSERT_TRUE(golden.read()) << "missing golden image; the new one is build/" << name << ".png";
  ASSERT_TRUE(fresh.read());
  const OIIO::ImageBufAlgo::CompareResults c = OIIO::ImageBufAlgo::compare(fresh, golden, 0.0f, 0.0f);
  EXPECT_EQ(c.nfail, 0u) << c.nfail << " pixels differ, by at most " << c.maxerror * 255 << " levels; see build/"
                         << name << ".png";
  if (c.nfail > 0) {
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
TEST(Golden, AutoLaysOutAJumpOnTheSpot) { expect_golden("in_place.json", "auto", 320, 0); }
TEST(Golden, AutoOnAZUpSkeletonOfAnotherConvention) { expect_golden("other_skeleton.json", "auto", 320, 0); }
TEST(Golden, Segments) { expect_golden("navigate.json", "segments", 400, 225, 4); }

// A batch draws many pages in one process: what was drawn before must not change a page (hinted
// glyphs once came out of the font caches a pixel off after a panels page's title and captions).
TEST(Golden, SegmentsDrawnAfterAPanelsPageMatchTheirGolden) {
  write_page("after_panels.png", run_render_job(small("default.json", "panels", 400, 300, 1), {}).page, {});
  expect_golden("navigate.json", "segments", 400, 225, 4);
}

}  // namespace
}  // namespace synopsis
