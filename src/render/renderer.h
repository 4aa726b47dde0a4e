// renderer.h — the render stage: a World seen through a Camera, ray traced with Embree into a
// Frame (frame.h): the picture, and per-pixel depth, instance id and rank, normal and instance
// mask for the stages that compose synopsis figures (paper section 6, Figure 13: the key poses
// superimposed, rank 1 opaque, lower ranks as transparent, desaturated ghosts).
//
// Picture. Each pixel averages `spp` samples placed by a correlated multi-jittered pattern and
// pushed through a tent filter of radius `filter_radius` pixels by importance sampling (each
// sample weighs the same, so no sample is splatted into a neighbour and tiles are independent).
// Everything is linear; writers convert to sRGB. A sample follows its camera ray front to back:
//   - a ghost (opacity a < 1) adds T a c and multiplies the path's transmittance T by (1 - a),
//     then the ray goes on behind it with that whole instance skipped: only each ghost's nearest
//     entry counts, so a ghost body shows with opacity a, not darkened by its back faces or
//     other parts of itself (its own limbs do not show through its torso);
//   - an opaque instance or the floor adds T c and ends the path;
//   - nothing: the background shows through, alpha = 1 - T.
//   At most max_layers surfaces are composited (after that the path ends as if it had left).
// Shading c of an instance: the material's base colour lit by the key and fill lights, a GGX
// coat (reflectance 4% head-on, material roughness, never sharper than the light's disc, so
// small lights do not sparkle), the sky/ground ambient with ambient occlusion (one cosine
// direction per sample, occluders within the occlusion distance), and a rim term
// rim x (1 - n.v)^3 x key colour, occluded like the ambient; then desaturated by
// `desaturation`. A light with shadows takes one direction per sample in its disc (soft
// shadows); one without is taken at its centre. Back faces are shaded as front faces, and
// normals are turned to the viewer.
// Shadow and ambient rays are attenuated, not blocked, by ghosts (product of (1 - a) over the
// ghosts crossed, once per instance) and blocked by opaque instances and the floor.
// The floor: diffuse floor colour under the same lights and ambient (its occlusion gives the
// soft contact shadows under feet). With floor.shadow_catcher it is drawn as black with alpha
// = 1 - (its light) / (its light if nothing occluded it), i.e. only its shadows.
//
// Outline (options.outline): ink lines at silhouettes (where the front-most instance changes,
// or ends against the floor or background), self-occlusion contours (depth jumps within one
// instance, e.g. an arm in front of the torso) and creases (normals of neighbouring pixel
// centres more than crease_angle apart), found on the pixel-centre rays, for two layers: the
// first surface, and the first opaque surface (so a pose seen through a ghost keeps its
// lines). Each edge is located to 1/8 pixel by bisecting between the two pixel centres with
// extra rays, and inked at the width (Material::outline, pixels) of the instance in front,
// anti-aliased (one-pixel ramp), at the strength of that instance's opacity (first layer) or of
// the transmittance of the ghosts in front of it (second layer). Ink is composited over the
// picture in `ink` colour.
//
// Determinism. Every random number is a hash of (seed, pixel, sample, dimension), pixels are
// independent, and the Embree tree is built on one thread (tracer.h), so the same world,
// camera and options give the same bytes in every buffer whatever set_thread_count says (on
// one machine: another CPU's Embree kernels may round differently).
//
// Threads: util/parallel.h's thread_count(); tiles of 16 x 16 pixels go to whichever thread is
// free. Each render thread runs with denormals flushed to zero (Embree's advice).
//
// Cost: per sample one camera ray (a pixel's samples go to Embree 16 at a time as a packet),
// one more per ghost crossed, and per surface met up to two shadow rays and one ambient ray,
// traced as packets of the pixel's samples. Floor points that no occluder can reach (the
// figures' bounding box out of every shadowed light's cone and beyond the occlusion distance)
// trace nothing and use the exact mean of n.l over each light's disc. Plus one ray per pixel
// centre, and with the outline three per edge crossing. Measured (tests/bench/render_bench.cpp,
// 2 cores, 7 figures of 19.5k triangles, six of them ghosts): see the benchmark's header.
//
// Errors (InputError): validate(world) and validate(camera) failures; width or height outside
// [1, kImageSide], more than kImagePixels pixels, spp outside [1, kSpp], more than kSamples
// pixels x spp (util/limits.h), filter_radius outside [0.5, 4], max_layers < 1, a negative or
// non-finite ink colour component, crease_angle outside (0, 180].
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>

#include "render/camera.h"
#include "render/frame.h"
#include "render/world.h"

namespace synopsis {

namespace render_detail {
class Tracer;
}

// Which of Embree's vector kernels trace the rays. Embree's kernels for different instruction
// sets round differently in the last bits (approximate reciprocals; FMA in AVX2 and up), and a
// grazing shadow ray can then hit in one and miss in another: a few pixels a picture differ.
//   kPortable  Embree's AVX2 kernels on every CPU that has AVX2 (every x86-64 CPU made since
//              about 2015, AVX-512 ones included), so a picture is the same bytes on each of them.
//              Measured here (AVX-512 CPU): the AVX-512 kernels are ~10% faster.
//   kNative    the widest kernels the CPU has: fastest, same bytes only on the same kind of CPU.
// A CPU without AVX2 runs its best kernels either way.
enum class Kernels { kPortable, kNative };

struct RenderOptions {
  int width = 640;
  int height = 360;
  int spp = 16;
  std::uint64_t seed = 1;
  float filter_radius = 1.0f;  // tent radius, pixels
  int max_layers = 16;         // surfaces a camera path composites at most
  bool outline = false;
  Eigen::Vector3f ink{0.02f, 0.02f, 0.025f};  // linear
  float crease_angle = 55.0f;                 // degrees
  Kernels kernels = Kernels::kPortable;
  // Called from the render threads after each finished tile with its pixel count (a progress
  // bar); must be thread-safe. Not part of the picture.
  std::function<void(int pixels)> on_tile;
};

// Keeps the Embree scene between renders: rendering the same world again (another camera, other
// options) rebuilds nothing, and a mesh re-posed in place (same vertex and triangle counts) has
// only its vertices copied before the tree is rebuilt. Not thread-safe: one render at a time.
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Frame render(const World& world, const Camera& camera, const RenderOptions& options);

 private:
  std::unique_ptr<render_detail::Tracer> tracer_;  // made by the first render, anew if the kernels change
  Kernels kernels_ = Kernels::kPortable;
};

// One-off render (builds the scene and drops it).
Frame render(const World& world, const Camera& camera, const RenderOptions& options);

}  // namespace synopsis
