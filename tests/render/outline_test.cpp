#include <cmath>
#include <gtest/gtest.h>

#include "render/renderer.h"
#include "scenes.h"

namespace synopsis {
namespace {

const Eigen::Vector3f kX = Eigen::Vector3f::UnitX(), kY = Eigen::Vector3f::UnitY();

struct QuadScene {
  TriangleMesh square = testing::quad({0, 0, 0}, 2.0f, kX, kY);
  World world;
  Camera camera = orthographic_camera({0.013f, 0.007f, 5}, {0.013f, 0.007f, 0}, kY, 3.0f);  // 20 px a unit
  RenderOptions options;
  QuadScene() {
    world.floor.enabled = false;
    Instance in;
    in.mesh = &square;
    in.material.outline = 2.0f;
    world.instances = {in};
    options.width = 80;
    options.height = 60;
    options.spp = 4;
  }
  float alpha(const Frame& f, int x, int y) const { return f.rgba[4 * f.index(x, y) + 3]; }
};

TEST(Outline, InksTheSilhouetteAtTheMaterialsWidthAndLeavesTheRest) {
  QuadScene s;
  const Frame plain = render(s.world, s.camera, s.options);
  s.options.outline = true;
  const Frame inked = render(s.world, s.camera, s.options);
  // The square spans x in [20, 60) px. Its left edge at x = 20 - 0.26 px; a 2 px line covers
  // about 1 px either side.
  const int y = 30;
  EXPECT_EQ(s.alpha(plain, 18, y), 0.0f);
  EXPECT_GT(s.alpha(inked, 19, y), 0.5f);  // outside the square, under the line
  EXPECT_EQ(s.alpha(inked, 16, y), 0.0f);  // beyond the line
  EXPECT_LT(inked.rgba[4 * inked.index(20, y)], 0.35f * plain.rgba[4 * plain.index(30, y)]);  // dark ink on the edge
  for (int x = 24; x < 56; ++x)  // the inside, away from the line, is untouched
    for (int c = 0; c < 4; ++c) EXPECT_EQ(inked.rgba[4 * inked.index(x, y) + c], plain.rgba[4 * plain.index(x, y) + c]);
  EXPECT_GT(inked.stats.probe_rays, plain.stats.probe_rays);
}

TEST(Outline, LinesAreAntiAliased) {
  // Along a slanted edge, the ink's alpha across the line takes intermediate values.
  QuadScene s;
  s.square = testing::quad({0, 0, 0}, 2.0f, Eigen::Vector3f(0.96f, 0.28f, 0.0f), Eigen::Vector3f(-0.28f, 0.96f, 0.0f));
  s.options.outline = true;
  const Frame f = render(s.world, s.camera, s.options);
  int partial = 0;
  for (int y = 10; y < 50; ++y)
    for (int x = 0; x < 30; ++x) {
      const float a = s.alpha(f, x, y);
      partial += a > 0.05f && a < 0.95f;
    }
  EXPECT_GT(partial, 20);
}

TEST(Outline, AZeroWidthDrawsNothing) {
  QuadScene s;
  s.world.instances[0].material.outline = 0.0f;
  const Frame plain = render(s.world, s.camera, s.options);
  s.options.outline = true;
  const Frame inked = render(s.world, s.camera, s.options);
  EXPECT_EQ(plain.rgba, inked.rgba);
}

TEST(Outline, AnOpaquePoseBehindAGhostKeepsItsLineWeakened) {
  // A ghost square covers the opaque square's left edge: the edge is still inked, at the
  // ghost's transmittance.
  QuadScene s;
  const TriangleMesh veil = testing::quad({-1.0f, 0, 1}, 1.0f, kX, kY);  // x in [-1.5, -0.5]
  Instance ghost;
  ghost.mesh = &veil;
  ghost.opacity = 0.4f;
  ghost.material.outline = 0.0f;  // only the opaque square's line
  s.world.instances.push_back(ghost);
  s.options.outline = true;
  const Frame inked = render(s.world, s.camera, s.options);
  s.options.outline = false;
  const Frame plain = render(s.world, s.camera, s.options);
  const int x = 20, y = 30;  // on the opaque square's left edge, under the ghost
  const float lum_inked = inked.rgba[4 * inked.index(x, y) + 1], lum_plain = plain.rgba[4 * plain.index(x, y) + 1];
  EXPECT_LT(lum_inked, 0.75f * lum_plain);
  EXPECT_GT(lum_inked, 0.2f * lum_plain);  // weaker than full ink
}

}  // namespace
}  // namespace synopsis
