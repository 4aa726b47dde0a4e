#include "render/framing.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "util/error.h"

namespace synopsis {
namespace {

constexpr int kW = 640, kH = 360;

// A cloud of points shaped like a few people spread along `axis` (unit, horizontal), and the
// root path through them in time order.
FramingRequest walk(const Eigen::Vector3f& axis, float length, Camera::Projection projection, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  FramingRequest r;
  const Eigen::Vector3f side = Eigen::Vector3f::UnitY().cross(axis);
  for (int i = 0; i <= 10; ++i) {
    const Eigen::Vector3f root = (length * static_cast<float>(i) / 10.0f) * axis + Eigen::Vector3f(0.0f, 0.9f, 0.0f);
    r.trajectory.push_back(root);
    for (int k = 0; k < 200; ++k)
      r.points.push_back(root + 0.3f * u(rng) * axis + 0.2f * u(rng) * side +
                         Eigen::Vector3f(0.0f, 0.9f * u(rng), 0.0f));
  }
  r.aspect = static_cast<float>(kW) / kH;
  r.projection = projection;
  return r;
}

struct Extent {
  float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
};

Extent extent(const Framing& f, const FramingRequest& r) {
  Extent e;
  for (const auto& p : r.points) {
    const ImagePoint ip = project(f.camera, p, kW, kH);
    EXPECT_GT(ip.depth, 0.0f);
    e.x0 = std::min(e.x0, ip.pixel.x());
    e.x1 = std::max(e.x1, ip.pixel.x());
    e.y0 = std::min(e.y0, ip.pixel.y());
    e.y1 = std::max(e.y1, ip.pixel.y());
  }
  return e;
}

TEST(Framing, KeepsEveryPointInsideTheMarginAndTouchesIt) {
  for (const auto projection : {Camera::Projection::kOrthographic, Camera::Projection::kPerspective})
    for (const float length : {0.5f, 3.0f, 12.0f}) {  // tall and narrow (height limits) to long and flat (width limits)
      FramingRequest r = walk(Eigen::Vector3f(1.0f, 0.0f, 0.0f), length, projection);
      r.margin = 0.08f;
      r.min_travel = 0.0f;
      const Framing f = frame_motion(r);
      const Extent e = extent(f, r);
      const float border = r.margin * kH, tol = 2e-3f;
      EXPECT_GE(e.x0, border - tol);
      EXPECT_LE(e.x1, kW - border + tol);
      EXPECT_GE(e.y0, border - tol);
      EXPECT_LE(e.y1, kH - border + tol);
      // Tight in one direction, centred in the other.
      const bool wide = std::abs(e.x0 - border) < tol && std::abs(e.x1 - (kW - border)) < tol;
      const bool tall = std::abs(e.y0 - border) < tol && std::abs(e.y1 - (kH - border)) < tol;
      EXPECT_TRUE(wide || tall) << "length " << length << ": x " << e.x0 << ".." << e.x1 << ", y " << e.y0 << ".."
                                << e.y1;
      if (projection == Camera::Projection::kOrthographic) {
        EXPECT_NEAR(0.5f * (e.x0 + e.x1), 0.5f * kW, tol);
        EXPECT_NEAR(0.5f * (e.y0 + e.y1), 0.5f * kH, tol);
      }
    }
}

TEST(Framing, LooksPerpendicularToAStraightPathAndReadsLeftToRight) {
  for (const auto projection : {Camera::Projection::kOrthographic, Camera::Projection::kPerspective})
    for (const float angle : {0.0f, 0.7f, 2.0f, -2.8f}) {
      const Eigen::Vector3f axis(std::cos(angle), 0.0f, std::sin(angle));
      const FramingRequest r = walk(axis, 4.0f, projection);
      const Framing f = frame_motion(r);
      EXPECT_FALSE(f.used_facing);
      EXPECT_NEAR(f.travel, 4.0f, 1e-3f);
      EXPECT_LT((f.camera.right() - axis).norm(), 1e-4f);
      EXPECT_LT((f.motion_axis - axis).norm(), 1e-4f);
      Eigen::Vector3f level = f.camera.forward;
      level.y() = 0.0f;
      EXPECT_NEAR(level.normalized().dot(axis), 0.0f, 1e-5f);                             // perpendicular
      EXPECT_NEAR(f.camera.forward.y(), -std::sin(12.0f * 3.14159265f / 180.0f), 1e-5f);  // 12 degrees down
      const float start = project(f.camera, r.trajectory.front(), kW, kH).pixel.x();
      const float end = project(f.camera, r.trajectory.back(), kW, kH).pixel.x();
      EXPECT_LT(start, end);
      // The same path walked the other way is seen from the other side, still left to right.
      FramingRequest back = r;
      std::reverse(back.trajectory.begin(), back.trajectory.end());
      const Framing g = frame_motion(back);
      EXPECT_LT((g.camera.right() + axis).norm(), 1e-4f);
      EXPECT_LT(project(g.camera, back.trajectory.front(), kW, kH).pixel.x(),
                project(g.camera, back.trajectory.back(), kW, kH).pixel.x());
    }
}

TEST(Framing, AnAzimuthTurnsTheViewRoundAheadOfTheMotionStillReadingLeftToRight) {
  const Eigen::Vector3f axis(1.0f, 0.0f, 0.0f);
  FramingRequest r = walk(axis, 4.0f, Camera::Projection::kPerspective);
  r.azimuth = 30.0f;
  const Framing f = frame_motion(r);
  EXPECT_LT((f.motion_axis - axis).norm(), 1e-4f) << "the motion's axis, not the turned right";
  EXPECT_NEAR(f.camera.right().dot(axis), std::cos(30.0f * 3.14159265f / 180.0f), 1e-4f);
  Eigen::Vector3f level = f.camera.forward;
  level.y() = 0.0f;
  EXPECT_NEAR(level.normalized().dot(axis), -0.5f, 1e-4f) << "looking back towards the start: seen from ahead";
  EXPECT_LT(project(f.camera, r.trajectory.front(), kW, kH).pixel.x(),
            project(f.camera, r.trajectory.back(), kW, kH).pixel.x());
  const Extent e = extent(f, r);
  EXPECT_GE(e.x0, -0.5f);
  EXPECT_LE(e.x1, kW + 0.5f) << "still framed";
  r.azimuth = 90.0f;
  EXPECT_THROW(frame_motion(r), InputError);
}

TEST(Framing, AClipThatBarelyTravelsUsesTheFacingDirection) {
  FramingRequest r = walk(Eigen::Vector3f::UnitX(), 0.1f, Camera::Projection::kPerspective);  // 0.1 < 0.25 x 1.8
  r.facing = {0.0f, 0.3f, -2.0f};  // the vertical part is ignored
  const Framing f = frame_motion(r);
  EXPECT_TRUE(f.used_facing);
  EXPECT_LT((f.camera.right() - Eigen::Vector3f(0, 0, -1)).norm(), 1e-5f);
  r.facing = {0.0f, 1.0f, 0.0f};
  EXPECT_THROW(frame_motion(r), InputError);
}

TEST(MotionAxis, IsThePrincipalFloorAxisPointingTheWayThePathGoes) {
  // A zig-zag whose principal axis is -x with a sideways wobble in z; y (up) is ignored.
  std::vector<Eigen::Vector3f> path;
  for (int i = 0; i < 20; ++i) {
    const float x = static_cast<float>(i);
    path.emplace_back(-0.5f * x, (i % 2) ? 3.0f : 0.0f, (i % 2) ? 0.3f : -0.3f);
  }
  const MotionAxis a = motion_axis(path, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 1.0);
  EXPECT_FALSE(a.used_facing);
  EXPECT_NEAR(a.axis.x(), -1.0, 1e-3);
  EXPECT_NEAR(a.axis.y(), 0.0, 1e-12);
  EXPECT_NEAR(a.travel, 9.5, 1e-2);
  // Played backwards it points the other way.
  std::reverse(path.begin(), path.end());
  EXPECT_NEAR(motion_axis(path, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 1.0).axis.x(), 1.0, 1e-3);
}

TEST(MotionAxis, UsesTheFacingOnTheFloorBelowTheMinimumTravel) {
  const std::vector<Eigen::Vector3f> path = {{0, 1, 0}, {0.1f, 1, 0}, {0.2f, 1, 0}};
  const MotionAxis a = motion_axis(path, Eigen::Vector3d::UnitY(), Eigen::Vector3d(0, 0.5, -2), 0.5);
  EXPECT_TRUE(a.used_facing);
  EXPECT_NEAR(a.axis.z(), -1.0, 1e-12);
  EXPECT_NEAR(a.travel, 0.2, 1e-6);
  EXPECT_THROW(motion_axis(path, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(), 0.5), InputError);
}

TEST(Framing, RejectsBadRequests) {
  FramingRequest r = walk(Eigen::Vector3f::UnitX(), 2.0f, Camera::Projection::kPerspective);
  FramingRequest no_points = r;
  no_points.points.clear();
  EXPECT_THROW(frame_motion(no_points), InputError);
  FramingRequest wide_margin = r;
  wide_margin.margin = 0.5f;
  EXPECT_THROW(frame_motion(wide_margin), InputError);
  FramingRequest one_point = r;
  one_point.points = {Eigen::Vector3f(1, 1, 1)};
  EXPECT_THROW(frame_motion(one_point), InputError);
}

}  // namespace
}  // namespace synopsis
