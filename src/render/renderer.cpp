#include "render/renderer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <pmmintrin.h>
#include <string>
#include <vector>
#include <xmmintrin.h>

#include "render/outline.h"
#include "render/sampling.h"
#include "render/shading.h"
#include "render/tracer.h"
#include "util/error.h"
#include "util/limits.h"
#include "util/parallel.h"

namespace synopsis {

using namespace render_detail;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kTile = 16;

// Denormals flushed to zero for the life of the guard, the thread's previous mode restored
// after (with one thread, parallel_for runs the body on the caller's own thread).
class FlushDenormals {
 public:
  FlushDenormals() : saved_(_mm_getcsr()) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }
  ~FlushDenormals() { _mm_setcsr(saved_); }
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

 private:
  unsigned saved_;
};

void check_options(const RenderOptions& o) {
  const int side = int_limit(Limit::kImageSide);
  if (o.width < 1 || o.width > side || o.height < 1 || o.height > side)
    throw InputError("render: the image size must be 1.." + std::to_string(side) + " pixels each way (" +
                     limit_variable(Limit::kImageSide) + " raises it), got " + std::to_string(o.width) + " x " +
                     std::to_string(o.height));
  const std::int64_t pixels = static_cast<std::int64_t>(o.width) * o.height;
  if (pixels > limit(Limit::kImagePixels))
    throw InputError("render: a picture of " + std::to_string(o.width) + " x " + std::to_string(o.height) +
                     " pixels is too large: " + over_limit(Limit::kImagePixels));
  if (o.spp < 1 || o.spp > int_limit(Limit::kSpp))
    throw InputError("render: samples per pixel must be 1.." + std::to_string(int_limit(Limit::kSpp)) + " (" +
                     limit_variable(Limit::kSpp) + " raises it), got " + std::to_string(o.spp));
  if (pixels * o.spp > limit(Limit::kSamples))
    throw InputError("render: " + std::to_string(pixels) + " pixels x " + std::to_string(o.spp) +
                     " samples are too many: " + over_limit(Limit::kSamples));
  if (!(o.filter_radius >= 0.5f && o.filter_radius <= 4.0f))
    throw InputError("render: the filter radius must be 0.5..4 pixels, got " + std::to_string(o.filter_radius));
  if (o.max_layers < 1) throw InputError("render: max_layers must be >= 1");
  if (!o.ink.allFinite() || o.ink.minCoeff() < 0.0f) throw InputError("render: the ink colour must be finite and >= 0");
  if (!(o.crease_angle > 0.0f && o.crease_angle <= 180.0f))
    throw InputError("render: the crease angle must be in (0, 180] degrees");
}

// Everything one render reads, fixed for its duration.
struct Job {
  const World& world;
  const Camera& camera;
  const RenderOptions& options;
  const Tracer& tracer;
  Lighting lighting;
  CameraRays rays;
  PatternTable patterns;
};

// What a thread counts; summed after the parallel part (integer sums: order does not matter).
struct Counts {
  std::int64_t camera = 0, continuation = 0, shadow = 0, ambient = 0, probe = 0, culled = 0;
};

Eigen::Vector3f floor_normal(const Eigen::Vector3f& dir) {
  return dir.y() < 0.0f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f(-Eigen::Vector3f::UnitY());
}

// The first surface and the first opaque surface of a collected centre ray.
CentreSample centre_sample(const Job& job, const Eigen::Vector3f& dir, const Collected& c) {
  const auto& instances = job.world.instances;
  int front = kNoInstance, opaque = kNoInstance;
  float front_t = kInf, opaque_t = kInf;
  for (std::uint64_t m = c.mask; m; m &= m - 1) {  // ascending index: ties go to the lower one
    const int i = std::countr_zero(m);
    const float t = c.nearest[i].t;
    if (t < front_t) front = i, front_t = t;
    if (instances[i].opacity >= 1.0f && t < opaque_t) opaque = i, opaque_t = t;
  }
  const auto layer = [&](int instance, float t) {
    LayerSample s;
    if (c.floor_t <= t && c.floor_t < kInf) {
      s = {kFloorHit, c.floor_t, floor_normal(dir)};
    } else if (instance >= 0) {
      s = {instance, t,
           instance_surface(job.tracer.triangle(instance, c.nearest[instance].prim), c.nearest[instance], dir).shading};
    }
    return s;
  };
  CentreSample s;
  s.front = layer(front, front_t);
  s.opaque = layer(opaque, opaque_t);
  for (std::uint64_t m = c.mask; m; m &= m - 1) {
    const int i = std::countr_zero(m);
    if (instances[i].opacity < 1.0f && c.nearest[i].t < s.opaque.t) s.behind *= 1.0f - instances[i].opacity;
  }
  return s;
}

CentreSample probe(const Job& job, float x, float y, Counts& counts, std::uint64_t* mask) {
  const CameraRay ray = job.rays(x, y);
  Collected c;
  job.tracer.collect(ray.origin, ray.direction, c);
  counts.probe += job.world.instances.empty() ? 0 : 1;
  if (mask) *mask = c.mask;
  return centre_sample(job, ray.direction, c);
}

// The patterns of one pixel's dimensions; those of the first few layers are kept, deeper ones
// (rare: a sample behind four ghosts) are picked again each time.
class PixelPatterns {
 public:
  PixelPatterns(const PatternTable& table, std::uint32_t pixel) : table_(table), pixel_(pixel) {}
  PatternTable::Pick film() const { return table_.pick(pixel_, 0); }
  ShadeSamples shade(int layer, std::uint32_t s) {
    if (layer >= kKept) return samples(picks(layer), s);
    while (kept_ <= layer) {
      layers_[kept_] = picks(kept_);
      ++kept_;
    }
    return samples(layers_[layer], s);
  }

 private:
  static constexpr int kKept = 4;
  using Picks = std::array<PatternTable::Pick, 3>;
  Picks picks(int layer) const {
    const auto d = static_cast<std::uint32_t>(1 + 3 * layer);
    return {table_.pick(pixel_, d), table_.pick(pixel_, d + 1), table_.pick(pixel_, d + 2)};
  }
  static ShadeSamples samples(const Picks& p, std::uint32_t s) { return {{p[0][s], p[1][s]}, p[2][s]}; }

  const PatternTable& table_;
  std::uint32_t pixel_;
  std::array<Picks, kKept> layers_;
  int kept_ = 0;
};

// Traces the occlusion rays the plans ask for, as one packet per kind (key, fill, ambient): a
// pixel's samples start close together, and the light rays also share a direction.
void trace_occlusion(const Job& job, const int* active, ShadePlan* plans, Counts& counts) {
  RTCRay16 rays;
  QueryContext ctx;
  rtcInitIntersectContext(&ctx.rtc);
  for (int r = 0; r < 3; ++r) {
    alignas(64) int valid[kPacket];  // Embree loads it as one vector
    int n = 0;
    for (int k = 0; k < kPacket; ++k) {
      valid[k] = active[k] && plans[k].trace[r] ? -1 : 0;
      if (!valid[k]) continue;
      const ShadePlan& p = plans[k];
      rays.org_x[k] = p.origin.x();
      rays.org_y[k] = p.origin.y();
      rays.org_z[k] = p.origin.z();
      rays.dir_x[k] = p.direction[r].x();
      rays.dir_y[k] = p.direction[r].y();
      rays.dir_z[k] = p.direction[r].z();
      rays.tnear[k] = 0.0f;
      rays.tfar[k] = p.tmax[r];
      rays.time[k] = 0.0f;
      rays.mask[k] = ~0u;
      rays.id[k] = static_cast<unsigned>(k);
      rays.flags[k] = 0;
      ++n;
    }
    if (n == 0) continue;
    ctx.rtc.flags = r < 2 ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    float visible[kPacket];
    job.tracer.transmittance16(valid, rays, ctx, visible);
    for (int k = 0; k < kPacket; ++k)
      if (valid[k]) plans[k].visible[r] = visible[k];
    (r < 2 ? counts.shadow : counts.ambient) += n;
  }
}

// One packet of a pixel's samples in flight: the rays, and per lane what it has gathered.
struct Packet {
  RTCRayHit16 rays;
  QueryContext ctx;
  alignas(64) int valid[kPacket];  // Embree loads it as one vector
  Eigen::Vector3f dir[kPacket], colour[kPacket];
  float through[kPacket];  // the share of the background still seen through what was met
  int layer[kPacket];      // surfaces passed through so far
  Hit hits[kPacket];
  Surface surfaces[kPacket];
  ShadePlan plans[kPacket];
  int shaded[kPacket];
  int active = 0;
};

// Camera rays for samples base .. base + 15 of pixel (x, y) (lanes past n invalid).
void start_packet(const Job& job, int x, int y, const PatternTable::Pick& film, std::uint32_t base, std::uint32_t n,
                  Packet& p) {
  const RenderOptions& o = job.options;
  RTCRayHit16& rays = p.rays;
  p.active = 0;
  for (int k = 0; k < kPacket; ++k) {
    const std::uint32_t s = base + static_cast<std::uint32_t>(k);
    p.valid[k] = s < n ? -1 : 0;
    if (s >= n) continue;
    const Eigen::Vector2f u = film[s];
    const CameraRay ray = job.rays(static_cast<float>(x) + 0.5f + tent(u.x(), o.filter_radius),
                                   static_cast<float>(y) + 0.5f + tent(u.y(), o.filter_radius));
    p.dir[k] = ray.direction;
    rays.ray.org_x[k] = ray.origin.x();
    rays.ray.org_y[k] = ray.origin.y();
    rays.ray.org_z[k] = ray.origin.z();
    rays.ray.dir_x[k] = ray.direction.x();
    rays.ray.dir_y[k] = ray.direction.y();
    rays.ray.dir_z[k] = ray.direction.z();
    rays.ray.tnear[k] = 0.0f;
    rays.ray.tfar[k] = job.tracer.floor_distance(ray.origin, ray.direction);
    rays.ray.time[k] = 0.0f;
    rays.ray.mask[k] = ~0u;
    rays.ray.id[k] = static_cast<unsigned>(k);
    rays.ray.flags[k] = 0;
    rays.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    p.ctx.skip[k] = 0;
    p.colour[k].setZero();
    p.through[k] = 1.0f;
    p.layer[k] = 0;
    ++p.active;
  }
}

// What each lane's hit needs lit: its surface and its shadow and light rays (p.plans).
void plan_hits(const Job& job, PixelPatterns& patterns, std::uint32_t base, Packet& p, Counts& counts) {
  for (int k = 0; k < kPacket; ++k) {
    p.shaded[k] = 0;
    if (!p.valid[k]) continue;
    const Hit& h = p.hits[k] = job.tracer.hit(p.rays, k);
    const std::uint32_t s = base + static_cast<std::uint32_t>(k);
    if (h.instance == kFloorHit) {
      const Eigen::Vector3f origin(p.rays.ray.org_x[k], p.rays.ray.org_y[k], p.rays.ray.org_z[k]);
      Eigen::Vector3f at = origin + h.t * p.dir[k];
      at.y() = job.world.floor.height;
      plan_floor(job.tracer, job.lighting, at, p.dir[k], patterns.shade(p.layer[k], s), p.plans[k]);
    } else if (h.instance >= 0) {
      p.surfaces[k] = instance_surface(job.tracer.triangle(h.instance, h.prim), h, p.dir[k]);
      plan_instance(job.tracer, job.lighting, p.surfaces[k], patterns.shade(p.layer[k], s), p.plans[k]);
    } else {
      continue;
    }
    p.shaded[k] = -1;
    counts.culled += p.plans[k].culled;
  }
}

// Adds each lane's lit hit to its colour; a lane behind a ghost goes on from the hit as the next
// packet's ray, the others are done.
void finish_hits(const Job& job, Packet& p) {
  for (int k = 0; k < kPacket; ++k) {
    if (!p.valid[k]) continue;
    const Hit& h = p.hits[k];
    bool done = true;
    if (h.instance == kFloorHit) {
      const FloorShade f = finish_floor(job.lighting, job.world.floor, p.plans[k]);
      if (job.world.floor.shadow_catcher) {
        p.through[k] *= 1.0f - f.shadow;  // black, premultiplied: adds no colour
      } else {
        p.colour[k] += p.through[k] * f.radiance;
        p.through[k] = 0.0f;
      }
    } else if (h.instance >= 0) {
      const Instance& instance = job.world.instances[h.instance];
      const Eigen::Vector3f c = finish_instance(job.lighting, instance, p.surfaces[k], p.dir[k], p.plans[k]);
      p.colour[k] += (p.through[k] * instance.opacity) * c;
      p.through[k] *= 1.0f - instance.opacity;
      if (instance.opacity < 1.0f && ++p.layer[k] < job.options.max_layers) {
        done = false;
        p.ctx.skip[k] |= std::uint64_t{1} << h.instance;
        p.rays.ray.tnear[k] = h.t;
        p.rays.ray.tfar[k] = job.tracer.floor_distance(
            Eigen::Vector3f(p.rays.ray.org_x[k], p.rays.ray.org_y[k], p.rays.ray.org_z[k]), p.dir[k]);
        p.rays.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      }
    }
    if (done) {
      p.valid[k] = 0;
      --p.active;
    }
  }
}

// The filtered, composited value of pixel (x, y): premultiplied RGBA into out[0..3]. The
// pixel's samples go 16 at a time: camera rays as one packet, then for each surface they meet
// the occlusion packets, then the lanes behind ghosts go on as the next packet.
void shade_pixel(const Job& job, int x, int y, float* out, Counts& counts) {
  const auto pixel = static_cast<std::uint32_t>(y * job.options.width + x);
  const auto n = static_cast<std::uint32_t>(job.options.spp);
  PixelPatterns patterns(job.patterns, pixel);
  const PatternTable::Pick film = patterns.film();
  Packet p;
  rtcInitIntersectContext(&p.ctx.rtc);
  p.ctx.rtc.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  float transmitted = 0.0f;
  for (std::uint32_t base = 0; base < n; base += kPacket) {
    start_packet(job, x, y, film, base, n, p);
    counts.camera += p.active;
    while (p.active > 0) {
      job.tracer.intersect16(p.valid, p.rays, p.ctx);
      plan_hits(job, patterns, base, p, counts);
      trace_occlusion(job, p.shaded, p.plans, counts);
      finish_hits(job, p);
      counts.continuation += p.active;
    }
    for (std::uint32_t k = 0; k < kPacket && base + k < n; ++k) {
      sum += p.colour[k];
      transmitted += p.through[k];
    }
  }
  const float inv = 1.0f / static_cast<float>(n);
  out[0] = sum.x() * inv;
  out[1] = sum.y() * inv;
  out[2] = sum.z() * inv;
  out[3] = (static_cast<float>(n) - transmitted) * inv;
}

}  // namespace

Renderer::Renderer() = default;
Renderer::~Renderer() = default;

Frame Renderer::render(const World& world, const Camera& camera, const RenderOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  validate(world);
  validate(camera);
  check_options(options);
  if (!tracer_ || kernels_ != options.kernels) {
    tracer_ = std::make_unique<Tracer>(options.kernels);
    kernels_ = options.kernels;
  }
  Frame frame;
  frame.stats.build_seconds = tracer_->sync(world);
  const Job job{world,
                camera,
                options,
                *tracer_,
                Lighting(world),
                CameraRays(camera, options.width, options.height),
                PatternTable(static_cast<std::uint32_t>(options.spp), options.seed)};

  const int w = options.width, h = options.height;
  const size_t pixels = static_cast<size_t>(w) * h;
  frame.width = w;
  frame.height = h;
  frame.rgba.assign(4 * pixels, 0.0f);
  frame.depth.assign(pixels, kInf);
  frame.id.assign(pixels, -1);
  frame.rank.assign(pixels, -1);
  frame.normal.assign(pixels, Eigen::Vector3f::Zero());
  frame.mask.assign(pixels, 0);
  std::vector<CentreSample> centres(options.outline ? pixels : 0);

  const auto shade_start = std::chrono::steady_clock::now();
  const int tiles_x = (w + kTile - 1) / kTile, tiles_y = (h + kTile - 1) / kTile;
  std::atomic<int> next_tile{0};
  std::vector<Counts> counts(thread_count());
  parallel_for(thread_count(), [&](int begin, int end) {
    const FlushDenormals flush;
    for (int t = begin; t < end; ++t) {
      Counts local;  // counted here, stored once: neighbouring threads' counters share cache lines
      for (int tile = next_tile++; tile < tiles_x * tiles_y; tile = next_tile++) {
        const int x0 = tile % tiles_x * kTile, y0 = tile / tiles_x * kTile;
        for (int y = y0; y < std::min(y0 + kTile, h); ++y)
          for (int x = x0; x < std::min(x0 + kTile, w); ++x) {
            const size_t i = frame.index(x, y);
            const CentreSample c =
                probe(job, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, local, &frame.mask[i]);
            if (c.front.label != kNoInstance) {
              const Eigen::Vector3f dir =
                  job.rays(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f).direction;
              frame.depth[i] = c.front.t * dir.dot(camera.forward);
              frame.normal[i] = c.front.normal;
              if (c.front.label >= 0) {
                frame.id[i] = world.instances[c.front.label].id;
                frame.rank[i] = world.instances[c.front.label].rank;
              }
            }
            if (options.outline) centres[i] = c;
            shade_pixel(job, x, y, &frame.rgba[4 * i], local);
          }
        if (options.on_tile) options.on_tile((std::min(x0 + kTile, w) - x0) * (std::min(y0 + kTile, h) - y0));
      }
      counts[t] = local;
    }
  });
  frame.stats.shade_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - shade_start).count();

  if (options.outline) {
    const auto outline_start = std::chrono::steady_clock::now();
    Counts outline_counts;
    const Probe centre_probe = [&](float x, float y) {
      const FlushDenormals flush;
      Counts ignored;
      return probe(job, x, y, ignored, nullptr);
    };
    outline_counts.probe = draw_outline(centres, centre_probe, world, camera, options, frame.rgba);
    counts.push_back(outline_counts);
    frame.stats.outline_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - outline_start).count();
  }

  for (const Counts& c : counts) {
    frame.stats.camera_rays += c.camera;
    frame.stats.continuation_rays += c.continuation;
    frame.stats.shadow_rays += c.shadow;
    frame.stats.ambient_rays += c.ambient;
    frame.stats.culled_queries += c.culled;
    frame.stats.probe_rays += c.probe;
  }
  frame.stats.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return frame;
}

Frame render(const World& world, const Camera& camera, const RenderOptions& options) {
  Renderer renderer;
  return renderer.render(world, camera, options);
}

}  // namespace synopsis
