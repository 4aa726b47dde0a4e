#include "render/camera.h"

#include <cmath>
#include <numbers>

#include "util/error.h"

namespace synopsis {

namespace {

bool finite(const Eigen::Vector3f& v) { return v.allFinite(); }

Camera look_at(Camera::Projection projection, const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
               const Eigen::Vector3f& up_hint) {
  if (!finite(eye) || !finite(target) || !finite(up_hint))
    throw InputError("camera: eye, target and up must be finite");
  const Eigen::Vector3f view = target - eye;
  if (view.norm() == 0.0f) throw InputError("camera: eye and target are the same point");
  Camera c;
  c.projection = projection;
  c.eye = eye;
  c.forward = view.normalized();
  const Eigen::Vector3f side = c.forward.cross(up_hint);
  // Relative test: an up hint within ~0.06 degrees of the view gives no usable image up.
  if (side.norm() <= 1e-3f * up_hint.norm())
    throw InputError("camera: the up direction is zero or parallel to the view");
  c.up = side.normalized().cross(c.forward).normalized();
  return c;
}

float tan_half_fov(const Camera& camera) {
  return static_cast<float>(std::tan(0.5 * camera.vertical_fov * std::numbers::pi / 180.0));
}

}  // namespace

Camera perspective_camera(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up_hint,
                          float vertical_fov_degrees) {
  Camera c = look_at(Camera::Projection::kPerspective, eye, target, up_hint);
  c.vertical_fov = vertical_fov_degrees;
  validate(c);
  return c;
}

Camera orthographic_camera(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up_hint,
                           float view_height) {
  Camera c = look_at(Camera::Projection::kOrthographic, eye, target, up_hint);
  c.view_height = view_height;
  validate(c);
  return c;
}

void validate(const Camera& c) {
  if (!finite(c.eye) || !finite(c.forward) || !finite(c.up))
    throw InputError("camera: eye, forward and up must be finite");
  if (std::abs(c.forward.norm() - 1.0f) > 1e-4f || std::abs(c.up.norm() - 1.0f) > 1e-4f ||
      std::abs(c.forward.dot(c.up)) > 1e-4f)
    throw InputError("camera: forward and up must be unit length and perpendicular");
  if (c.projection == Camera::Projection::kPerspective && !(c.vertical_fov > 0.0f && c.vertical_fov < 180.0f))
    throw InputError("camera: the vertical field of view must be between 0 and 180 degrees, got " +
                     std::to_string(c.vertical_fov));
  if (c.projection == Camera::Projection::kOrthographic && !(c.view_height > 0.0f && std::isfinite(c.view_height)))
    throw InputError("camera: the orthographic view height must be positive, got " + std::to_string(c.view_height));
}

CameraRays::CameraRays(const Camera& c, int width, int height)
    : orthographic_(c.projection == Camera::Projection::kOrthographic), eye_(c.eye), forward_(c.forward) {
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const float half = orthographic_ ? 0.5f * c.view_height : tan_half_fov(c);  // half height of the image plane
  dx_ = (2.0f * half * aspect / static_cast<float>(width)) * c.right();
  dy_ = (-2.0f * half / static_cast<float>(height)) * c.up;
  corner_ = -(half * aspect) * c.right() + half * c.up;
  if (!orthographic_) corner_ += c.forward;
}

CameraRay CameraRays::operator()(float x, float y) const {
  const Eigen::Vector3f plane = corner_ + x * dx_ + y * dy_;
  if (orthographic_) return {eye_ + plane, forward_};
  return {eye_, plane.normalized()};
}

CameraRay camera_ray(const Camera& c, float x, float y, int width, int height) {
  return CameraRays(c, width, height)(x, y);
}

ImagePoint project(const Camera& c, const Eigen::Vector3f& point, int width, int height) {
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const Eigen::Vector3f q = point - c.eye;
  const float z = q.dot(c.forward);
  float sx = q.dot(c.right()), sy = q.dot(c.up);
  if (c.projection == Camera::Projection::kOrthographic) {
    const float half = 0.5f * c.view_height;
    sx /= half * aspect;
    sy /= half;
  } else {
    const float t = tan_half_fov(c);
    sx /= z * t * aspect;
    sy /= z * t;
  }
  return {{0.5f * (sx + 1.0f) * static_cast<float>(width), 0.5f * (1.0f - sy) * static_cast<float>(height)}, z};
}

float pixel_size(const Camera& camera, float depth, int height) {
  const float span =
      camera.projection == Camera::Projection::kOrthographic ? camera.view_height : 2.0f * depth * tan_half_fov(camera);
  return span / static_cast<float>(height);
}

}  // namespace synopsis
