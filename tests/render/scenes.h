// scenes.h — small procedural meshes for the render tests and benchmark: quads, spheres and a
// human-sized capsule figure (11 closed parts, ~20k triangles at the default detail), so the
// renderer can be tested and measured without the rig.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "rig/mesh.h"

namespace synopsis::testing {

// Appends `part` to `mesh` (indices shifted).
inline void append(TriangleMesh& mesh, const TriangleMesh& part) {
  const int base = mesh.vertex_count();
  mesh.positions.insert(mesh.positions.end(), part.positions.begin(), part.positions.end());
  mesh.normals.insert(mesh.normals.end(), part.normals.begin(), part.normals.end());
  for (const auto& t : part.triangles) mesh.triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

// A one-sided square of side `size` centred at `centre`, spanned by unit u and v; its normal
// is u x v (counter-clockwise seen from that side).
inline TriangleMesh quad(const Eigen::Vector3f& centre, float size, const Eigen::Vector3f& u,
                         const Eigen::Vector3f& v) {
  TriangleMesh m;
  const float h = 0.5f * size;
  m.positions = {centre - h * u - h * v, centre + h * u - h * v, centre + h * u + h * v, centre - h * u + h * v};
  m.normals.assign(4, u.cross(v).normalized());
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// A closed capsule around the segment a-b: a cylinder of radius r with hemispherical caps;
// `segments` around, `rings` per cap.
inline TriangleMesh capsule(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r, int segments = 32,
                            int rings = 12) {
  TriangleMesh m;
  Eigen::Vector3f axis = b - a;
  const float length = axis.norm();
  axis = length > 0.0f ? Eigen::Vector3f(axis / length) : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f helper = std::abs(axis.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f e1 = axis.cross(helper).normalized(), e2 = axis.cross(e1);
  // Latitudes from the a pole (-pi/2) to the b pole (+pi/2); the equator is doubled, once per cap.
  std::vector<std::pair<float, const Eigen::Vector3f*>> lats;
  for (int i = 0; i <= rings; ++i)
    lats.push_back(
        {-0.5f * std::numbers::pi_v<float> * (1.0f - static_cast<float>(i) / static_cast<float>(rings)), &a});
  for (int i = 0; i <= rings; ++i)
    lats.push_back({0.5f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(rings), &b});
  const int cols = segments + 1;
  for (const auto& [lat, centre] : lats)
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * std::numbers::pi_v<float> * static_cast<float>(s) / static_cast<float>(segments);
      const Eigen::Vector3f n = std::cos(lat) * (std::cos(phi) * e1 + std::sin(phi) * e2) + std::sin(lat) * axis;
      m.positions.push_back(*centre + r * n);
      m.normals.push_back(n.normalized());
    }
  const int rows = static_cast<int>(lats.size());
  for (int i = 0; i + 1 < rows; ++i)
    for (int s = 0; s < segments; ++s) {
      const int p = i * cols + s, q = p + cols;
      // Counter-clockwise seen from outside: latitude grows towards b, longitude turns e1 -> e2.
      m.triangles.push_back({p, p + 1, q + 1});
      m.triangles.push_back({p, q + 1, q});
    }
  return m;
}

inline TriangleMesh sphere(const Eigen::Vector3f& centre, float r, int segments = 32, int rings = 16) {
  return capsule(centre, centre, r, segments, rings);
}

// A capsule person about 1.8 tall standing on y = 0 at (x, 0, z), facing +X, in a walking pose
// at `phase` (radians). detail scales the tessellation (1 gives ~20k triangles).
inline TriangleMesh figure(float x, float z, float phase, float detail = 1.0f) {
  const int seg = std::max(6, static_cast<int>(32 * detail)), rings = std::max(3, static_cast<int>(12 * detail));
  const Eigen::Vector3f root(x, 0.0f, z);
  const auto at = [&](float fx, float fy, float fz) -> Eigen::Vector3f { return root + Eigen::Vector3f(fx, fy, fz); };
  const float swing = 0.45f * std::sin(phase), knee = 0.35f * (1.0f + std::cos(phase));
  TriangleMesh m;
  const Eigen::Vector3f pelvis = at(0.0f, 0.95f, 0.0f), neck = at(0.05f, 1.5f, 0.0f);
  append(m, capsule(pelvis, neck, 0.15f, seg, rings));               // torso
  append(m, sphere(at(0.08f, 1.68f, 0.0f), 0.12f, seg, rings + 2));  // head
  for (int side = -1; side <= 1; side += 2) {
    const float s = static_cast<float>(side), sw = s * swing;
    const Eigen::Vector3f hip = at(0.0f, 0.92f, 0.1f * s);
    const Eigen::Vector3f knee_p = hip + 0.45f * Eigen::Vector3f(std::sin(sw), -std::cos(sw), 0.0f);
    const float shin = sw - (sw < 0.0f ? knee : 0.1f);
    const Eigen::Vector3f ankle = knee_p + 0.43f * Eigen::Vector3f(std::sin(shin), -std::cos(shin), 0.0f);
    append(m, capsule(hip, knee_p, 0.075f, seg, rings));                                          // thigh
    append(m, capsule(knee_p, ankle, 0.06f, seg, rings));                                         // shin
    append(m, capsule(ankle, ankle + Eigen::Vector3f(0.16f, -0.02f, 0.0f), 0.045f, seg, rings));  // foot
    const Eigen::Vector3f shoulder = at(0.04f, 1.42f, 0.2f * s);
    const Eigen::Vector3f elbow = shoulder + 0.3f * Eigen::Vector3f(-std::sin(sw), -std::cos(sw), 0.05f * s);
    const Eigen::Vector3f wrist =
        elbow + 0.27f * Eigen::Vector3f(-std::sin(sw) + 0.5f, -std::cos(sw), 0.0f).normalized();
    append(m, capsule(shoulder, elbow, 0.05f, seg, rings));  // upper arm
    append(m, capsule(elbow, wrist, 0.042f, seg, rings));    // forearm
  }
  return m;
}

}  // namespace synopsis::testing
