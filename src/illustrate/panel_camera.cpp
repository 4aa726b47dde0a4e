#include "illustrate/panel_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "illustrate/cues.h"
#include "illustrate/strobe.h"
#include "render/framing.h"
#include "util/error.h"

namespace synopsis {

std::vector<Camera> panel_cameras(const Clip& clip, const std::vector<KeyPose>& poses,
                                  const std::vector<TriangleMesh>& meshes, const CameraSpec& camera, float aspect,
                                  const std::vector<Eigen::Vector3f>& dots) {
  SYNOPSIS_CHECK(meshes.size() == poses.size() && !poses.empty());
  SYNOPSIS_CHECK(dots.empty() || dots.size() == poses.size());
  if (const std::optional<Camera> fixed = fixed_camera(camera)) return std::vector<Camera>(poses.size(), *fixed);
  FramingRequest request = strobe_framing(clip, poses, meshes, camera, aspect);
  const Framing view = frame_motion(request);
  const Eigen::Vector3f right = view.camera.right().normalized();  // the motion axis, turned by any azimuth
  // The cue runs on the floor in front of the figures (cues.h): each panel frames its pose's dot
  // there too, so the path is in the picture whatever the panel's shape.
  Eigen::Vector3f towards(-view.camera.forward.x(), 0.0f, -view.camera.forward.z());
  towards = towards.norm() > 1e-4f ? Eigen::Vector3f(towards.normalized() * track_lead(view.camera, meshes))
                                   : Eigen::Vector3f::Zero();
  std::vector<float> centres;
  request.points.clear();
  for (const TriangleMesh& mesh : meshes) {
    float low = std::numeric_limits<float>::infinity(), high = -low;
    for (const Eigen::Vector3f& v : mesh.positions)
      low = std::min(low, right.dot(v)), high = std::max(high, right.dot(v));
    const float centre = 0.5f * (low + high);
    centres.push_back(centre);
    for (const Eigen::Vector3f& v : mesh.positions) request.points.push_back(v - centre * right);
  }
  for (size_t i = 0; i < dots.size(); ++i) request.points.push_back(dots[i] + towards - centres[i] * right);
  const Camera stacked = frame_motion(request).camera;
  std::vector<Camera> cameras(poses.size(), stacked);
  // Perspective frames the stack centred in angle, not each pose: centre each in its panel
  // (exact for orthographic, to first order for perspective), which keeps the scale.
  constexpr int kHeight = 1000;
  const int width = std::max(1, static_cast<int>(std::lround(aspect * kHeight)));
  for (size_t i = 0; i < cameras.size(); ++i) {
    Camera& c = cameras[i];
    c.eye += centres[i] * right;
    float low = std::numeric_limits<float>::infinity(), high = -low, depth = 0.0f;
    for (const Eigen::Vector3f& v : meshes[i].positions) {
      const ImagePoint q = project(c, v, width, kHeight);
      low = std::min(low, q.pixel.x()), high = std::max(high, q.pixel.x());
      depth += q.depth;
    }
    depth /= static_cast<float>(meshes[i].positions.size());
    c.eye += (0.5f * (low + high) - 0.5f * static_cast<float>(width)) * pixel_size(c, depth, kHeight) * right;
  }
  return cameras;
}

}  // namespace synopsis
