// camera.h — where the picture is taken from: a pinhole (perspective) or orthographic camera,
// the rays it sends through the image and where it sees a world point.
//
// Frame: right-handed; `forward` is the viewing direction and `up` the image's up, both unit and
// perpendicular; right() = forward x up is the image's right. perspective_camera and
// orthographic_camera build that frame from eye, target and an up hint (the hint need only not
// be parallel to the view).
//
// Image coordinates are pixels: x from the left edge (0) to the right (width), y from the top
// edge (0) down (height); pixel (i, j) covers [i, i + 1) x [j, j + 1) and its centre is
// (i + 0.5, j + 0.5). Pixels are square: the horizontal field of view follows from the vertical
// one and the aspect width / height.
//   perspective   vertical_fov (degrees, open interval 0..180) spans the image height; rays
//                 start at the eye.
//   orthographic  view_height (world units) spans the image height; rays are parallel to
//                 forward and start on the plane through the eye perpendicular to it, so
//                 nothing behind that plane is seen.
// Depth is camera-space z: the distance from the eye (plane) along forward, not along the ray.
//
// Errors (InputError): eye == target, an up hint parallel to the view or zero, a field of view
// outside (0, 180), a view height <= 0 or anything non-finite. validate() checks a camera built
// by hand (a frame that is not orthonormal to 1e-4) and is what the renderer calls.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

namespace synopsis {

struct Camera {
  enum class Projection { kPerspective, kOrthographic };

  Projection projection = Projection::kPerspective;
  Eigen::Vector3f eye{0.0f, 0.0f, 0.0f};
  Eigen::Vector3f forward{0.0f, 0.0f, -1.0f};
  Eigen::Vector3f up{0.0f, 1.0f, 0.0f};
  float vertical_fov = 40.0f;  // degrees, perspective only
  float view_height = 2.0f;    // world units, orthographic only

  Eigen::Vector3f right() const { return forward.cross(up); }
};

Camera perspective_camera(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up_hint,
                          float vertical_fov_degrees);
Camera orthographic_camera(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up_hint,
                           float view_height);

void validate(const Camera& camera);

// The ray through image point (x, y) of a width x height image; direction unit length.
struct CameraRay {
  Eigen::Vector3f origin;
  Eigen::Vector3f direction;
};
CameraRay camera_ray(const Camera& camera, float x, float y, int width, int height);

// The same rays with the per-image work done once (for the millions a render sends).
class CameraRays {
 public:
  CameraRays(const Camera& camera, int width, int height);
  CameraRay operator()(float x, float y) const;

 private:
  bool orthographic_;
  Eigen::Vector3f eye_, forward_;
  Eigen::Vector3f dx_, dy_;  // image-plane steps per pixel (at unit distance for perspective)
  Eigen::Vector3f corner_;   // (0, 0): eye + corner for orthographic, direction for perspective
};

// Where `point` lands in a width x height image, and its depth. A point with depth <= 0 (at or
// behind a perspective eye, behind an orthographic image plane) is not seen; its pixel is then
// meaningless.
struct ImagePoint {
  Eigen::Vector2f pixel;
  float depth = 0.0f;
};
ImagePoint project(const Camera& camera, const Eigen::Vector3f& point, int width, int height);

// The world length one pixel spans, across the view, in an image `height` pixels high at camera
// depth `depth` (orthographic: at any depth): how far to move a thing to move its image a pixel.
float pixel_size(const Camera& camera, float depth, int height);

}  // namespace synopsis
