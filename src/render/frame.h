// frame.h — what render() returns: the picture and the per-pixel facts the later stages read.
//
// Every buffer is width x height, row-major, rows top to bottom: pixel (x, y) is element
// index(x, y) = y * width + x, the image coordinates of camera.h.
//
//   rgba    linear RGB with PREMULTIPLIED alpha, 4 floats a pixel, filtered over the pixel's
//           samples (renderer.h). alpha = the fraction of the pixel covered by surfaces
//           (instances, the floor, ink): 0 where only the background is seen, 1 on the opaque
//           floor and opaque figures, between for edges and for background seen through
//           ghosts. The background colour is not in it: flatten() composites it.
//   The rest are point samples of the ray through the pixel centre, not filtered:
//   depth   camera-space depth (camera.h) of the first surface, floor included; +inf if none.
//   id      Instance::id of the front-most instance (ghost or not); -1 when the first surface
//           is the floor or nothing.
//   rank    Instance::rank of that instance; -1 likewise.
//   normal  unit world-space shading normal of the first surface, turned to face the camera
//           (the floor's is +Y seen from above); zero if none.
//   mask    bit i set when the centre ray passes through instances[i], at any depth: behind
//           other instances, opaque ones included, and even under the floor. Silhouettes and
//           overlaps of poses come from it, hidden parts included.
//   stats   what the render cost (not part of the picture: times vary from run to run).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace synopsis {

struct RenderStats {
  // Rays handed to Embree, by kind.
  std::int64_t camera_rays = 0;        // the first segment of every pixel sample
  std::int64_t continuation_rays = 0;  // primary paths going on behind a ghost
  std::int64_t shadow_rays = 0;        // towards the key and fill lights
  std::int64_t ambient_rays = 0;       // ambient occlusion
  std::int64_t probe_rays = 0;         // pixel-centre buffers and outline edge search
  // Shadow and ambient queries answered without a ray: the floor or the figures' bounding box
  // settle them (renderer.h).
  std::int64_t culled_queries = 0;
  double build_seconds = 0.0;    // Embree scene update
  double shade_seconds = 0.0;    // samples, shading and pixel-centre buffers
  double outline_seconds = 0.0;  // ink pass
  double total_seconds = 0.0;

  std::int64_t rays() const { return camera_rays + continuation_rays + shadow_rays + ambient_rays + probe_rays; }
  RenderStats& operator+=(const RenderStats& other);  // several renders of one picture (panels, probes)
};

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;
  std::vector<float> depth;
  std::vector<int> id;
  std::vector<int> rank;
  std::vector<Eigen::Vector3f> normal;
  std::vector<std::uint64_t> mask;
  RenderStats stats;

  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
};

// rgb over an opaque background: rgb + (1 - alpha) background, 3 floats a pixel, linear.
std::vector<float> flatten(const Frame& frame, const Eigen::Vector3f& background);

}  // namespace synopsis
