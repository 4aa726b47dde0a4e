// shading.h — the light a sample sees at one surface (the model renderer.h describes):
// lights with soft shadows, a GGX coat, sky/ground ambient with occlusion, rim, desaturation;
// and the floor. Internal to the render stage.
//
// Lights without shadows are taken at their centre direction: sampling their disc would only
// add noise, since no shadow shows its size. A floor point that no occluder can reach (the
// figures' bounding box is out of every shadowed light's cone and farther than the occlusion
// distance) takes the exact mean of n.l over each light's disc, (n.axis)(1 + cos r) / 2,
// instead of a sampled direction: the same expected value, without noise or work.
//
// A shade is split in two so the renderer can trace the occlusion rays of a pixel's 16
// samples as packets: plan_*() picks the light and ambient directions from the caller's random
// numbers and says which of the three occlusion rays (key, fill, ambient) need tracing, with
// the visibility already known for the others (no shadows, below the horizon, culled by the
// floor or the figures' bounding box); the caller traces the rest (Tracer::transmittance16)
// and finish_*() turns the visibilities into radiance. A shade is a pure function of the
// random numbers and the scene.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "render/tracer.h"
#include "render/world.h"

namespace synopsis::render_detail {

// Per-render constants derived from the world.
struct Lighting {
  struct Light {
    Eigen::Vector3f direction;  // unit, towards the light
    Eigen::Vector3f colour;
    float cos_max = 1.0f;  // cosine and sine of the angular radius
    float sin_max = 0.0f;
    bool shadows = true;
    bool on = false;  // colour not black
  };
  Light lights[2];  // key, fill
  Eigen::Vector3f sky, ground;
  float occlusion_distance = 1.0f;

  explicit Lighting(const World& world);
};

// The 2-D random numbers one shade uses, each in [0, 1)^2.
struct ShadeSamples {
  Eigen::Vector2f light[2];
  Eigen::Vector2f ambient;
};

// A hit point on an instance with its geometric and shading normals turned to the viewer (dir is
// the unit ray direction); the shading normal is also kept from facing away from the viewer.
struct Surface {
  Eigen::Vector3f position;
  Eigen::Vector3f geometric;
  Eigen::Vector3f shading;
};
Surface instance_surface(const ShadingTriangle& triangle, const Hit& hit, const Eigen::Vector3f& dir);

// The occlusion rays of one shade: 0 = key, 1 = fill, 2 = ambient. A ray with trace[r] set
// must be traced from origin along direction[r] up to tmax[r] and its transmittance stored in
// visible[r]; the others already hold their visibility. culled counts the rays the bounding box
// or the floor answered. cosine[i] is the floor's n.l for light i.
struct ShadePlan {
  Eigen::Vector3f origin;
  Eigen::Vector3f direction[3];
  float tmax[3];
  float visible[3];
  bool trace[3];
  float cosine[2];
  int culled = 0;
};

void plan_instance(const Tracer& tracer, const Lighting& lighting, const Surface& surface, const ShadeSamples& u,
                   ShadePlan& plan);
// Radiance towards the viewer (linear RGB), already desaturated.
Eigen::Vector3f finish_instance(const Lighting& lighting, const Instance& instance, const Surface& surface,
                                const Eigen::Vector3f& dir, const ShadePlan& plan);

void plan_floor(const Tracer& tracer, const Lighting& lighting, const Eigen::Vector3f& point,
                const Eigen::Vector3f& dir, const ShadeSamples& u, ShadePlan& plan);
struct FloorShade {
  Eigen::Vector3f radiance;
  float shadow = 0.0f;  // 1 - light / unoccluded light, for the shadow catcher
};
FloorShade finish_floor(const Lighting& lighting, const Floor& floor, const ShadePlan& plan);

}  // namespace synopsis::render_detail
