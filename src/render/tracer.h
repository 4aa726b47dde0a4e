// tracer.h — the render stage's Embree scene and its three ray queries. Internal: renderer.cpp
// and the benchmark use it; nothing outside src/render sees Embree types.
//
// Scene. One Embree triangle geometry per instance, geometry ID = instance index (so the ID is
// the instance-mask bit). The floor is not Embree geometry: it is the plane y = floor height,
// intersected analytically (exact, no huge quad), and it occludes rays that go down through it.
// Geometry is kept between sync() calls: an instance whose mesh has the same vertex and triangle
// counts gets its buffers compared and rewritten only where they changed; the scene is rebuilt
// (RTC_BUILD_QUALITY_MEDIUM) only if something changed.
//
// Determinism. Which triangle of two reports a hit that lies exactly on their shared edge (same
// t) depends on the order the traversal meets them, i.e. on the tree: measured, a LOW-quality
// tree answers 640 of 240k rays through a grid of shared edges with the other triangle than a
// MEDIUM one. Embree does not promise that a tree is independent of the number of build
// threads (here, on 2 cores, 1 and 2 threads gave the same answers), so the device is created
// with "threads=1" and the tree, and with it every output byte, is a function of the scene
// alone. A MEDIUM build of 140k triangles takes 0.05-0.1 s on one core, small next to any
// render. The kernels are pinned to AVX2 unless asked otherwise (renderer.h Kernels), and every
// hit's distance and barycentrics are recomputed here (exact_hit), so what Embree's kernels round
// differently from one CPU to another does not reach the shading.
// RTC_SCENE_FLAG_ROBUST keeps rays from slipping between the triangles of a closed mesh.
//
// Transparency, in the traversal (no re-tracing of passed surfaces):
//   intersect16  closest hit per ray of a packet; each ray carries a mask of ghost instances to
//                pass through (a ghost's intersection filter rejects its hits for rays that have
//                its bit set), so the path continues behind a ghost from tnear = its hit
//                distance with that ghost skipped whole: back faces and its other parts
//                included.
//   transmittance16  shadow and ambient rays: ghosts' occlusion filters record which ghosts the
//                ray crosses and let it go on; an opaque hit ends it. Result: 0 if an opaque
//                instance or the floor is hit, else the product of (1 - opacity) over the
//                ghosts crossed, in instance order (so the float product does not depend on
//                the order the traversal met them). Each ghost counts once however many of its
//                faces the ray crosses: the opacity is the body's.
//   collect      every instance along a ray (opaque ones do not stop it), with each instance's
//                nearest hit: an intersection-context filter records and rejects every hit.
//                Used for the pixel-centre buffers and the outline probes.
// Opaque instances have no filter at all, so their rays take Embree's fastest path.
//
// Culling: settle() answers without tracing when the floor blocks a ray (0) or the ray cannot
// touch the meshes' bounding box (1: floor points away from the figures); the renderer counts
// such queries as culled, not as rays.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <embree3/rtcore.h>
#include <limits>
#include <vector>

#include "render/renderer.h"
#include "render/world.h"

namespace synopsis::render_detail {

constexpr int kPacket = 16;
constexpr int kNoInstance = -1;
constexpr int kFloorHit = -2;

// A hit: instance index (or kNoInstance / kFloorHit), triangle, barycentrics, distance.
// Trivial, so the 64 of a Collected cost nothing to create.
struct Hit {
  int instance;
  unsigned prim;
  float u, v, t;
};

// What shading reads of a triangle, in one place (72 bytes) rather than behind an index in
// three arrays: the corner, the edges to the other corners and the three vertex normals.
struct ShadingTriangle {
  Eigen::Vector3f p0, e1, e2;
  Eigen::Vector3f n0, n1, n2;
};

struct Collected {
  std::uint64_t mask = 0;      // every instance the ray passed through
  Hit nearest[kMaxInstances];  // valid where the mask bit is set
  float floor_t = 0.0f;        // +inf when the floor is not hit
};

// The per-call state the filters read: Embree hands the context pointer to them unchanged.
struct QueryContext {
  RTCIntersectContext rtc;
  std::uint64_t skip[kPacket];     // intersect16: ghosts each ray passes through
  std::uint64_t crossed[kPacket];  // transmittance16: ghosts each ray crossed
  Collected* collected;            // collect
  const class Tracer* tracer;      // collect: exact_hit of every hit recorded
};

class Tracer {
 public:
  explicit Tracer(Kernels kernels = Kernels::kPortable);
  ~Tracer();
  Tracer(const Tracer&) = delete;
  Tracer& operator=(const Tracer&) = delete;

  // Makes the Embree scene match world (validated by the caller). Returns the seconds spent.
  double sync(const World& world);

  // Closest hits of the valid rays (valid[k] = -1) of a packet. Each ray's tfar must be set to
  // where it stops (floor_distance() or +inf); ctx.skip[k] names the ghosts ray k passes.
  // ray.id must be the lane index.
  void intersect16(const int* valid, RTCRayHit16& rays, QueryContext& ctx) const;
  // Hit of lane k: kFloorHit when the ray reached the floor tfar it was given. A triangle's hit
  // is exact_hit() of the triangle Embree found.
  Hit hit(const RTCRayHit16& rays, int lane) const {
    const float t = rays.ray.tfar[lane];
    if (rays.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID) {
      const Hit embree{static_cast<int>(rays.hit.geomID[lane]), rays.hit.primID[lane], rays.hit.u[lane],
                       rays.hit.v[lane], t};
      return exact_hit(embree, {rays.ray.org_x[lane], rays.ray.org_y[lane], rays.ray.org_z[lane]},
                       {rays.ray.dir_x[lane], rays.ray.dir_y[lane], rays.ray.dir_z[lane]});
    }
    return {t < std::numeric_limits<float>::infinity() ? kFloorHit : kNoInstance, 0, 0.0f, 0.0f, t};
  }
  // The distance and barycentrics of a ray's hit on the triangle Embree found, recomputed here in
  // double precision (Moeller-Trumbore) and rounded once. Embree's own differ from one CPU to
  // another in the last bits (approximate reciprocals, FMA in some ISAs' kernels), and shading
  // from them would make the picture's bytes depend on the machine; these depend only on the
  // ray and the triangle. Embree's values are kept for a ray in the triangle's plane.
  Hit exact_hit(const Hit& embree, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir) const;
  const ShadingTriangle& triangle(int instance, unsigned prim) const { return slots_[instance].shading[prim]; }

  // True when the transmittance from origin along unit dir up to tmax is known without a ray,
  // and then `visible` holds it: 0 when the floor is in the way, 1 when the ray cannot reach the
  // meshes' bounding box.
  bool settle(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float tmax, float& visible) const;
  // Transmittance (see above) of the valid rays of a packet (tnear, tfar = tmax and id = lane
  // set by the caller) into out[lane].
  void transmittance16(const int* valid, RTCRay16& rays, QueryContext& ctx, float* out) const;

  // Every instance along the whole ray (see above) and the floor distance, into out.
  void collect(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, Collected& out) const;

  // Distance along the ray to the floor, +inf if it does not reach it (or there is no floor).
  float floor_distance(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir) const {
    if (!has_floor_ || dir.y() == 0.0f) return std::numeric_limits<float>::infinity();
    const float t = (floor_height_ - origin.y()) / dir.y();
    return t > 0.0f ? t : std::numeric_limits<float>::infinity();
  }

  // How far secondary rays start off a surface.
  float offset() const { return offset_; }
  // Distance from p to the bounding box of all instances (0 inside, +inf with no instances).
  float distance_to_bounds(const Eigen::Vector3f& p) const;
  // True when no ray from origin inside the cone of half-angle asin(sin_max) around unit axis
  // can reach the bounding box (conservative: the axis misses the box grown by the cone's
  // widest reach).
  bool cone_misses_bounds(const Eigen::Vector3f& origin, const Eigen::Vector3f& axis, float sin_max) const;

  RTCScene scene() const { return scene_; }

 private:
  struct Slot {
    RTCGeometry geometry = nullptr;
    int vertices = 0, triangles = 0;
    bool ghost = false;
    std::vector<ShadingTriangle> shading;
  };
  bool misses_bounds(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float tmax, float grow) const;

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<Slot> slots_;
  std::vector<float> survival_;  // 1 - opacity per instance
  Eigen::Vector3f lo_, hi_;      // bounding box of all instances
  float offset_ = 1e-4f;
  bool has_floor_ = false;
  float floor_height_ = 0.0f;
};

}  // namespace synopsis::render_detail
