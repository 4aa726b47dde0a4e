#include "render/tracer.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "util/error.h"

namespace synopsis::render_detail {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

void check_device(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE)
    throw InternalError(std::string("Embree failed to ") + what + " (error " + std::to_string(e) + ")");
}

QueryContext& query(const RTCFilterFunctionNArguments* args) { return *reinterpret_cast<QueryContext*>(args->context); }

// Ghost intersection filter: pass through the ghosts the ray has already composited.
void skip_filter(const RTCFilterFunctionNArguments* args) {
  const QueryContext& q = query(args);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned lane = RTCRayN_id(args->ray, args->N, i);
    const unsigned geom = RTCHitN_geomID(args->hit, args->N, i);
    if (q.skip[lane] >> geom & 1u) args->valid[i] = 0;
  }
}

// Ghost occlusion filter: note the ghost and let the shadow ray go on.
void transmit_filter(const RTCFilterFunctionNArguments* args) {
  QueryContext& q = query(args);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned lane = RTCRayN_id(args->ray, args->N, i);
    q.crossed[lane] |= std::uint64_t{1} << RTCHitN_geomID(args->hit, args->N, i);
    args->valid[i] = 0;
  }
}

// Context filter of collect(): keep each instance's nearest hit, reject everything. Exact ties
// go to the lower triangle index, so the record does not depend on the traversal order.
void collect_filter(const RTCFilterFunctionNArguments* args) {
  QueryContext& q = query(args);
  Collected& c = *q.collected;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    args->valid[i] = 0;
    const unsigned geom = RTCHitN_geomID(args->hit, args->N, i);
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const Hit hit = q.tracer->exact_hit({static_cast<int>(geom), prim, RTCHitN_u(args->hit, args->N, i),
                                         RTCHitN_v(args->hit, args->N, i), RTCRayN_tfar(args->ray, args->N, i)},
                                        {RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
                                         RTCRayN_org_z(args->ray, args->N, i)},
                                        {RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                                         RTCRayN_dir_z(args->ray, args->N, i)});
    const std::uint64_t bit = std::uint64_t{1} << geom;
    Hit& h = c.nearest[geom];
    if (!(c.mask & bit) || hit.t < h.t || (hit.t == h.t && prim < h.prim)) {
      h = hit;
      c.mask |= bit;
    }
  }
}

// Lanes outside `valid` made well-formed and inactive (tnear > tfar). Embree's packet kernels
// skip them by the mask, but a CPU without 16-wide kernels (anything short of AVX-512) runs a
// 16-ray packet through the ray-stream path, which ignores the mask and takes every lane with
// tnear <= tfar as a ray: left as they were, the lanes' leftover or uninitialised values would be
// traced, or trip Embree's own checks.
template <class Rays>
void disable_inactive(const int* valid, Rays& rays) {
  for (int k = 0; k < kPacket; ++k) {
    if (valid[k]) continue;
    rays.org_x[k] = rays.org_y[k] = rays.org_z[k] = 0.0f;
    rays.dir_x[k] = rays.dir_y[k] = 0.0f;
    rays.dir_z[k] = 1.0f;
    rays.tnear[k] = 0.0f;
    rays.tfar[k] = -kInf;
    rays.time[k] = 0.0f;
    rays.mask[k] = 0u;
    rays.id[k] = static_cast<unsigned>(k);
    rays.flags[k] = 0u;
  }
}

}  // namespace

Tracer::Tracer(Kernels kernels) {
  device_ = rtcNewDevice(kernels == Kernels::kPortable ? "threads=1,isa=avx2" : "threads=1");
  if (!device_) throw InternalError("Embree could not create a device");
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
  check_device(device_, "create a scene");
}

Tracer::~Tracer() {
  for (Slot& s : slots_)
    if (s.geometry) rtcReleaseGeometry(s.geometry);
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
}

double Tracer::sync(const World& world) {
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(world.instances.size());
  bool changed = false;
  for (int i = n; i < static_cast<int>(slots_.size()); ++i) {
    rtcDetachGeometry(scene_, static_cast<unsigned>(i));
    rtcReleaseGeometry(slots_[i].geometry);
    changed = true;
  }
  slots_.resize(n);
  survival_.assign(n, 1.0f);
  lo_ = Eigen::Vector3f::Constant(kInf);
  hi_ = Eigen::Vector3f::Constant(-kInf);
  for (int i = 0; i < n; ++i) {
    const Instance& in = world.instances[i];
    const TriangleMesh& mesh = *in.mesh;
    Slot& s = slots_[i];
    const int nv = mesh.vertex_count(), nt = mesh.triangle_count();
    bool fresh = false;
    if (!s.geometry || s.vertices != nv || s.triangles != nt) {
      if (s.geometry) {
        rtcDetachGeometry(scene_, static_cast<unsigned>(i));
        rtcReleaseGeometry(s.geometry);
      }
      s.geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      // Stride 16: Embree reads vertices as 16-byte vectors.
      rtcSetNewGeometryBuffer(s.geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 16, static_cast<size_t>(nv));
      rtcSetNewGeometryBuffer(s.geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, static_cast<size_t>(nt));
      check_device(device_, "allocate mesh buffers");
      s.vertices = nv;
      s.triangles = nt;
      s.ghost = false;
      fresh = true;
    }
    bool modified = fresh;
    auto* vb = static_cast<float*>(rtcGetGeometryBufferData(s.geometry, RTC_BUFFER_TYPE_VERTEX, 0));
    bool same = !fresh;
    for (int v = 0; v < nv && same; ++v)
      same = vb[4 * v] == mesh.positions[v].x() && vb[4 * v + 1] == mesh.positions[v].y() &&
             vb[4 * v + 2] == mesh.positions[v].z();
    if (!same) {
      for (int v = 0; v < nv; ++v) {
        std::memcpy(vb + 4 * v, mesh.positions[v].data(), 3 * sizeof(float));
        vb[4 * v + 3] = 0.0f;
      }
      rtcUpdateGeometryBuffer(s.geometry, RTC_BUFFER_TYPE_VERTEX, 0);
      modified = true;
    }
    auto* ib = static_cast<unsigned*>(rtcGetGeometryBufferData(s.geometry, RTC_BUFFER_TYPE_INDEX, 0));
    static_assert(sizeof(Eigen::Vector3i) == 3 * sizeof(unsigned));
    if (fresh || std::memcmp(ib, mesh.triangles.data(), 3 * sizeof(unsigned) * static_cast<size_t>(nt)) != 0) {
      std::memcpy(ib, mesh.triangles.data(), 3 * sizeof(unsigned) * static_cast<size_t>(nt));
      rtcUpdateGeometryBuffer(s.geometry, RTC_BUFFER_TYPE_INDEX, 0);
      modified = true;
    }
    const bool ghost = in.opacity < 1.0f;
    if (fresh || ghost != s.ghost) {
      rtcSetGeometryIntersectFilterFunction(s.geometry, ghost ? skip_filter : nullptr);
      rtcSetGeometryOccludedFilterFunction(s.geometry, ghost ? transmit_filter : nullptr);
      s.ghost = ghost;
      modified = true;
    }
    if (modified) {
      s.shading.resize(nt);
      for (int t = 0; t < nt; ++t) {
        const Eigen::Vector3i& tri = mesh.triangles[t];
        const Eigen::Vector3f& p0 = mesh.positions[tri[0]];
        s.shading[t] = {p0,
                        mesh.positions[tri[1]] - p0,
                        mesh.positions[tri[2]] - p0,
                        mesh.normals[tri[0]],
                        mesh.normals[tri[1]],
                        mesh.normals[tri[2]]};
      }
      rtcCommitGeometry(s.geometry);
      if (fresh) rtcAttachGeometryByID(scene_, s.geometry, static_cast<unsigned>(i));
      changed = true;
    }
    survival_[i] = 1.0f - in.opacity;
    for (const auto& p : mesh.positions) {
      lo_ = lo_.cwiseMin(p);
      hi_ = hi_.cwiseMax(p);
    }
  }
  if (changed) rtcCommitScene(scene_);
  check_device(device_, "build the scene");
  has_floor_ = world.floor.enabled;
  floor_height_ = world.floor.height;
  // Ray origins move this far off a surface: well above float rounding of positions at the
  // scene's scale (~1e-7 relative), well below anything visible (1e-5 of the scene).
  const float size = n > 0 ? (hi_ - lo_).norm() + lo_.cwiseAbs().cwiseMax(hi_.cwiseAbs()).maxCoeff() : 1.0f;
  offset_ = 1e-5f * std::max(size, 1e-3f);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Hit Tracer::exact_hit(const Hit& embree, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir) const {
  const ShadingTriangle& tri = triangle(embree.instance, embree.prim);
  const Eigen::Vector3d o = origin.cast<double>(), d = dir.cast<double>();
  const Eigen::Vector3d e1 = tri.e1.cast<double>(), e2 = tri.e2.cast<double>();
  const Eigen::Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (!(std::abs(det) > 1e-30)) return embree;
  const Eigen::Vector3d s = o - tri.p0.cast<double>();
  const Eigen::Vector3d q = s.cross(e1);
  const double u = s.dot(p) / det, v = d.dot(q) / det, t = e2.dot(q) / det;
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(t)) return embree;
  // Robust traversal admits hits a hair outside the triangle; keep them on its edge.
  const double uc = std::clamp(u, 0.0, 1.0), vc = std::clamp(v, 0.0, 1.0 - uc);
  return {embree.instance, embree.prim, static_cast<float>(uc), static_cast<float>(vc), static_cast<float>(t)};
}

void Tracer::intersect16(const int* valid, RTCRayHit16& rays, QueryContext& ctx) const {
  disable_inactive(valid, rays.ray);
  rtcIntersect16(valid, scene_, &ctx.rtc, &rays);
}

bool Tracer::misses_bounds(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float tmax, float grow) const {
  float t0 = 0.0f, t1 = tmax;
  const float margin = offset_ + grow;
  for (int a = 0; a < 3; ++a) {
    const float inv = 1.0f / d[a];  // +-inf for an axis-parallel ray: the comparisons still work
    float ta = (lo_[a] - margin - o[a]) * inv, tb = (hi_[a] + margin - o[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);  // std::max drops a NaN from 0 * inf (origin on a slab face)
    t1 = std::min(t1, tb);
    if (t0 > t1) return true;
  }
  return false;
}

bool Tracer::cone_misses_bounds(const Eigen::Vector3f& origin, const Eigen::Vector3f& axis, float sin_max) const {
  if (slots_.empty()) return true;
  // A point of the box seen at angle <= asin(sin_max) from the axis, at distance s <= far, lies
  // within far * sin_max of the axis ray.
  const float far = (origin - lo_).cwiseAbs().cwiseMax((origin - hi_).cwiseAbs()).norm();
  return misses_bounds(origin, axis, kInf, far * sin_max);
}

float Tracer::distance_to_bounds(const Eigen::Vector3f& p) const {
  const Eigen::Vector3f outside = (lo_ - p).cwiseMax(p - hi_).cwiseMax(0.0f);
  return outside.norm();
}

bool Tracer::settle(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float tmax, float& visible) const {
  if (floor_distance(origin, dir) < tmax) {
    visible = 0.0f;
    return true;
  }
  if (slots_.empty() || misses_bounds(origin, dir, tmax, 0.0f)) {
    visible = 1.0f;
    return true;
  }
  return false;
}

void Tracer::transmittance16(const int* valid, RTCRay16& rays, QueryContext& ctx, float* out) const {
  for (int k = 0; k < kPacket; ++k) ctx.crossed[k] = 0;
  disable_inactive(valid, rays);
  rtcOccluded16(valid, scene_, &ctx.rtc, &rays);
  for (int k = 0; k < kPacket; ++k) {
    if (!valid[k]) continue;
    float t = 0.0f;
    if (rays.tfar[k] != -kInf) {
      t = 1.0f;
      for (std::uint64_t m = ctx.crossed[k]; m; m &= m - 1) t *= survival_[std::countr_zero(m)];
    }
    out[k] = t;
  }
}

void Tracer::collect(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, Collected& out) const {
  out.mask = 0;
  out.floor_t = floor_distance(origin, dir);
  if (slots_.empty()) return;
  RTCRayHit rh;
  rh.ray.org_x = origin.x();
  rh.ray.org_y = origin.y();
  rh.ray.org_z = origin.z();
  rh.ray.tnear = 0.0f;
  rh.ray.dir_x = dir.x();
  rh.ray.dir_y = dir.y();
  rh.ray.dir_z = dir.z();
  rh.ray.time = 0.0f;
  rh.ray.tfar = kInf;
  rh.ray.mask = ~0u;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  QueryContext ctx;
  rtcInitIntersectContext(&ctx.rtc);
  ctx.rtc.filter = collect_filter;
  ctx.skip[0] = 0;
  ctx.collected = &out;
  ctx.tracer = this;
  rtcIntersect1(scene_, &ctx.rtc, &rh);
}

}  // namespace synopsis::render_detail
