#include "render/framing.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "util/error.h"

namespace synopsis {

namespace {

using Vec3 = Eigen::Vector3d;

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

void check_request(const FramingRequest& r) {
  if (r.points.empty()) throw InputError("framing: no points to frame");
  if (r.trajectory.empty()) throw InputError("framing: no root trajectory");
  for (const auto& p : r.points)
    if (!p.allFinite()) throw InputError("framing: a point to frame is not finite");
  for (const auto& p : r.trajectory)
    if (!p.allFinite()) throw InputError("framing: a trajectory point is not finite");
  if (!r.up.allFinite() || r.up.norm() == 0.0f) throw InputError("framing: the up axis must be finite and non-zero");
  if (!r.facing.allFinite()) throw InputError("framing: the facing direction must be finite");
  if (!(r.aspect > 0.0f && std::isfinite(r.aspect))) throw InputError("framing: the aspect must be positive");
  if (!(r.margin >= 0.0f && 2.0f * r.margin < std::min(1.0f, r.aspect)))
    throw InputError("framing: the margin must be in [0, min(1, aspect) / 2), got " + std::to_string(r.margin));
  if (!(r.azimuth > -90.0f && r.azimuth < 90.0f))
    throw InputError("framing: the azimuth must be between -90 and 90 degrees, got " + std::to_string(r.azimuth));
  if (!(r.elevation > -90.0f && r.elevation < 90.0f))
    throw InputError("framing: the elevation must be between -90 and 90 degrees, got " + std::to_string(r.elevation));
  if (!(r.min_travel >= 0.0f && std::isfinite(r.min_travel))) throw InputError("framing: min_travel must be >= 0");
  if (r.projection == Camera::Projection::kPerspective && !(r.vertical_fov > 0.0f && r.vertical_fov < 180.0f))
    throw InputError("framing: the vertical field of view must be between 0 and 180 degrees");
}

}  // namespace

RootSpan root_span(const Motion& motion, int first, int last) {
  RootSpan span;
  Eigen::Vector3d facing = Eigen::Vector3d::Zero();
  for (int f = first; f <= last; ++f) {
    span.path.push_back(motion.translation(f, 0).cast<float>());
    facing += motion.rotation(f, 0) * Eigen::Vector3d::UnitZ();
  }
  facing.y() = 0.0;
  if (facing.norm() > 1e-9) span.facing = facing.normalized();
  return span;
}

MotionAxis motion_axis(std::span<const Eigen::Vector3f> trajectory, const Vec3& up, const Vec3& facing,
                       double min_travel_length) {
  // Any orthonormal pair spanning the floor plane.
  const Vec3 helper = std::abs(up.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 e1 = up.cross(helper).normalized(), e2 = up.cross(e1);

  // 1. Principal floor axis of the trajectory.
  const int n = static_cast<int>(trajectory.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> floor(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 p = trajectory[i].cast<double>();
    floor[i] = {p.dot(e1), p.dot(e2)};
    mean += floor[i];
  }
  mean /= n;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const auto& q : floor) covariance += (q - mean) * (q - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance);
  const Eigen::Vector2d principal = eigen.eigenvectors().col(1);  // eigenvalues ascend
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& q : floor) {
    lo = std::min(lo, q.dot(principal));
    hi = std::max(hi, q.dot(principal));
  }

  MotionAxis result;
  result.travel = hi - lo;
  if (hi - lo > 0.0 && hi - lo >= min_travel_length) {
    result.axis = principal.x() * e1 + principal.y() * e2;
    // 2. Sign: least-squares slope of position along the axis against time.
    double slope = 0.0;
    for (int i = 0; i < n; ++i) slope += (i - 0.5 * (n - 1)) * (floor[i] - mean).dot(principal);
    if (slope < 0.0) result.axis = -result.axis;
  } else {
    result.axis = facing - facing.dot(up) * up;
    if (result.axis.norm() <= 1e-6 * facing.norm() || facing.norm() == 0.0)
      throw InputError("framing: the clip barely travels and the facing direction is zero or vertical");
    result.axis.normalize();
    result.used_facing = true;
  }
  return result;
}

Framing frame_motion(const FramingRequest& r) {
  check_request(r);
  const Vec3 up = r.up.cast<double>().normalized();
  double height_lo = std::numeric_limits<double>::infinity(), height_hi = -height_lo;
  for (const auto& p : r.points) {
    height_lo = std::min(height_lo, p.cast<double>().dot(up));
    height_hi = std::max(height_hi, p.cast<double>().dot(up));
  }
  const MotionAxis motion =
      motion_axis(r.trajectory, up, r.facing.cast<double>(), r.min_travel * (height_hi - height_lo));
  // The image's right: the motion axis turned about up by the azimuth. The level view direction
  // is up x right, so a positive azimuth turns it towards -axis: the camera comes round ahead of
  // the motion and sees the figures a little from the front.
  const double turn = radians(r.azimuth);
  const Vec3 axis = (std::cos(turn) * motion.axis + std::sin(turn) * up.cross(motion.axis)).normalized();
  Framing result;
  result.travel = static_cast<float>(motion.travel);
  result.used_facing = motion.used_facing;

  // 3. Orientation: right = axis, forward horizontal-perpendicular tilted down.
  const double e = radians(r.elevation);
  const Vec3 level = up.cross(axis);  // forward x up = axis for a level view
  const Vec3 forward = (std::cos(e) * level - std::sin(e) * up).normalized();
  const Vec3 cam_up = axis.cross(forward).normalized();

  // 4. Fit, in camera coordinates (x along axis, y along cam_up, z along forward).
  Camera& c = result.camera;
  c.projection = r.projection;
  c.forward = forward.cast<float>();
  c.up = cam_up.cast<float>();
  c.vertical_fov = r.vertical_fov;
  const double m = r.margin, aspect = r.aspect;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo, z_lo = x_lo;
  for (const auto& pf : r.points) {
    const Vec3 p = pf.cast<double>();
    x_lo = std::min(x_lo, p.dot(axis));
    x_hi = std::max(x_hi, p.dot(axis));
    y_lo = std::min(y_lo, p.dot(cam_up));
    y_hi = std::max(y_hi, p.dot(cam_up));
    z_lo = std::min(z_lo, p.dot(forward));
  }
  Vec3 eye_cam;  // eye in (axis, cam_up, forward) coordinates
  if (r.projection == Camera::Projection::kOrthographic) {
    // Usable half extents: view_height / 2 x (aspect - 2m) across, view_height / 2 x (1 - 2m) up.
    const double view_height = std::max((x_hi - x_lo) / (aspect - 2.0 * m), (y_hi - y_lo) / (1.0 - 2.0 * m));
    if (!(view_height > 0.0)) throw InputError("framing: the points span no area in the view");
    c.view_height = static_cast<float>(view_height);
    eye_cam = {0.5 * (x_lo + x_hi), 0.5 * (y_lo + y_hi), z_lo - view_height};
  } else {
    // A point (x, y, z) is inside when |x - ex| <= sx (z - ez) and |y - ey| <= sy (z - ez). Each
    // pair of constraints bounds ez -/+ ex / sx by the minimum over the points; the nearest eye
    // meets both bounds of the tighter direction, and the looser direction's ex (or ey) is the
    // middle of its feasible interval, which does not depend on ez.
    const double t = std::tan(0.5 * radians(r.vertical_fov));
    const double sx = t * (aspect - 2.0 * m), sy = t * (1.0 - 2.0 * m);
    double a = std::numeric_limits<double>::infinity(), b = a, cy = a, d = a;
    for (const auto& pf : r.points) {
      const Vec3 p = pf.cast<double>();
      const double x = p.dot(axis), y = p.dot(cam_up), z = p.dot(forward);
      a = std::min(a, z - x / sx);
      b = std::min(b, z + x / sx);
      cy = std::min(cy, z - y / sy);
      d = std::min(d, z + y / sy);
    }
    eye_cam = {sx * 0.5 * (b - a), sy * 0.5 * (d - cy), std::min(0.5 * (a + b), 0.5 * (cy + d))};
    // Zero distance to the nearest point means the points have no extent to frame.
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& pf : r.points) nearest = std::min(nearest, pf.cast<double>().dot(forward) - eye_cam.z());
    if (!(x_hi - x_lo > 0.0 || y_hi - y_lo > 0.0) || !(nearest >= 0.0))
      throw InputError("framing: the points span no area in the view");
  }
  c.eye = (eye_cam.x() * axis + eye_cam.y() * cam_up + eye_cam.z() * forward).cast<float>();
  result.motion_axis = motion.axis.cast<float>();
  return result;
}

}  // namespace synopsis
