// The renderer against raw Embree on one scene: 7 capsule figures of 19.5k triangles each
// (tests/render/scenes.h) walking in a row, rank 1 opaque, the other six ghosts (opacity 0.35,
// desaturation 0.7), floor, studio lights, automatic framing. Args = width, height, spp; every
// benchmark uses thread_count() threads (all cores unless SYNOPSIS_THREADS is set).
//   Render        the full renderer; counters: rays traced per second (every ray handed to
//                 Embree: camera, continuation, shadow, ambient, pixel-centre probes), and
//                 rays_vs_raw = that / the raw rate for the same mix of ray kinds (below).
//   RawPrimary    plain rtcIntersect1 over the same camera samples (16 per pixel, jittered,
//                 no filters: the ghosts traced as opaque), no shading.
//   RawShadow     plain rtcOccluded1 from the first hits of those rays towards the key light.
// The raw rate for the renderer's mix is N / (N_intersect / R_primary + N_occlusion / R_shadow).
// Outline adds the ink pass to Render.
//
// Measured (Release, 2 vCPU AVX-512 VM shared with other jobs, runs started when it was idle;
// the spread is run-to-run noise):
//   1920x1080x16  RawPrimary 14-16 Mrays/s, RawShadow 17-17.5; Render 6.7-7.0 s, 12.0-12.4
//                 Mrays/s = 0.72-0.81 of raw for its mix (33M camera, 11M continuation, 17.6M
//                 shadow, 16.6M ambient, 2.1M probe rays; 63M shadow/ambient queries culled);
//                 with the outline 7.1-7.8 s (the ink pass itself 0.1-0.2 s).
//   960x540x16    Render 1.7-1.9 s (0.63-0.71 of raw); on one thread 3.3 s (0.63 of raw).
// Per ray the renderer's camera rays (16-wide packets) cost a third of a raw rtcIntersect1;
// its shadow and ambient rays cost about 1.8x a raw rtcOccluded1, because they go on through
// ghosts (six of the seven bodies) and ambient directions are incoherent.
#include <atomic>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <embree3/rtcore.h>
#include <limits>
#include <map>
#include <pmmintrin.h>
#include <vector>
#include <xmmintrin.h>

#include "../render/scenes.h"
#include "render/framing.h"
#include "render/renderer.h"
#include "render/tracer.h"
#include "util/parallel.h"

namespace synopsis {
namespace {

struct Scene {
  std::vector<TriangleMesh> meshes;
  World world;
  Camera camera;
};

const Scene& scene(float aspect) {
  static std::map<float, Scene> scenes;
  auto [it, fresh] = scenes.try_emplace(aspect);
  Scene& s = it->second;
  if (!fresh) return s;
  FramingRequest framing;
  for (int i = 0; i < 7; ++i) {
    s.meshes.push_back(testing::figure(0.55f * static_cast<float>(i), 0.1f * std::sin(static_cast<float>(i)),
                                       0.9f * static_cast<float>(i)));
    framing.trajectory.push_back({0.55f * static_cast<float>(i), 0.95f, 0.0f});
  }
  const int ranks[7] = {4, 2, 6, 1, 5, 3, 7};
  for (int i = 0; i < 7; ++i) {
    Instance in;
    in.mesh = &s.meshes[i];
    in.id = i;
    in.rank = ranks[i];
    in.material.base_colour = {0.55f, 0.3f, 0.18f};
    if (ranks[i] > 1) {
      in.opacity = 0.35f;
      in.desaturation = 0.7f;
    }
    s.world.instances.push_back(in);
    for (const auto& p : s.meshes[i].positions) framing.points.push_back(p);
  }
  framing.aspect = aspect;
  s.camera = frame_motion(framing).camera;
  place_studio_lights(s.world, s.camera);
  return s;
}

void configure_threads() {
  if (const char* t = std::getenv("SYNOPSIS_THREADS")) set_thread_count(std::atoi(t));
}

// The renderer's last numbers, for the comparison.
struct Mix {
  double intersect = 0, occlusion = 0;  // rays of each kind
  double primary_rate = 0, shadow_rate = 0;
};
std::map<long, Mix> mixes;
long key(const benchmark::State& state) { return state.range(0) * 1000000 + state.range(1) * 100 + state.range(2); }

void Render(benchmark::State& state, bool outline) {
  configure_threads();
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const Scene& s = scene(static_cast<float>(w) / static_cast<float>(h));
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.spp = static_cast<int>(state.range(2));
  o.outline = outline;
  Renderer renderer;
  renderer.render(s.world, s.camera, o);  // the scene build is not what is measured
  RenderStats last;
  double trace_seconds = 0;
  std::int64_t rays = 0;
  for (auto _ : state) {
    const Frame f = renderer.render(s.world, s.camera, o);
    last = f.stats;
    trace_seconds += f.stats.shade_seconds + f.stats.outline_seconds;
    rays += f.stats.rays();
  }
  state.counters["Mrays_per_s"] = static_cast<double>(rays) / trace_seconds * 1e-6;
  state.counters["camera"] = static_cast<double>(last.camera_rays);
  state.counters["continuation"] = static_cast<double>(last.continuation_rays);
  state.counters["shadow"] = static_cast<double>(last.shadow_rays);
  state.counters["ambient"] = static_cast<double>(last.ambient_rays);
  state.counters["probe"] = static_cast<double>(last.probe_rays);
  state.counters["culled"] = static_cast<double>(last.culled_queries);
  state.counters["shade_s"] = last.shade_seconds;
  state.counters["outline_s"] = last.outline_seconds;
  const Mix& m = mixes[key(state)];
  if (m.primary_rate > 0 && m.shadow_rate > 0) {
    const double n_intersect = static_cast<double>(last.camera_rays + last.continuation_rays + last.probe_rays);
    const double n_occlusion = static_cast<double>(last.shadow_rays + last.ambient_rays);
    const double raw = (n_intersect + n_occlusion) / (n_intersect / m.primary_rate + n_occlusion / m.shadow_rate);
    state.counters["raw_mix_Mrays_per_s"] = raw * 1e-6;
    state.counters["rays_vs_raw"] = static_cast<double>(rays) / trace_seconds / raw;
  }
}

// Raw loops: the same Embree scene (tracer.h) with every instance opaque, so no filter runs.
struct Raw {
  World world;
  render_detail::Tracer tracer;
  std::vector<Eigen::Vector3f> origins;  // first hits (meshes and floor) of the camera samples
  Eigen::Vector3f light;
  explicit Raw(const Scene& s) : world(s.world) {
    for (Instance& in : world.instances) in.opacity = 1.0f;
    tracer.sync(world);
    light = world.key.direction.normalized();
  }
};

template <class Body>
double timed_tiles(int w, int h, Body body) {
  std::atomic<int> next{0};
  const int tiles = (h + 15) / 16;
  const auto start = std::chrono::steady_clock::now();
  parallel_for(thread_count(), [&](int, int) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    for (int t = next++; t < tiles; t = next++)
      for (int y = 16 * t; y < std::min(h, 16 * t + 16); ++y)
        for (int x = 0; x < w; ++x) body(x, y);
  });
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A jittered sample position in [0, 1): cheap, decorrelated enough for timing.
float jitter(std::uint32_t i) {
  i ^= i >> 16;
  i *= 0x7feb352du;
  i ^= i >> 15;
  i *= 0x846ca68bu;
  i ^= i >> 16;
  return static_cast<float>(i >> 8) * (1.0f / 16777216.0f);
}

// Sample k of pixel (x, y) on a jittered grid x grid pattern, the same in both raw loops.
CameraRay sample_ray(const CameraRays& rays, int x, int y, int k, int grid, std::uint32_t id) {
  const float g = static_cast<float>(grid);
  return rays(static_cast<float>(x) + (static_cast<float>(k % grid) + jitter(2 * id)) / g,
              static_cast<float>(y) + (static_cast<float>(k / grid) + jitter(2 * id + 1)) / g);
}

// A plain Embree ray along r up to tfar, with no hit yet.
RTCRayHit ray_hit(const CameraRay& r, float tfar) {
  RTCRayHit rh;
  rh.ray.org_x = r.origin.x();
  rh.ray.org_y = r.origin.y();
  rh.ray.org_z = r.origin.z();
  rh.ray.dir_x = r.direction.x();
  rh.ray.dir_y = r.direction.y();
  rh.ray.dir_z = r.direction.z();
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = tfar;
  rh.ray.time = 0.0f;
  rh.ray.mask = ~0u;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

void RawPrimary(benchmark::State& state) {
  configure_threads();
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1)),
            spp = static_cast<int>(state.range(2));
  const Scene& s = scene(static_cast<float>(w) / static_cast<float>(h));
  Raw raw(s);
  const CameraRays rays(s.camera, w, h);
  const int grid = static_cast<int>(std::ceil(std::sqrt(static_cast<float>(spp))));
  std::vector<std::int64_t> hits(static_cast<size_t>(w) * h);
  double seconds = 0;
  for (auto _ : state) {
    seconds += timed_tiles(w, h, [&](int x, int y) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      std::int64_t n = 0;
      for (int k = 0; k < spp; ++k) {
        const auto id = static_cast<std::uint32_t>((y * w + x) * spp + k);
        const CameraRay r = sample_ray(rays, x, y, k, grid, id);
        RTCRayHit rh = ray_hit(r, std::numeric_limits<float>::infinity());
        rtcIntersect1(raw.tracer.scene(), &ctx, &rh);
        n += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
      hits[static_cast<size_t>(y) * w + x] = n;
    });
  }
  const double rays_traced = static_cast<double>(state.iterations()) * w * h * spp;
  state.counters["Mrays_per_s"] = rays_traced / seconds * 1e-6;
  mixes[key(state)].primary_rate = rays_traced / seconds;
}

void RawShadow(benchmark::State& state) {
  configure_threads();
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1)),
            spp = static_cast<int>(state.range(2));
  const Scene& s = scene(static_cast<float>(w) / static_cast<float>(h));
  Raw raw(s);
  const CameraRays rays(s.camera, w, h);
  const int grid = static_cast<int>(std::ceil(std::sqrt(static_cast<float>(spp))));
  // First hits of the camera samples (meshes or floor), slightly off the surface.
  std::vector<Eigen::Vector3f> origins(static_cast<size_t>(w) * h * spp, Eigen::Vector3f::Constant(std::nanf("")));
  timed_tiles(w, h, [&](int x, int y) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (int k = 0; k < spp; ++k) {
      const auto id = static_cast<std::uint32_t>((y * w + x) * spp + k);
      const CameraRay r = sample_ray(rays, x, y, k, grid, id);
      RTCRayHit rh = ray_hit(r, raw.tracer.floor_distance(r.origin, r.direction));
      rtcIntersect1(raw.tracer.scene(), &ctx, &rh);
      if (rh.ray.tfar == std::numeric_limits<float>::infinity()) continue;
      Eigen::Vector3f n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) n = Eigen::Vector3f::UnitY();
      n.normalize();
      if (n.dot(r.direction) > 0) n = -n;
      origins[id] = r.origin + rh.ray.tfar * r.direction + raw.tracer.offset() * n;
    }
  });
  double seconds = 0;
  std::int64_t traced = 0;
  for (auto _ : state) {
    std::atomic<std::int64_t> count{0};
    seconds += timed_tiles(w, h, [&](int x, int y) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      std::int64_t n = 0;
      for (int k = 0; k < spp; ++k) {
        const Eigen::Vector3f& o = origins[static_cast<size_t>((y * w + x) * spp + k)];
        if (std::isnan(o.x())) continue;
        RTCRay ray;
        ray.org_x = o.x();
        ray.org_y = o.y();
        ray.org_z = o.z();
        ray.dir_x = raw.light.x();
        ray.dir_y = raw.light.y();
        ray.dir_z = raw.light.z();
        ray.tnear = 0.0f;
        ray.tfar = std::numeric_limits<float>::infinity();
        ray.time = 0.0f;
        ray.mask = ~0u;
        ray.id = 0;
        ray.flags = 0;
        rtcOccluded1(raw.tracer.scene(), &ctx, &ray);
        ++n;
      }
      count += n;
    });
    traced += count;
  }
  state.counters["Mrays_per_s"] = static_cast<double>(traced) / seconds * 1e-6;
  mixes[key(state)].shadow_rate = static_cast<double>(traced) / seconds;
}

void RenderPlain(benchmark::State& state) { Render(state, false); }
void RenderOutline(benchmark::State& state) { Render(state, true); }

// Raw loops first: Render reads their rates.
BENCHMARK(RawPrimary)
    ->Args({960, 540, 16})
    ->Args({1920, 1080, 16})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(RawShadow)
    ->Args({960, 540, 16})
    ->Args({1920, 1080, 16})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(RenderPlain)
    ->Args({960, 540, 16})
    ->Args({1920, 1080, 16})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(RenderOutline)->Args({1920, 1080, 16})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace synopsis

BENCHMARK_MAIN();
