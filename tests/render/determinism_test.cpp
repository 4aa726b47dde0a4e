// The same scene gives the same bytes: whatever the thread count, whichever Renderer (fresh or
// reused after other scenes), and on scenes full of exact ties (rays through shared edges).
#include <cstring>
#include <gtest/gtest.h>

#include "render/renderer.h"
#include "scenes.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_same(const Frame& a, const Frame& b) {
  EXPECT_TRUE(same_bytes(a.rgba, b.rgba));
  EXPECT_TRUE(same_bytes(a.depth, b.depth));
  EXPECT_TRUE(same_bytes(a.id, b.id));
  EXPECT_TRUE(same_bytes(a.rank, b.rank));
  EXPECT_TRUE(same_bytes(a.normal, b.normal));
  EXPECT_TRUE(same_bytes(a.mask, b.mask));
}

// Two low-detail figures, one a ghost, on the floor, every feature on.
struct SmallScene {
  TriangleMesh a = testing::figure(0.0f, 0.0f, 0.3f, 0.3f), b = testing::figure(0.5f, 0.1f, 1.9f, 0.3f);
  World world;
  Camera camera = perspective_camera({0.3f, 1.2f, 4.0f}, {0.3f, 0.8f, 0.0f}, {0, 1, 0}, 40.0f);
  RenderOptions options;
  SmallScene() {
    Instance ia, ib;
    ia.mesh = &a;
    ib.mesh = &b;
    ib.opacity = 0.4f;
    ib.desaturation = 0.6f;
    ib.id = 1;
    world.instances = {ia, ib};
    place_studio_lights(world, camera);
    options.width = 64;
    options.height = 48;
    options.spp = 8;
    options.outline = true;
  }
};

TEST(Determinism, OneAndTwoThreadsGiveTheSameBytes) {
  const SmallScene s;
  set_thread_count(1);
  const Frame one = render(s.world, s.camera, s.options);
  set_thread_count(2);
  const Frame two = render(s.world, s.camera, s.options);
  set_thread_count(0);
  expect_same(one, two);
  EXPECT_EQ(one.stats.rays(), two.stats.rays());
  EXPECT_GT(one.stats.continuation_rays, 0);
  EXPECT_GT(one.stats.shadow_rays, 0);
}

TEST(Determinism, AReusedRendererMatchesAFreshOne) {
  SmallScene s;
  Renderer reused;
  reused.render(s.world, s.camera, s.options);
  // Re-pose a mesh in place (same counts: vertices copied, tree rebuilt) and change a ghost.
  const TriangleMesh before = s.a;
  s.a = testing::figure(0.1f, 0.0f, 1.0f, 0.3f);
  s.world.instances[1].opacity = 1.0f;
  const Frame updated = reused.render(s.world, s.camera, s.options);
  expect_same(updated, render(s.world, s.camera, s.options));
  s.a = before;
  s.world.instances[1].opacity = 0.4f;
  expect_same(reused.render(s.world, s.camera, s.options), render(s.world, s.camera, s.options));
}

TEST(Determinism, ExactEdgeHitsResolveTheSameWay) {
  // A grid of quads whose diagonals and shared edges pass exactly through pixel centres of an
  // orthographic view: every such ray has two triangles at the same distance.
  TriangleMesh grid;
  for (int i = -4; i < 4; ++i)
    for (int j = -3; j < 3; ++j)
      testing::append(grid, testing::quad({static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f, 0.0f}, 1.0f,
                                          Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY()));
  World w;
  w.floor.enabled = false;
  Instance in;
  in.mesh = &grid;
  w.instances = {in};
  const Camera cam = orthographic_camera({0.03125f, 0.03125f, 5.0f}, {0.03125f, 0.03125f, 0.0f}, {0, 1, 0}, 6.0f);
  RenderOptions o;
  o.width = 128;
  o.height = 96;
  o.spp = 4;
  o.outline = true;
  set_thread_count(1);
  const Frame one = render(w, cam, o);
  set_thread_count(2);
  const Frame two = render(w, cam, o);
  set_thread_count(0);
  expect_same(one, two);
  expect_same(one, render(w, cam, o));
}

}  // namespace
}  // namespace synopsis
