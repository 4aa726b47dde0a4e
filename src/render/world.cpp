#include "render/world.h"

#include <cmath>
#include <string>

#include "util/error.h"

namespace synopsis {

namespace {

bool non_negative(const Eigen::Vector3f& c) { return c.allFinite() && c.minCoeff() >= 0.0f; }

void check_material(const Material& m, const std::string& where) {
  if (!m.base_colour.allFinite() || m.base_colour.minCoeff() < 0.0f || m.base_colour.maxCoeff() > 1.0f)
    throw InputError(where + ": base colour components must be in [0, 1]");
  if (!(m.roughness >= 0.02f && m.roughness <= 1.0f))
    throw InputError(where + ": roughness must be in [0.02, 1], got " + std::to_string(m.roughness));
  if (!(m.rim >= 0.0f && std::isfinite(m.rim))) throw InputError(where + ": rim must be >= 0");
  if (!(m.outline >= 0.0f && std::isfinite(m.outline))) throw InputError(where + ": outline width must be >= 0");
}

void check_light(const DirectionalLight& l, const char* name) {
  if (!l.direction.allFinite() || l.direction.norm() == 0.0f)
    throw InputError(std::string(name) + " light: the direction must be finite and non-zero");
  if (!non_negative(l.colour)) throw InputError(std::string(name) + " light: the colour must be finite and >= 0");
  if (!(l.angular_radius >= 0.0f && l.angular_radius <= 45.0f))
    throw InputError(std::string(name) + " light: the angular radius must be in [0, 45] degrees");
}

void check_mesh(const TriangleMesh& mesh, const std::string& where) {
  if (mesh.triangles.empty()) throw InputError(where + ": the mesh has no triangles");
  if (mesh.normals.size() != mesh.positions.size())
    throw InputError(where + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                     std::to_string(mesh.positions.size()) + " vertices");
  for (const auto& p : mesh.positions)
    if (!p.allFinite()) throw InputError(where + ": a vertex position is not finite");
  for (const auto& n : mesh.normals)
    if (!n.allFinite()) throw InputError(where + ": a vertex normal is not finite");
  const int v = mesh.vertex_count();
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    if (tri.minCoeff() < 0 || tri.maxCoeff() >= v)
      throw InputError(where + ": triangle " + std::to_string(t) + " refers to a vertex outside [0, " +
                       std::to_string(v) + ")");
  }
}

}  // namespace

void validate(const World& world) {
  if (world.instances.size() > static_cast<size_t>(kMaxInstances))
    throw InputError("render: " + std::to_string(world.instances.size()) + " instances, at most " +
                     std::to_string(kMaxInstances) + " can be drawn together");
  for (size_t i = 0; i < world.instances.size(); ++i) {
    const Instance& in = world.instances[i];
    const std::string where =
        "instance " + std::to_string(i) + (in.material.name.empty() ? "" : " (" + in.material.name + ")");
    if (!in.mesh) throw InputError(where + ": no mesh");
    check_mesh(*in.mesh, where);
    check_material(in.material, where);
    if (!(in.opacity > 0.0f && in.opacity <= 1.0f)) throw InputError(where + ": opacity must be in (0, 1]");
    if (!(in.desaturation >= 0.0f && in.desaturation <= 1.0f))
      throw InputError(where + ": desaturation must be in [0, 1]");
  }
  if (!std::isfinite(world.floor.height)) throw InputError("floor: the height must be finite");
  if (!world.floor.colour.allFinite() || world.floor.colour.minCoeff() < 0.0f || world.floor.colour.maxCoeff() > 1.0f)
    throw InputError("floor: colour components must be in [0, 1]");
  check_light(world.key, "key");
  check_light(world.fill, "fill");
  if (!non_negative(world.ambient.sky) || !non_negative(world.ambient.ground))
    throw InputError("ambient: sky and ground colours must be finite and >= 0");
  if (!(world.ambient.occlusion_distance >= 0.0f && std::isfinite(world.ambient.occlusion_distance)))
    throw InputError("ambient: the occlusion distance must be >= 0");
  if (!non_negative(world.background)) throw InputError("background: the colour must be finite and >= 0");
}

void place_studio_lights(World& world, const Camera& camera) {
  const Eigen::Vector3f up = Eigen::Vector3f::UnitY();
  const Eigen::Vector3f right = camera.right();
  Eigen::Vector3f towards = -camera.forward;  // from the subject towards the camera, level
  towards.y() = 0.0f;
  if (towards.norm() < 1e-3f) {  // looking straight down: "towards the camera" is the image's bottom
    towards = -camera.up;
    towards.y() = 0.0f;
  }
  towards.normalize();
  world.key.direction = (0.8f * towards - 0.6f * right + 1.3f * up).normalized();
  world.key.angular_radius = 4.0f;
  world.key.shadows = true;
  world.fill.direction = (1.0f * towards + 0.9f * right + 0.35f * up).normalized();
  world.fill.angular_radius = 10.0f;
  world.fill.shadows = false;
}

}  // namespace synopsis
