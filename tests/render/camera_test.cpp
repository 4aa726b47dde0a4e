#include "render/camera.h"

#include <gtest/gtest.h>

#include "util/error.h"

namespace synopsis {
namespace {

TEST(Camera, PerspectiveProjectsKnownPoints) {
  // Looking down -Z, 90 degrees vertically, 200 x 100: the image plane at distance 1 spans
  // y in [-1, 1] and x in [-2, 2].
  const Camera c = perspective_camera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0f);
  const ImagePoint centre = project(c, {0, 0, -1}, 200, 100);
  EXPECT_NEAR(centre.pixel.x(), 100.0f, 1e-4f);
  EXPECT_NEAR(centre.pixel.y(), 50.0f, 1e-4f);
  EXPECT_NEAR(centre.depth, 1.0f, 1e-6f);
  const ImagePoint right = project(c, {1, 0, -1}, 200, 100);
  EXPECT_NEAR(right.pixel.x(), 150.0f, 1e-4f);
  const ImagePoint top = project(c, {0, 2, -2}, 200, 100);  // on the top edge, twice as far
  EXPECT_NEAR(top.pixel.y(), 0.0f, 1e-4f);
  EXPECT_NEAR(top.depth, 2.0f, 1e-6f);
  const ImagePoint corner = project(c, {-6, -3, -3}, 200, 100);  // bottom-left corner
  EXPECT_NEAR(corner.pixel.x(), 0.0f, 1e-3f);
  EXPECT_NEAR(corner.pixel.y(), 100.0f, 1e-3f);
}

TEST(Camera, OrthographicProjectsKnownPoints) {
  const Camera c = orthographic_camera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 2.0f);  // 2 high, 4 wide
  const ImagePoint p = project(c, {1, 0.5f, -5}, 200, 100);
  EXPECT_NEAR(p.pixel.x(), 150.0f, 1e-4f);
  EXPECT_NEAR(p.pixel.y(), 25.0f, 1e-4f);
  EXPECT_NEAR(p.depth, 10.0f, 1e-5f);
  // Depth does not change where a point lands.
  const ImagePoint q = project(c, {1, 0.5f, 3}, 200, 100);
  EXPECT_NEAR(q.pixel.x(), 150.0f, 1e-4f);
  EXPECT_NEAR(q.depth, 2.0f, 1e-5f);
}

TEST(Camera, APixelSpansWhatMovesAPointByOnePixel) {
  const Camera persp = perspective_camera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0f);
  EXPECT_NEAR(pixel_size(persp, 5.0f, 100), 0.1f, 1e-6f);  // 2 x 5 x tan 45 over 100 rows
  const ImagePoint a = project(persp, {0, 0, -5}, 200, 100),
                   b = project(persp, {pixel_size(persp, 5.0f, 100), 0, -5}, 200, 100);
  EXPECT_NEAR(b.pixel.x() - a.pixel.x(), 1.0f, 1e-4f);
  const Camera ortho = orthographic_camera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 4.0f);
  EXPECT_NEAR(pixel_size(ortho, 1.0f, 200), 0.02f, 1e-7f);
  EXPECT_EQ(pixel_size(ortho, 1.0f, 200), pixel_size(ortho, 9.0f, 200)) << "orthographic: any depth";
}

TEST(Camera, RaysGoThroughTheirProjections) {
  for (const Camera& c : {perspective_camera({1, 2, 3}, {-2, 0.5f, -1}, {0, 1, 0}, 35.0f),
                          orthographic_camera({1, 2, 3}, {-2, 0.5f, -1}, {0, 1, 0}, 3.0f)}) {
    const Eigen::Vector3f p(-1.3f, 0.7f, -0.4f);
    const ImagePoint ip = project(c, p, 320, 180);
    const CameraRay ray = camera_ray(c, ip.pixel.x(), ip.pixel.y(), 320, 180);
    EXPECT_NEAR(ray.direction.norm(), 1.0f, 1e-6f);
    const float t = (p - ray.origin).dot(ray.direction);
    EXPECT_LT((ray.origin + t * ray.direction - p).norm(), 1e-4f);
    EXPECT_NEAR(t * ray.direction.dot(c.forward), ip.depth, 1e-4f);
    const CameraRay again = CameraRays(c, 320, 180)(ip.pixel.x(), ip.pixel.y());
    EXPECT_LT((again.direction - ray.direction).norm(), 1e-6f);
  }
}

TEST(Camera, FrameIsRightHandedAndUpright) {
  const Camera c = perspective_camera({0, 1, 5}, {0, 1, 0}, {0, 1, 0}, 40.0f);
  EXPECT_LT((c.right() - Eigen::Vector3f::UnitX()).norm(), 1e-6f);  // looking down -Z: +X is right
  EXPECT_LT((c.up - Eigen::Vector3f::UnitY()).norm(), 1e-6f);
}

TEST(Camera, RejectsDegenerateInput) {
  EXPECT_THROW(perspective_camera({0, 0, 0}, {0, 0, 0}, {0, 1, 0}, 40.0f), InputError);
  EXPECT_THROW(perspective_camera({0, 0, 0}, {0, 1, 0}, {0, 1, 0}, 40.0f), InputError);  // up along the view
  EXPECT_THROW(perspective_camera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 180.0f), InputError);
  EXPECT_THROW(orthographic_camera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 0.0f), InputError);
  Camera bad;
  bad.forward = {0, 0, -2};
  EXPECT_THROW(validate(bad), InputError);
}

}  // namespace
}  // namespace synopsis
