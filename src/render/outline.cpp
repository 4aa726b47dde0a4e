#include "render/outline.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "util/parallel.h"

namespace synopsis::render_detail {

namespace {

// Two neighbouring centres on one instance are on different parts of it (an arm in front of
// the torso) when either lies off the other's tangent plane by more than this many pixel
// footprints; on one smooth part both offsets stay about a footprint or less, even where it
// turns away near a silhouette. (Requiring both would miss contours where the front part is
// seen edge-on: the jump is then along the view, inside its tangent plane.)
constexpr float kDepthJump = 3.0f;
constexpr int kBisections = 3;  // 1/8 pixel

struct Edges {
  const Camera& camera;
  CameraRays rays;
  int height;
  float cos_crease;

  Eigen::Vector3f position(float x, float y, float t) const {
    const CameraRay ray = rays(x, y);
    return ray.origin + t * ray.direction;
  }
  float depth(const Eigen::Vector3f& p) const { return (p - camera.eye).dot(camera.forward); }
  // World size of a pixel at point p.
  float footprint(const Eigen::Vector3f& p) const {
    if (camera.projection == Camera::Projection::kOrthographic) return camera.view_height / static_cast<float>(height);
    const float t = std::tan(0.5f * camera.vertical_fov * std::numbers::pi_v<float> / 180.0f);
    return depth(p) * 2.0f * t / static_cast<float>(height);
  }
  bool edge(const LayerSample& a, const Eigen::Vector3f& pa, const LayerSample& b, const Eigen::Vector3f& pb) const {
    if (a.label != b.label) return a.label >= 0 || b.label >= 0;  // floor against background: no ink
    if (a.label < 0) return false;
    if (a.normal.dot(b.normal) < cos_crease) return true;
    const Eigen::Vector3f d = pb - pa;
    const float jump = std::max(std::abs(d.dot(a.normal)), std::abs(d.dot(b.normal)));
    return jump > kDepthJump * footprint(depth(pa) < depth(pb) ? pa : pb);
  }
};

struct Candidate {
  size_t a;              // index of the first centre
  float ax, ay, bx, by;  // the two pixel centres, a first
  int layer;             // 0 = first surface, 1 = first opaque surface
  float width, strength;
};

const LayerSample& layer_of(const CentreSample& s, int layer) { return layer == 0 ? s.front : s.opaque; }

}  // namespace

std::int64_t draw_outline(const std::vector<CentreSample>& centres, const Probe& probe, const World& world,
                          const Camera& camera, const RenderOptions& options, std::vector<float>& rgba) {
  const int w = options.width, h = options.height;
  const Edges edges{camera, CameraRays(camera, w, h), h,
                    std::cos(options.crease_angle * std::numbers::pi_v<float> / 180.0f)};

  // Candidates between each centre and its right and lower neighbours, row by row.
  std::vector<std::vector<Candidate>> rows(h);
  parallel_for(h, [&](int begin, int end) {
    for (int y = begin; y < end; ++y)
      for (int x = 0; x < w; ++x) {
        const CentreSample& a = centres[static_cast<size_t>(y) * w + x];
        const float ax = static_cast<float>(x) + 0.5f, ay = static_cast<float>(y) + 0.5f;
        for (int dir = 0; dir < 2; ++dir) {
          const int nx = x + (dir == 0), ny = y + (dir == 1);
          if (nx >= w || ny >= h) continue;
          const CentreSample& b = centres[static_cast<size_t>(ny) * w + nx];
          const float bx = static_cast<float>(nx) + 0.5f, by = static_cast<float>(ny) + 0.5f;
          const bool behind_ghost = a.front.label != a.opaque.label || b.front.label != b.opaque.label;
          for (int layer = 0; layer < (behind_ghost ? 2 : 1); ++layer) {
            const LayerSample& la = layer_of(a, layer);
            const LayerSample& lb = layer_of(b, layer);
            if (la.label < 0 && lb.label < 0) continue;
            const Eigen::Vector3f pa = edges.position(ax, ay, la.t), pb = edges.position(bx, by, lb.t);
            if (!edges.edge(la, pa, lb, pb)) continue;
            // The line belongs to the surface in front.
            const bool a_owns = lb.label < 0 || (la.label >= 0 && edges.depth(pa) <= edges.depth(pb));
            const LayerSample& owner = a_owns ? la : lb;
            const Instance& instance = world.instances[owner.label];
            const float strength = layer == 0 ? instance.opacity : (a_owns ? a.behind : b.behind);
            if (instance.material.outline <= 0.0f || strength <= 0.0f) continue;
            rows[y].push_back(
                {static_cast<size_t>(y) * w + x, ax, ay, bx, by, layer, instance.material.outline, strength});
          }
        }
      }
  });
  std::vector<Candidate> candidates;
  for (auto& row : rows) candidates.insert(candidates.end(), row.begin(), row.end());

  // Locate each crossing by bisection between its two centres.
  std::vector<Eigen::Vector2f> crossing(candidates.size());
  parallel_for(static_cast<int>(candidates.size()), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const Candidate& c = candidates[i];
      const LayerSample& a = layer_of(centres[c.a], c.layer);
      const Eigen::Vector3f pa = edges.position(c.ax, c.ay, a.t);
      Eigen::Vector2f lo(c.ax, c.ay), hi(c.bx, c.by);
      for (int step = 0; step < kBisections; ++step) {
        const Eigen::Vector2f mid = 0.5f * (lo + hi);
        const LayerSample m = layer_of(probe(mid.x(), mid.y()), c.layer);
        const Eigen::Vector3f pm = edges.position(mid.x(), mid.y(), m.t);
        (edges.edge(a, pa, m, pm) ? hi : lo) = mid;
      }
      crossing[i] = 0.5f * (lo + hi);
    }
  });

  // Ink alpha per pixel: the strongest line over it.
  std::vector<float> ink(static_cast<size_t>(w) * h, 0.0f);
  for (size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    const float half = 0.5f * c.width, reach = half + 0.5f;
    const float thin = std::min(c.width, 1.0f);
    const Eigen::Vector2f q = crossing[i];
    const int x0 = std::max(0, static_cast<int>(std::floor(q.x() - reach))),
              x1 = std::min(w - 1, static_cast<int>(q.x() + reach));
    const int y0 = std::max(0, static_cast<int>(std::floor(q.y() - reach))),
              y1 = std::min(h - 1, static_cast<int>(q.y() + reach));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float d = (Eigen::Vector2f(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f) - q).norm();
        const float a = c.strength * thin * std::clamp(reach - d, 0.0f, 1.0f);
        float& dst = ink[static_cast<size_t>(y) * w + x];
        dst = std::max(dst, a);
      }
  }
  for (size_t i = 0; i < ink.size(); ++i) {
    const float a = ink[i];
    if (a == 0.0f) continue;
    float* p = &rgba[4 * i];
    for (int k = 0; k < 3; ++k) p[k] = a * options.ink[k] + (1.0f - a) * p[k];
    p[3] = a + (1.0f - a) * p[3];
  }
  return static_cast<std::int64_t>(candidates.size()) * kBisections;
}

}  // namespace synopsis::render_detail
