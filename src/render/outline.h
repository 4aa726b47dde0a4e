// outline.h — the ink pass (renderer.h says what is inked and how it looks). Internal to the
// render stage.
//
// Input: for every pixel centre, the first surface and the first opaque surface the centre ray
// meets (a CentreSample), and a probe that gives the same for any image point. Edges are
// looked for between each pixel centre and its right and lower neighbours, located by three
// bisection probes (1/8 pixel), and each located crossing inks the pixels around it:
// alpha = strength x clamp(width / 2 + 1/2 - distance, 0, 1) x min(width, 1), the largest alpha
// over crossings wins (so overlapping lines do not darken each other), then ink goes over rgba.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "render/camera.h"
#include "render/renderer.h"
#include "render/tracer.h"
#include "render/world.h"

namespace synopsis::render_detail {

struct LayerSample {
  int label = kNoInstance;                           // instance index, kNoInstance or kFloorHit
  float t = std::numeric_limits<float>::infinity();  // ray distance
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // facing the camera
};

struct CentreSample {
  LayerSample front;    // first surface
  LayerSample opaque;   // first opaque instance or the floor (= front unless front is a ghost)
  float behind = 1.0f;  // transmittance of the ghosts in front of `opaque`
};

using Probe = std::function<CentreSample(float x, float y)>;

// Inks rgba (premultiplied, width x height x 4) in place; returns the number of probes made.
std::int64_t draw_outline(const std::vector<CentreSample>& centres, const Probe& probe, const World& world,
                          const Camera& camera, const RenderOptions& options, std::vector<float>& rgba);

}  // namespace synopsis::render_detail
