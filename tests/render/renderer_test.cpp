// The renderer on scenes small enough to predict: quads under flat light, where a surface's
// colour is exactly its base colour, so compositing, shadows and the per-pixel buffers can be
// checked against closed forms.
#include "render/renderer.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

#include "scenes.h"
#include "util/error.h"

namespace synopsis {
namespace {

using testing::quad;

constexpr int kW = 48, kH = 32;
const Eigen::Vector3f kX = Eigen::Vector3f::UnitX(), kY = Eigen::Vector3f::UnitY(), kZ = Eigen::Vector3f::UnitZ();

// No lights, no floor, ambient 1 from every direction and no occlusion within reach: every
// surface shows exactly its base colour (rim 0).
World flat_world() {
  World w;
  w.floor.enabled = false;
  w.key.colour.setZero();
  w.fill.colour.setZero();
  w.ambient.sky = w.ambient.ground = Eigen::Vector3f::Ones();
  w.ambient.occlusion_distance = 1e-6f;
  return w;
}

Instance instance(const TriangleMesh& mesh, const Eigen::Vector3f& colour, float opacity, int id) {
  Instance in;
  in.mesh = &mesh;
  in.material.base_colour = colour;
  in.material.rim = 0.0f;
  in.opacity = opacity;
  in.id = id;
  in.rank = id + 1;
  return in;
}

RenderOptions small(int spp = 4) {
  RenderOptions o;
  o.width = kW;
  o.height = kH;
  o.spp = spp;
  return o;
}

// Looking down -Z at the origin, 4 x (4 * kH / kW) units of view.
Camera front_camera() { return orthographic_camera({0, 0, 10}, {0, 0, 0}, kY, 4.0f * kH / kW); }

Eigen::Vector4f rgba(const Frame& f, int x, int y) {
  return Eigen::Map<const Eigen::Vector4f>(&f.rgba[4 * f.index(x, y)]);
}

TEST(Renderer, AGhostOverAnOpaqueQuadComposites) {
  const TriangleMesh red = quad({0, 0, 0}, 2.0f, kX, kY);
  const TriangleMesh ghost = quad({0, 0, 1}, 3.0f, kX, kY);
  World w = flat_world();
  const Eigen::Vector3f r(0.9f, 0.1f, 0.05f), g(0.2f, 0.8f, 0.3f);
  const float a = 0.3f;
  w.instances = {instance(red, r, 1.0f, 0), instance(ghost, g, a, 1)};
  const Frame f = render(w, front_camera(), small());
  const Eigen::Vector4f both = rgba(f, kW / 2, kH / 2);  // inside the red quad (2 units = 24 px wide)
  const Eigen::Vector3f expected = a * g + (1.0f - a) * r;
  EXPECT_LT((both.head<3>() - expected).norm(), 1e-5f) << both.transpose();
  EXPECT_NEAR(both.w(), 1.0f, 1e-6f);
  const Eigen::Vector4f ghost_only = rgba(f, kW / 2 + 15, kH / 2);  // 1.25 units right: ghost, no red
  EXPECT_LT((ghost_only.head<3>() - a * g).norm(), 1e-5f) << ghost_only.transpose();
  EXPECT_NEAR(ghost_only.w(), a, 1e-6f);
  const Eigen::Vector4f none = rgba(f, 0, 0);
  EXPECT_EQ(none, Eigen::Vector4f::Zero());
}

TEST(Renderer, TwoGhostLayersCompositeFrontToBack) {
  const TriangleMesh back = quad({0, 0, 0}, 2.0f, kX, kY), middle = quad({0, 0, 1}, 2.0f, kX, kY),
                     front = quad({0, 0, 2}, 2.0f, kX, kY);
  World w = flat_world();
  const Eigen::Vector3f r(0.9f, 0.1f, 0.05f), c1(0.1f, 0.2f, 0.9f), c2(0.2f, 0.8f, 0.3f);
  const float a1 = 0.4f, a2 = 0.25f;
  // Listed out of depth order: compositing follows the rays, not the list.
  w.instances = {instance(middle, c2, a2, 0), instance(back, r, 1.0f, 1), instance(front, c1, a1, 2)};
  const Frame f = render(w, front_camera(), small());
  const Eigen::Vector3f expected = a1 * c1 + (1 - a1) * a2 * c2 + (1 - a1) * (1 - a2) * r;
  EXPECT_LT((rgba(f, kW / 2, kH / 2).head<3>() - expected).norm(), 1e-5f);
  // Without the opaque quad: alpha is the coverage of the two ghosts.
  w.instances.erase(w.instances.begin() + 1);
  const Frame g = render(w, front_camera(), small());
  EXPECT_NEAR(rgba(g, kW / 2, kH / 2).w(), 1.0f - (1 - a1) * (1 - a2), 1e-6f);
}

TEST(Renderer, AClosedGhostCountsOnceNotPerFace) {
  // A closed box of opacity a in front of red: the ray crosses two of its faces, but the body
  // shows with opacity a.
  TriangleMesh box;
  testing::append(box, quad({0, 0, 1.5f}, 1.0f, kX, kY));
  testing::append(box, quad({0, 0, 0.5f}, 1.0f, -kX, kY));
  testing::append(box, quad({0.5f, 0, 1}, 1.0f, -kZ, kY));
  testing::append(box, quad({-0.5f, 0, 1}, 1.0f, kZ, kY));
  testing::append(box, quad({0, 0.5f, 1}, 1.0f, kX, -kZ));
  testing::append(box, quad({0, -0.5f, 1}, 1.0f, kX, kZ));
  const TriangleMesh red = quad({0, 0, 0}, 3.0f, kX, kY);
  World w = flat_world();
  const Eigen::Vector3f r(0.9f, 0.1f, 0.05f), g(0.2f, 0.8f, 0.3f);
  w.instances = {instance(box, g, 0.5f, 0), instance(red, r, 1.0f, 1)};
  const Frame f = render(w, front_camera(), small());
  EXPECT_LT((rgba(f, kW / 2, kH / 2).head<3>() - (0.5f * g + 0.5f * r)).norm(), 1e-5f);
}

TEST(Renderer, DesaturationGreysAGhost) {
  const TriangleMesh mesh = quad({0, 0, 0}, 2.0f, kX, kY);
  World w = flat_world();
  const Eigen::Vector3f c(0.9f, 0.2f, 0.1f);
  w.instances = {instance(mesh, c, 1.0f, 0)};
  w.instances[0].desaturation = 1.0f;
  const Frame f = render(w, front_camera(), small());
  const float grey = 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z();
  EXPECT_LT((rgba(f, kW / 2, kH / 2).head<3>() - Eigen::Vector3f::Constant(grey)).norm(), 1e-5f);
}

TEST(Renderer, BackFacesShadeLikeFrontFaces) {
  const TriangleMesh facing = quad({0, 0, 0}, 2.0f, kX, kY), away = quad({0, 0, 0}, 2.0f, -kX, kY);
  World w = flat_world();
  w.instances = {instance(facing, {0.5f, 0.6f, 0.7f}, 1.0f, 0)};
  const Frame a = render(w, front_camera(), small());
  w.instances[0].mesh = &away;
  const Frame b = render(w, front_camera(), small());
  EXPECT_LT((rgba(a, kW / 2, kH / 2) - rgba(b, kW / 2, kH / 2)).norm(), 1e-6f);
  EXPECT_LT((b.normal[b.index(kW / 2, kH / 2)] - kZ).norm(), 1e-6f);  // turned to the camera
}

// Floor lit only by a point-like key straight overhead; a horizontal ghost quad of opacity a
// floats above it. The camera looks at the floor under the quad from the side, not through it.
struct ShadowScene {
  TriangleMesh ghost = quad({0, 1, 0}, 1.0f, kX, -kZ);
  World world;
  Camera camera = orthographic_camera({0, 5, 5}, {0, 0, 0}, kY, 3.0f);
  explicit ShadowScene(float a) {
    world.floor.colour = Eigen::Vector3f::Ones();
    world.key = {kY, Eigen::Vector3f::Ones(), 0.0f, true};
    world.fill.colour.setZero();
    world.ambient.sky.setZero();
    world.ambient.ground.setZero();
    world.instances = {instance(ghost, {1, 1, 1}, a, 0)};
  }
};

TEST(Renderer, AGhostsShadowTransmitsOneMinusItsOpacity) {
  const float a = 0.35f;
  ShadowScene s(a);
  RenderOptions o = small(1);
  const Frame f = render(s.world, s.camera, o);
  const ImagePoint under = project(s.camera, {0, 0, 0}, kW, kH), beside = project(s.camera, {1.2f, 0, 0}, kW, kH);
  const Eigen::Vector4f shadow = rgba(f, static_cast<int>(under.pixel.x()), static_cast<int>(under.pixel.y()));
  const Eigen::Vector4f lit = rgba(f, static_cast<int>(beside.pixel.x()), static_cast<int>(beside.pixel.y()));
  EXPECT_NEAR(lit.x(), 1.0f, 1e-5f);
  EXPECT_NEAR(shadow.x(), 1.0f - a, 1e-5f);
  EXPECT_NEAR(shadow.w(), 1.0f, 1e-6f);
  // An opaque quad blocks the light.
  s.world.instances[0].opacity = 1.0f;
  const Frame g = render(s.world, s.camera, o);
  EXPECT_NEAR(rgba(g, static_cast<int>(under.pixel.x()), static_cast<int>(under.pixel.y())).x(), 0.0f, 1e-6f);
  // As a shadow catcher the floor is black with the shadow's strength as alpha.
  s.world.instances[0].opacity = a;
  s.world.floor.shadow_catcher = true;
  const Frame h = render(s.world, s.camera, o);
  const Eigen::Vector4f caught = rgba(h, static_cast<int>(under.pixel.x()), static_cast<int>(under.pixel.y()));
  EXPECT_NEAR(caught.w(), a, 1e-5f);
  EXPECT_NEAR(caught.x(), 0.0f, 1e-6f);
  EXPECT_NEAR(rgba(h, static_cast<int>(beside.pixel.x()), static_cast<int>(beside.pixel.y())).w(), 0.0f, 1e-6f);
}

TEST(Renderer, BuffersReportIdsRanksDepthAndEveryInstanceAlongTheCentreRay) {
  const TriangleMesh front = quad({0, 0, 2}, 1.0f, kX, kY), back = quad({0.5f, 0, 0}, 2.0f, kX, kY);
  World w = flat_world();
  w.instances = {instance(back, {1, 0, 0}, 1.0f, 7), instance(front, {0, 1, 0}, 1.0f, 3)};
  w.instances[0].rank = 2;
  w.instances[1].rank = 1;
  const Camera cam = front_camera();
  const Frame f = render(w, cam, small());
  const size_t centre = f.index(kW / 2, kH / 2);
  EXPECT_EQ(f.id[centre], 3);
  EXPECT_EQ(f.rank[centre], 1);
  EXPECT_NEAR(f.depth[centre], 8.0f, 1e-5f);  // eye at z = 10, front quad at z = 2
  EXPECT_EQ(f.mask[centre], 0b11u);           // the hidden back quad too
  EXPECT_LT((f.normal[centre] - kZ).norm(), 1e-6f);
  const size_t back_only = f.index(kW / 2 + 12, kH / 2);  // 1 unit right: only the back quad
  EXPECT_EQ(f.id[back_only], 7);
  EXPECT_EQ(f.rank[back_only], 2);
  EXPECT_NEAR(f.depth[back_only], 10.0f, 1e-5f);
  EXPECT_EQ(f.mask[back_only], 0b01u);
  const size_t empty = f.index(1, 1);
  EXPECT_EQ(f.id[empty], -1);
  EXPECT_EQ(f.rank[empty], -1);
  EXPECT_EQ(f.mask[empty], 0u);
  EXPECT_EQ(f.depth[empty], std::numeric_limits<float>::infinity());
  EXPECT_EQ(f.normal[empty], Eigen::Vector3f::Zero());
}

TEST(Renderer, PerspectiveDepthIsAlongTheViewNotTheRay) {
  const TriangleMesh wall = quad({0, 0, 0}, 20.0f, kX, kY);
  World w = flat_world();
  w.instances = {instance(wall, {1, 1, 1}, 1.0f, 0)};
  const Camera cam = perspective_camera({0, 0, 5}, {0, 0, 0}, kY, 60.0f);
  const Frame f = render(w, cam, small(1));
  for (const int x : {0, kW / 2, kW - 1}) EXPECT_NEAR(f.depth[f.index(x, 0)], 5.0f, 1e-4f);
}

TEST(Renderer, TheFloorIsOpaqueAndHasNoId) {
  World w = flat_world();
  w.floor.enabled = true;
  w.floor.colour = {0.5f, 0.5f, 0.5f};
  const Camera cam = perspective_camera({0, 2, 5}, {0, 0, 0}, kY, 60.0f);
  const Frame f = render(w, cam, small());
  const size_t bottom = f.index(kW / 2, kH - 1), top = f.index(kW / 2, 0);
  EXPECT_NEAR(f.rgba[4 * bottom + 3], 1.0f, 1e-6f);
  EXPECT_NEAR(f.rgba[4 * bottom], 0.5f, 1e-5f);  // lit by the sky alone: its colour
  EXPECT_EQ(f.id[bottom], -1);
  EXPECT_LT(f.depth[bottom], std::numeric_limits<float>::infinity());
  EXPECT_LT((f.normal[bottom] - kY).norm(), 1e-6f);
  EXPECT_EQ(f.rgba[4 * top + 3], 0.0f);  // above the horizon: background
}

TEST(Renderer, RejectsBadInput) {
  const TriangleMesh mesh = quad({0, 0, 0}, 2.0f, kX, kY);
  World w = flat_world();
  w.instances = {instance(mesh, {1, 1, 1}, 1.0f, 0)};
  RenderOptions o = small();
  o.spp = 0;
  EXPECT_THROW(render(w, front_camera(), o), InputError);
  World bad = w;
  bad.instances[0].opacity = 0.0f;
  EXPECT_THROW(render(bad, front_camera(), small()), InputError);
  bad = w;
  bad.instances[0].material.base_colour = {2, 0, 0};
  EXPECT_THROW(render(bad, front_camera(), small()), InputError);
  TriangleMesh broken = mesh;
  broken.triangles[1] = {0, 1, 9};
  bad = w;
  bad.instances[0].mesh = &broken;
  EXPECT_THROW(render(bad, front_camera(), small()), InputError);
  const TriangleMesh empty;
  bad = w;
  bad.instances[0].mesh = &empty;
  EXPECT_THROW(render(bad, front_camera(), small()), InputError);
  bad = w;
  bad.instances.assign(65, w.instances[0]);
  EXPECT_THROW(render(bad, front_camera(), small()), InputError);
}

}  // namespace
}  // namespace synopsis
