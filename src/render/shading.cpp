#include "render/shading.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "render/sampling.h"

namespace synopsis::render_detail {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kCoatReflectance = 0.04f;  // a dielectric (index ~1.5) seen head-on

float luminance(const Eigen::Vector3f& c) { return 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z(); }

Lighting::Light make_light(const DirectionalLight& l) {
  Lighting::Light out;
  out.direction = l.direction.normalized();
  out.colour = l.colour;
  out.cos_max = std::cos(l.angular_radius * kPi / 180.0f);
  out.sin_max = std::sin(l.angular_radius * kPi / 180.0f);
  out.shadows = l.shadows;
  out.on = l.colour.maxCoeff() > 0.0f;
  return out;
}

// The direction a sample uses for a light: one in its disc if it casts shadows, else the centre.
Eigen::Vector3f light_direction(const Lighting::Light& light, const Eigen::Vector2f& u) {
  return light.shadows && light.cos_max < 1.0f ? in_cone(light.direction, light.cos_max, u) : light.direction;
}

// The GGX coat's reflected radiance per unit light colour, divided by n.l: pi D G F / (4 n.l n.v),
// for GGX alpha `alpha`.
float coat(const Eigen::Vector3f& n, const Eigen::Vector3f& v, const Eigen::Vector3f& l, float alpha, float nl,
           float nv) {
  const Eigen::Vector3f h = (v + l).normalized();
  const float nh = std::max(n.dot(h), 0.0f), vh = std::max(v.dot(h), 0.0f);
  const float a2 = alpha * alpha;
  const float d = nh * nh * (a2 - 1.0f) + 1.0f;
  const float distribution = a2 / (kPi * d * d);
  const float k = 0.5f * alpha;
  const float masking = nl / (nl * (1.0f - k) + k) * (nv / (nv * (1.0f - k) + k));
  const float m = 1.0f - vh, m2 = m * m;
  const float fresnel = kCoatReflectance + (1.0f - kCoatReflectance) * (m2 * m2 * m);
  return kPi * distribution * masking * fresnel / (4.0f * nl * nv);
}

}  // namespace

Lighting::Lighting(const World& world)
    : lights{make_light(world.key), make_light(world.fill)}, sky(world.ambient.sky), ground(world.ambient.ground) {
  occlusion_distance = world.ambient.occlusion_distance;
  if (occlusion_distance == 0.0f) {
    float tallest = 0.0f;
    for (const Instance& in : world.instances) {
      float lo = kInf, hi = -kInf;
      for (const auto& p : in.mesh->positions) {
        lo = std::min(lo, p.y());
        hi = std::max(hi, p.y());
      }
      tallest = std::max(tallest, hi - lo);
    }
    occlusion_distance = tallest > 0.0f ? 0.25f * tallest : 1.0f;
  }
}

Surface instance_surface(const ShadingTriangle& tri, const Hit& hit, const Eigen::Vector3f& dir) {
  Surface s;
  // From the barycentrics rather than origin + t dir: the error is then that of the vertices,
  // not of a distance from a far eye.
  s.position = tri.p0 + hit.u * tri.e1 + hit.v * tri.e2;
  Eigen::Vector3f ng = tri.e1.cross(tri.e2);
  ng = ng.squaredNorm() > 0.0f ? ng.normalized() : Eigen::Vector3f(-dir);
  if (ng.dot(dir) > 0.0f) ng = -ng;
  Eigen::Vector3f ns = (1.0f - hit.u - hit.v) * tri.n0 + hit.u * tri.n1 + hit.v * tri.n2;
  ns = ns.squaredNorm() > 0.0f ? ns.normalized() : ng;
  if (ns.dot(ng) < 0.0f) ns = -ns;
  // Interpolated normals can face away from the eye near a smooth silhouette; tilt them back
  // just past perpendicular so lighting stays continuous there instead of going black.
  const float nv = -ns.dot(dir);
  if (nv < 0.02f) ns = (ns - (0.02f - nv) * dir).normalized();
  s.geometric = ng;
  s.shading = ns;
  return s;
}

namespace {

// Fills ray r of the plan: traced, or settled here by the floor or the bounding box.
void plan_ray(const Tracer& tracer, ShadePlan& plan, int r, const Eigen::Vector3f& direction, float tmax) {
  plan.direction[r] = direction;
  plan.tmax[r] = tmax;
  plan.trace[r] = !tracer.settle(plan.origin, direction, tmax, plan.visible[r]);
  plan.culled += !plan.trace[r];
}

void no_ray(ShadePlan& plan, int r, const Eigen::Vector3f& direction, float visible) {
  plan.direction[r] = direction;
  plan.visible[r] = visible;
  plan.trace[r] = false;
}

}  // namespace

void plan_instance(const Tracer& tracer, const Lighting& lighting, const Surface& s, const ShadeSamples& u,
                   ShadePlan& plan) {
  const Eigen::Vector3f& n = s.shading;
  plan.origin = s.position + tracer.offset() * s.geometric;
  plan.culled = 0;
  for (int i = 0; i < 2; ++i) {
    const Lighting::Light& light = lighting.lights[i];
    const Eigen::Vector3f l = light.on ? light_direction(light, u.light[i]) : light.direction;
    if (!light.on || n.dot(l) <= 0.0f) {
      no_ray(plan, i, l, 0.0f);
    } else if (!light.shadows) {
      no_ray(plan, i, l, 1.0f);
    } else if (s.geometric.dot(l) <= 0.0f) {
      no_ray(plan, i, l, 0.0f);  // below the triangle itself: the body shadows it
    } else {
      plan_ray(tracer, plan, i, l, kInf);
    }
  }
  const Eigen::Vector3f w = cosine_hemisphere(n, u.ambient);
  if (s.geometric.dot(w) > 0.0f) plan_ray(tracer, plan, 2, w, lighting.occlusion_distance);
  else no_ray(plan, 2, w, 0.0f);
}

Eigen::Vector3f finish_instance(const Lighting& lighting, const Instance& instance, const Surface& s,
                                const Eigen::Vector3f& dir, const ShadePlan& plan) {
  const Material& m = instance.material;
  const Eigen::Vector3f& n = s.shading;
  const Eigen::Vector3f view = -dir;
  const float nv = std::max(n.dot(view), 1e-3f);
  const Eigen::Vector3f diffuse = (1.0f - kCoatReflectance) * m.base_colour;
  Eigen::Vector3f radiance = Eigen::Vector3f::Zero();
  for (int i = 0; i < 2; ++i) {
    if (plan.visible[i] == 0.0f) continue;
    const Eigen::Vector3f& l = plan.direction[i];
    const float nl = n.dot(l);
    // A glossy coat sees the light's disc, not a point: no highlight narrower than the disc,
    // whose few samples would otherwise sparkle.
    const float alpha = std::max(m.roughness * m.roughness, lighting.lights[i].sin_max);
    radiance += (plan.visible[i] * nl) * lighting.lights[i].colour.cwiseProduct(
                                             diffuse + Eigen::Vector3f::Constant(coat(n, view, l, alpha, nl, nv)));
  }
  const float open = plan.visible[2];
  if (open > 0.0f) {
    radiance += open * m.base_colour.cwiseProduct(plan.direction[2].y() >= 0.0f ? lighting.sky : lighting.ground);
    const float edge = 1.0f - nv;
    radiance += (open * m.rim * edge * edge * edge) * lighting.lights[0].colour;
  }
  return radiance + instance.desaturation * (Eigen::Vector3f::Constant(luminance(radiance)) - radiance);
}

void plan_floor(const Tracer& tracer, const Lighting& lighting, const Eigen::Vector3f& point,
                const Eigen::Vector3f& dir, const ShadeSamples& u, ShadePlan& plan) {
  const Eigen::Vector3f n = dir.y() < 0.0f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f(-Eigen::Vector3f::UnitY());
  plan.origin = point + tracer.offset() * n;
  plan.culled = 0;
  // Out of reach of every occluder: exact means, no rays.
  bool reachable = tracer.distance_to_bounds(point) < lighting.occlusion_distance;
  for (int i = 0; i < 2 && !reachable; ++i) {
    const Lighting::Light& light = lighting.lights[i];
    const float axis = n.dot(light.direction);
    if (light.on && axis > -light.sin_max)  // some of the disc is above the floor's horizon
      reachable = axis < light.sin_max ||
                  (light.shadows && !tracer.cone_misses_bounds(plan.origin, light.direction, light.sin_max));
  }
  if (!reachable) {
    for (int i = 0; i < 2; ++i) {
      const Lighting::Light& light = lighting.lights[i];
      no_ray(plan, i, light.direction, light.on ? 1.0f : 0.0f);
      plan.cosine[i] = light.on ? std::max(0.0f, n.dot(light.direction) * 0.5f * (1.0f + light.cos_max)) : 0.0f;
    }
    no_ray(plan, 2, n, 1.0f);
    plan.culled = 3;
    return;
  }
  for (int i = 0; i < 2; ++i) {
    const Lighting::Light& light = lighting.lights[i];
    const Eigen::Vector3f l = light.on ? light_direction(light, u.light[i]) : light.direction;
    plan.cosine[i] = std::max(0.0f, n.dot(l));
    if (!light.on || plan.cosine[i] == 0.0f) no_ray(plan, i, l, 0.0f);
    else if (!light.shadows) no_ray(plan, i, l, 1.0f);
    else plan_ray(tracer, plan, i, l, kInf);
  }
  // The floor sees only the sky; nothing farther than the occlusion distance can occlude it.
  if (tracer.distance_to_bounds(point) < lighting.occlusion_distance) {
    plan_ray(tracer, plan, 2, cosine_hemisphere(n, u.ambient), lighting.occlusion_distance);
  } else {
    no_ray(plan, 2, n, 1.0f);
    plan.culled += 1;
  }
}

FloorShade finish_floor(const Lighting& lighting, const Floor& floor, const ShadePlan& plan) {
  Eigen::Vector3f lit = Eigen::Vector3f::Zero(), unoccluded = Eigen::Vector3f::Zero();
  for (int i = 0; i < 2; ++i) {
    const Lighting::Light& light = lighting.lights[i];
    const float nl = plan.cosine[i];
    if (!light.on || nl <= 0.0f) continue;
    lit += (plan.visible[i] * nl) * light.colour;
    unoccluded += nl * light.colour;
  }
  lit += plan.visible[2] * lighting.sky;
  unoccluded += lighting.sky;
  FloorShade out;
  out.radiance = floor.colour.cwiseProduct(lit);
  const float full = luminance(unoccluded);
  out.shadow = full > 0.0f ? std::clamp(1.0f - luminance(lit) / full, 0.0f, 1.0f) : 0.0f;
  return out;
}

}  // namespace synopsis::render_detail
