#include "rig/obj_rig.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "rig/bone_heat.h"
#include "rig/bones.h"
#include "rig/obj_mesh.h"
#include "rig/pose_fit.h"
#include "util/error.h"
#include "util/json_reader.h"
#include "util/text_scanner.h"

namespace synopsis {

namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

// Heat diffusion leaves every bone a trace everywhere; weights at or below this share of a
// vertex are dropped (see the influences below), traces only add noise to the skinning.
constexpr double kSmallestWeight = 0.01;

[[noreturn]] void fail(const std::string& file, const std::string& what) { throw InputError(file, 0, 0, what); }

// "'a', 'b', 'c' and 4 more": at most `shown` names, for a one-line message.
std::string name_list(const std::vector<std::string>& names, size_t shown) {
  std::string out;
  for (size_t i = 0; i < names.size() && i < shown; ++i) out += (i ? ", '" : "'") + names[i] + "'";
  if (names.size() > shown) out += " and " + std::to_string(names.size() - shown) + " more";
  return out;
}

// A rigid-or-stretching map that carries a mesh bone onto the skeleton's bone.
struct BoneFit {
  Vector3d mesh_start = Vector3d::Zero(), bind_start = Vector3d::Zero();
  Eigen::Matrix3d linear = Eigen::Matrix3d::Identity();
  Vector3d operator()(const Vector3d& x) const { return bind_start + linear * (x - mesh_start); }
};

// Turn d_mesh onto d_bind and scale along it by their length ratio (perpendicular sizes kept).
BoneFit stretch(const Vector3d& mesh_start, const Vector3d& mesh_end, const Vector3d& bind_start,
                const Vector3d& bind_end) {
  const Vector3d dm = mesh_end - mesh_start, db = bind_end - bind_start;
  const Vector3d u = dm.normalized();
  const Eigen::Matrix3d along = Eigen::Matrix3d::Identity() + (db.norm() / dm.norm() - 1.0) * u * u.transpose();
  BoneFit fit;
  fit.mesh_start = mesh_start;
  fit.bind_start = bind_start;
  fit.linear = Eigen::Quaterniond::FromTwoVectors(dm, db).toRotationMatrix() * along;
  return fit;
}

}  // namespace

JointMap parse_joint_map(const std::string& file, const std::string& text) {
  const JsonReader reader(file, text);
  const JsonObject root = reader.root();
  JointMap map;
  map.file = file;
  root.text("comment", "");
  if (!root.has("reference_points")) root.fail("reference_points", "the file of the mesh's joint points (a path)");
  map.points = (fs::path(file).parent_path() / root.string("reference_points", "")).string();
  if (!root.has("joints")) root.fail("joints", "an object of skeleton joint name -> reference point name");
  map.joints = root.string_map("joints");
  map.end_sites = root.string_map("end_sites");
  map.keep_proportions = root.strings("keep_proportions");
  root.reject_unknown_keys();
  return map;
}

JointMap read_joint_map(const std::string& path) {
  return parse_joint_map(path, read_text_file(path, Limit::kSettingsBytes));
}

ReferencePoints parse_reference_points(const std::string& file, const std::string& text) {
  ReferencePoints points;
  std::istringstream in(text);
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::string name, extra;
    Vector3d p;
    if (!(fields >> name)) continue;  // blank
    if (!(fields >> p.x() >> p.y() >> p.z()) || (fields >> extra) || !p.allFinite())
      throw InputError(file, number, 0, "expected 'name x y z' (a name and three finite numbers)");
    if (!points.emplace(name, p).second) throw InputError(file, number, 0, "point '" + name + "' given twice");
  }
  return points;
}

ReferencePoints read_reference_points(const std::string& path) {
  return parse_reference_points(path, read_text_file(path));
}

Rig bind_obj_mesh(const fs::path& obj, const Skeleton& skeleton, const ObjBindOptions& options, ObjBindReport* report) {
  const JointMap map = read_joint_map(options.joint_map.string());
  const ReferencePoints points = read_reference_points(map.points);
  TriangleMesh mesh = read_obj_mesh(obj);
  try {
    return bind_mesh(std::move(mesh), skeleton, map, points, report);
  } catch (const InputError& e) {  // what binding finds wrong with the mesh names the mesh
    const std::string what = e.what();
    if (what.rfind(map.file, 0) == 0 || what.rfind(obj.string(), 0) == 0) throw;
    throw InputError(obj.string() + ": " + what);
  }
}

namespace {

// ---- The map, checked against the skeleton and the points: where each joint and end site is on
// the mesh, and which joints are carried rigidly (keep_proportions) and by which joint.
struct MapTargets {
  PoseTargets targets;
  std::vector<int> carrier;  // per joint: the rigid ancestor (or itself) that carries it, or -1
};

MapTargets map_targets(const Skeleton& skeleton, const JointMap& map, const ReferencePoints& points, double size) {
  const int n = skeleton.joint_count();
  const std::string& mf = map.file;
  std::vector<std::string> lacking;
  for (const auto& [name, point] : map.joints)
    if (skeleton.find(name) < 0) lacking.push_back(name);
  if (!lacking.empty()) {
    std::vector<std::string> expected;
    for (const auto& [name, point] : map.joints) expected.push_back(name);
    fail(mf, "\"joints\" names " + counted(static_cast<long>(lacking.size()), "joint") + " the skeleton lacks (" +
                 name_list(lacking, 4) + "): the map is for joints named like " + name_list(expected, 6) +
                 ", this clip's are " + name_list(skeleton.names, 6) + "; bind it with a map written for those names");
  }
  auto point_of = [&](const std::string& key, const std::string& name, const std::string& point) {
    const auto it = points.find(point);
    if (it == points.end())
      fail(mf, "\"" + key + "\": '" + name + "' maps to '" + point + "', which " + map.points + " does not list");
    return it->second;
  };
  MapTargets out;
  PoseTargets& targets = out.targets;
  targets.joints.resize(n);
  targets.end_sites.resize(skeleton.end_sites.size());
  std::vector<std::string> point_names(n);
  for (int j = 0; j < n; ++j) {
    const auto it = map.joints.find(skeleton.names[j]);
    if (it == map.joints.end())
      fail(mf, "joint '" + skeleton.names[j] + "' of the skeleton has no entry in \"joints\"");
    point_names[j] = it->second;
    targets.joints[j] = point_of("joints", it->first, it->second);
  }
  for (int j = 1; j < n; ++j) {
    const int p = skeleton.parents[j];
    const bool same = point_names[j] == point_names[p];
    if (sits_on_parent(skeleton, j, size) && !same)
      fail(mf, "'" + skeleton.names[j] + "' sits on '" + skeleton.names[p] + "' in the skeleton, so it must map to '" +
                   point_names[p] + "' too, not '" + point_names[j] + "'");
    if (!sits_on_parent(skeleton, j, size) && same)
      fail(mf, "'" + skeleton.names[j] + "' and its parent '" + skeleton.names[p] + "' both map to '" + point_names[j] +
                   "', but the skeleton has a bone between them");
  }
  for (const auto& [name, point] : map.end_sites) {
    const int j = skeleton.find(name);
    if (j < 0) fail(mf, "\"end_sites\" names '" + name + "', which the skeleton has no joint of");
    int site = -1, sites = 0;
    for (size_t e = 0; e < skeleton.end_sites.size(); ++e)
      if (skeleton.end_sites[e].joint == j) site = static_cast<int>(e), ++sites;
    if (sites != 1)
      fail(mf, "\"end_sites\": '" + name + "' has " + std::to_string(sites) +
                   " end sites; expected a joint with exactly one");
    targets.end_sites[site] = point_of("end_sites", name, point);
  }
  std::vector<bool> rigid(n, false);  // carried without stretching, and by which joint
  std::vector<int>& carrier = out.carrier;
  carrier.assign(n, -1);
  for (const std::string& name : map.keep_proportions) {
    const int j = skeleton.find(name);
    if (j < 0) fail(mf, "\"keep_proportions\" names '" + name + "', which the skeleton has no joint of");
    rigid[j] = true;
  }
  for (int j = 0; j < n; ++j) {
    const int p = skeleton.parents[j];
    carrier[j] = p >= 0 && carrier[p] >= 0 ? carrier[p] : rigid[j] ? j : -1;
  }
  return out;
}

// ---- The bind pose: the skeleton turned to the mesh's bones, and the mesh scaled and moved onto
// it (mesh point x goes to scale x + shift).
struct BindPlacement {
  WorldPose bind;
  std::vector<Bone> bones;
  double scale = 1.0;
  Vector3d shift = Vector3d::Zero();
  Vector3d operator()(const Vector3d& x) const { return scale * x + shift; }
};

// The mesh end of a bone: its child's point or its end site's, if the map gives one.
std::optional<Vector3d> mesh_end(const PoseTargets& targets, const Bone& b) {
  return b.child >= 0 ? targets.joints[b.child] : targets.end_sites[b.end_site];
}

BindPlacement bind_placement(const Skeleton& skeleton, const PoseTargets& targets, const std::string& mf) {
  const int n = skeleton.joint_count();
  BindPlacement out;
  out.bind = pose_with_rotations(skeleton, fit_rotations(skeleton, targets), skeleton.offsets[0]);
  out.bones = skeleton_bones(skeleton, out.bind);
  double bind_length = 0, mesh_length = 0;
  for (const Bone& b : out.bones)
    if (const std::optional<Vector3d> end = mesh_end(targets, b)) {
      bind_length += b.length();
      mesh_length += (*end - *targets.joints[b.joint]).norm();
    }
  if (!(mesh_length > 0)) fail(mf, "no bone of the skeleton has reference points at both ends; cannot scale the mesh");
  out.scale = bind_length / mesh_length;
  for (int j = 0; j < n; ++j) out.shift += out.bind.positions[j] - out.scale * *targets.joints[j];
  out.shift /= n;
  return out;
}

// ---- Heat sources: the mesh's bones (an owned bone as two halves), and how each moves onto the
// skeleton's.
struct HeatSources {
  std::vector<HeatBone> bones;
  std::vector<int> driver;    // the joint each source moves with
  std::vector<BoneFit> fits;  // how it moves onto the skeleton's bone
};

HeatSources heat_sources(const Skeleton& skeleton, const MapTargets& mapped, const BindPlacement& place, double size) {
  const int n = skeleton.joint_count();
  const PoseTargets& targets = mapped.targets;
  const std::vector<int>& carrier = mapped.carrier;
  const WorldPose& bind = place.bind;
  const std::vector<Bone>& bones = place.bones;
  HeatSources out;
  std::vector<HeatBone>& sources = out.bones;
  std::vector<int>& driver = out.driver;
  std::vector<BoneFit>& fits = out.fits;
  for (const Bone& b : bones) {
    const Vector3d start = place(*targets.joints[b.joint]);
    const std::optional<Vector3d> end_target = mesh_end(targets, b);
    const Vector3d end = end_target ? place(*end_target) : Vector3d(start + (b.end - b.start));
    BoneFit fit;
    if (carrier[b.joint] >= 0) {
      const int c = carrier[b.joint];
      fit.mesh_start = place(*targets.joints[c]);
      fit.bind_start = bind.positions[c];
    } else {
      fit = stretch(start, end, b.start, b.end);
    }
    if (b.owner >= 0) {
      const Vector3d middle = 0.5 * (start + end);
      sources.push_back({start, middle});
      driver.push_back(b.owner);
      fits.push_back(fit);
      sources.push_back({middle, end});
    } else {
      sources.push_back({start, end});
    }
    driver.push_back(b.joint);
    fits.push_back(fit);
  }
  // A joint with no bone of its own where a pair of limbs branches off (cgspeed's Hips, Spine1,
  // LeftHand) also gets a bone from its point to the middle of that pair's ends: between the hip
  // joints, the shoulders, the index finger and the thumb. The pair are the two branches most
  // nearly mirror images (equal reach, farthest apart); without that bone the crotch lies nearer
  // the thighs than any pelvis bone and moves with both, and the upper chest moves with the neck.
  for (int j = 0; j < n; ++j) {
    const Vector3d start = place(*targets.joints[j]);
    std::vector<Vector3d> ends;
    for (const Bone& b : bones)
      if (b.owner == j)
        ends.push_back(mesh_end(targets, b) ? place(*mesh_end(targets, b))
                                            : place(*targets.joints[b.joint]) + (b.end - b.start));
    double best = -1;
    Vector3d middle = start;
    for (size_t a = 0; a < ends.size(); ++a)
      for (size_t b = a + 1; b < ends.size(); ++b) {
        const double ra = (ends[a] - start).norm(), rb = (ends[b] - start).norm();
        const double mirror = std::abs(ra - rb) <= 0.2 * std::max(ra, rb) ? 1.0 : 0.0;
        const double score = mirror * 1e6 * size + (ends[a] - ends[b]).norm();
        if (score > best) best = score, middle = 0.5 * (ends[a] + ends[b]);
      }
    if ((middle - start).norm() <= kColocated * size) continue;
    const int c = carrier[j] >= 0 ? carrier[j] : j;
    BoneFit fit;
    fit.mesh_start = place(*targets.joints[c]);
    fit.bind_start = bind.positions[c];
    sources.push_back({start, middle});
    driver.push_back(j);
    fits.push_back(fit);
  }
  return out;
}

// ---- Fit the mesh to the skeleton's proportions, and keep the strongest joints.
std::vector<VertexInfluences> fit_vertices(TriangleMesh* mesh_out, const Eigen::MatrixXd& heat, const HeatSources& hs,
                                           int n) {
  TriangleMesh& mesh = *mesh_out;
  const std::vector<HeatBone>& sources = hs.bones;
  const std::vector<int>& driver = hs.driver;
  const std::vector<BoneFit>& fits = hs.fits;
  std::vector<VertexInfluences> influences(mesh.positions.size());
  std::vector<double> by_joint(n);
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const Vector3d x = mesh.positions[v].cast<double>();
    Vector3d moved = Vector3d::Zero();
    std::fill(by_joint.begin(), by_joint.end(), 0.0);
    for (size_t s = 0; s < sources.size(); ++s) {
      const double w = heat(v, static_cast<Eigen::Index>(s));
      if (w == 0) continue;
      moved += w * fits[s](x);
      by_joint[driver[s]] += w;
    }
    mesh.positions[v] = moved.cast<float>();
    // The four strongest, less the fifth's weight (and at least kSmallestWeight): a joint then
    // enters or leaves a vertex's four at weight zero, so neighbouring vertices that keep
    // different fours still move alike and no crease opens along the boundary.
    std::vector<std::pair<int, double>> ranked;
    for (int j = 0; j < n; ++j)
      if (by_joint[j] > 0) ranked.emplace_back(j, by_joint[j]);
    std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
      return a.second != b.second ? a.second > b.second : a.first < b.first;
    });
    const double floor =
        std::max(kSmallestWeight, ranked.size() > kMaxInfluences ? ranked[kMaxInfluences].second : 0.0);
    std::vector<std::pair<int, double>> kept;
    for (size_t k = 0; k < ranked.size() && k < kMaxInfluences; ++k)
      if (ranked[k].second > floor) kept.emplace_back(ranked[k].first, ranked[k].second - floor);
    if (kept.empty()) kept.emplace_back(ranked.front().first, 1.0);
    influences[v] = strongest_influences(kept);
  }
  return influences;
}

// A joint's reference point lies inside the body, a few centimetres from the skin (MakeHuman's:
// at most 3.5 % of the figure's height). A point with no vertex within a tenth of the points'
// reach means the mesh is not the one the map was written for (or is not a body at all), and
// binding it would pose garbage.
void refuse_a_mesh_off_its_points(const TriangleMesh& mesh, const Skeleton& skeleton, const PoseTargets& targets,
                                  const std::string& map_file) {
  std::vector<Vector3d> at;
  for (const std::optional<Vector3d>& t : targets.joints)
    if (t) at.push_back(*t);
  double reach = 0.0;
  for (const Vector3d& a : at)
    for (const Vector3d& b : at) reach = std::max(reach, (a - b).norm());
  const double near = 0.1 * reach;
  std::vector<std::string> far;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const std::optional<Vector3d>& t = targets.joints[static_cast<size_t>(j)];
    if (!t) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3f& v : mesh.positions) nearest = std::min(nearest, (v.cast<double>() - *t).norm());
    if (nearest > near) far.push_back(skeleton.names[static_cast<size_t>(j)]);
  }
  if (!far.empty())
    throw InputError("the mesh does not fit the joint map " + map_file + ": " + std::to_string(far.size()) +
                     " of the " + counted(skeleton.joint_count(), "joint") +
                     " have no vertex near their reference points (within a tenth of the figure): " +
                     name_list(far, 6) + "; is it the mesh the map was written for?");
}

}  // namespace

Rig bind_mesh(TriangleMesh mesh, const Skeleton& skeleton, const JointMap& map, const ReferencePoints& points,
              ObjBindReport* report) {
  SYNOPSIS_CHECK(skeleton.valid());
  const double size = skeleton_size(skeleton);
  const MapTargets mapped = map_targets(skeleton, map, points, size);
  refuse_a_mesh_off_its_points(mesh, skeleton, mapped.targets, map.file);
  const BindPlacement place = bind_placement(skeleton, mapped.targets, map.file);
  for (Eigen::Vector3f& p : mesh.positions) p = place(p.cast<double>()).cast<float>();  // normals stay
  if (report) {
    report->scale = place.scale;
    report->reference_points.clear();
    for (const std::optional<Vector3d>& t : mapped.targets.joints) report->reference_points.push_back(place(*t));
  }
  const HeatSources sources = heat_sources(skeleton, mapped, place, size);
  const Eigen::MatrixXd heat = bone_heat_weights(mesh, sources.bones);
  std::vector<VertexInfluences> influences = fit_vertices(&mesh, heat, sources, skeleton.joint_count());
  return make_rig(std::move(mesh), std::move(influences), place.bind);
}

}  // namespace synopsis
