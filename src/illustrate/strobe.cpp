#include "illustrate/strobe.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "illustrate/cues.h"
#include "motion/kinematics.h"
#include "render/framing.h"
#include "util/error.h"
#include "util/srgb.h"

namespace synopsis {

namespace {

constexpr double kPi = 3.14159265358979323846;

float lowest(const TriangleMesh& mesh) {
  float y = std::numeric_limits<float>::infinity();
  for (const Eigen::Vector3f& p : mesh.positions) y = std::min(y, p.y());
  return y;
}

}  // namespace

float strobe_floor_height(const Clip& clip, const std::vector<KeyPose>& poses,
                          const std::vector<TriangleMesh>& meshes) {
  // The feet's floor, less how far the mesh reaches below the key poses' lowest joint (the sole).
  const int j = clip.skeleton.joint_count();
  double key_low = std::numeric_limits<double>::infinity();
  float mesh_low = std::numeric_limits<float>::infinity();
  WorldPose pose;
  for (size_t k = 0; k < poses.size(); ++k) {
    forward_kinematics(clip.skeleton, clip.motion, poses[k].frame, &pose);
    for (int b = 0; b < j; ++b) key_low = std::min(key_low, pose.positions[b].y());
    mesh_low = std::min(mesh_low, lowest(meshes[k]));
  }
  return static_cast<float>(floor_height(clip.skeleton, clip.motion) - (key_low - static_cast<double>(mesh_low)));
}

namespace {

// From the camera: azimuth 0 = from behind the camera, negative = from its left; elevation up.
Eigen::Vector3f light_direction(const Camera& camera, const LightSpec& light) {
  Eigen::Vector3f towards = -camera.forward;
  towards.y() = 0.0f;
  if (towards.norm() < 1e-3f) towards = Eigen::Vector3f(-camera.up.x(), 0.0f, -camera.up.z());
  towards.normalize();
  const Eigen::Vector3f right = camera.right().normalized();
  const double a = light.azimuth * kPi / 180.0, e = light.elevation * kPi / 180.0;
  const Eigen::Vector3f level = static_cast<float>(std::cos(a)) * towards + static_cast<float>(std::sin(a)) * right;
  return (static_cast<float>(std::cos(e)) * level + static_cast<float>(std::sin(e)) * Eigen::Vector3f::UnitY())
      .normalized();
}

}  // namespace

FramingRequest strobe_framing(const Clip& clip, const std::vector<KeyPose>& poses,
                              const std::vector<TriangleMesh>& meshes, const CameraSpec& c, float aspect) {
  FramingRequest request;
  for (const TriangleMesh& m : meshes)
    request.points.insert(request.points.end(), m.positions.begin(), m.positions.end());
  int first = poses.front().frame, last = first;
  for (const KeyPose& p : poses) first = std::min(first, p.frame), last = std::max(last, p.frame);
  RootSpan span = root_span(clip.motion, first, last);
  request.trajectory = std::move(span.path);
  request.facing = span.facing.cast<float>();
  request.up = c.up.cast<float>();
  request.elevation = static_cast<float>(c.elevation);
  request.azimuth = static_cast<float>(c.azimuth);
  request.margin = static_cast<float>(c.margin);
  request.aspect = aspect;
  request.projection = c.orthographic ? Camera::Projection::kOrthographic : Camera::Projection::kPerspective;
  request.vertical_fov = static_cast<float>(c.fov);
  return request;
}

namespace {

// The automatic camera; with a track (a direction cue's path, cues.h), framed so that the track,
// drawn on the floor in front of the figures, is in the picture too. The view's direction does
// not depend on the points framed, so the lead is measured once with the first framing.
Camera frame_track(FramingRequest request, const std::vector<Eigen::Vector3f>& track, float floor_y,
                   std::span<const TriangleMesh> poses) {
  Camera camera = frame_motion(request).camera;
  if (track.empty()) return camera;
  Eigen::Vector3f towards(-camera.forward.x(), 0.0f, -camera.forward.z());
  if (towards.norm() < 1e-4f) return camera;
  towards = towards.normalized() * track_lead(camera, poses);
  for (Eigen::Vector3f p : track) {
    p.y() = floor_y;
    request.points.push_back(p + towards);
  }
  return frame_motion(request).camera;
}

}  // namespace

std::optional<Camera> fixed_camera(const CameraSpec& c) {
  if (!c.eye) return std::nullopt;
  const Eigen::Vector3f eye = c.eye->cast<float>(), target = c.target->cast<float>(), up = c.up.cast<float>();
  if (c.orthographic) return orthographic_camera(eye, target, up, static_cast<float>(*c.view_height));
  return perspective_camera(eye, target, up, static_cast<float>(c.fov));
}

StrobeLook strobe_look(const SceneSpec& scene) {
  StrobeLook look;
  look.camera = scene.camera;
  look.lights = scene.lights;
  look.floor = scene.floor.enabled;
  look.alpha = scene.image.alpha;
  look.floor_colour = linear_from_srgb(scene.floor.colour.value_or(kFloorColour));
  look.background = linear_from_srgb(scene.background.value_or(Eigen::Vector3f::Ones()));
  for (const PropSpec& p : scene.props) look.prop_colours.push_back(linear_from_srgb(p.colour));
  look.seed = static_cast<std::uint64_t>(scene.image.seed);
  look.kernels = scene.image.native_kernels ? Kernels::kNative : Kernels::kPortable;
  return look;
}

StrobeScene build_strobe(const Clip& clip, const std::vector<KeyPose>& poses, const Rig& rig, const StrobeLook& look,
                         const PictureSettings& picture, const MaterialLibrary& materials, StrobeSetup setup) {
  std::vector<TriangleMesh>& props = setup.props;
  const std::vector<Eigen::Vector3f>& shifts = setup.shifts;
  SYNOPSIS_CHECK(shifts.empty() || shifts.size() == poses.size());
  SYNOPSIS_CHECK(setup.opaque.empty() || setup.opaque.size() == poses.size());
  SYNOPSIS_CHECK(picture.width > 0 && picture.height > 0);
  if (poses.empty()) throw InputError("strobe: no key poses to draw");
  SYNOPSIS_CHECK(props.size() <= look.prop_colours.size());
  if (poses.size() + props.size() > static_cast<size_t>(kMaxInstances))
    throw InputError("strobe: " + std::to_string(poses.size()) + " poses and " + std::to_string(props.size()) +
                     " props, but a picture holds at most " + std::to_string(kMaxInstances) + " instances");
  std::vector<int> frames;
  for (const KeyPose& p : poses) {
    if (p.frame < 0 || p.frame >= clip.motion.frame_count)
      throw InputError("strobe: key frame " + std::to_string(p.frame) + " is outside the clip's frames 0.." +
                       std::to_string(clip.motion.frame_count - 1));
    frames.push_back(p.frame);
  }
  StrobeScene s;
  s.poses = poses;
  s.meshes = pose_frames(rig, clip.skeleton, clip.motion, frames);
  for (size_t i = 0; i < shifts.size(); ++i)
    for (Eigen::Vector3f& v : s.meshes[i].positions) v += shifts[i];
  s.shifts = shifts;
  const float floor_y = setup.floor_height ? *setup.floor_height : strobe_floor_height(clip, poses, s.meshes);
  for (TriangleMesh& prop : props) s.meshes.push_back(std::move(prop));
  if (setup.camera) s.camera = *setup.camera;
  else if (const std::optional<Camera> fixed = fixed_camera(look.camera)) s.camera = *fixed;
  else
    s.camera = frame_track(strobe_framing(clip, poses, s.meshes, look.camera,
                                          static_cast<float>(picture.width) / static_cast<float>(picture.height)),
                           setup.track, floor_y, std::span<const TriangleMesh>(s.meshes.data(), poses.size()));

  World& w = s.world;
  for (size_t i = 0; i < s.meshes.size(); ++i) {
    Instance instance;
    instance.mesh = &s.meshes[i];
    if (i < poses.size()) {
      const RankLook rank = materials.look(poses[i].rank);
      const bool opaque = !setup.opaque.empty() && setup.opaque[i];
      // A later rank drawn opaque (it stands in free space) takes the colour its ghost shows over
      // the background, so it never looks stronger than the ranks before it.
      const Eigen::Vector3f colour =
          opaque ? Eigen::Vector3f(look.background + (rank.colour - look.background) * rank.opacity) : rank.colour;
      instance.material = {rank.material, colour, std::max(0.02f, rank.roughness), rank.rim, rank.outline};
      instance.opacity = opaque || setup.solid ? 1.0f : std::max(rank.opacity, 1e-3f);
      instance.desaturation = rank.desaturation;
      instance.id = poses[i].frame;
      instance.rank = poses[i].rank;
    } else {
      instance.material = {"prop", look.prop_colours[i - poses.size()], 0.7f, 0.0f, picture.outline ? 1.0f : 0.0f};
      instance.id = -1;
      instance.rank = 0;
    }
    w.instances.push_back(instance);
  }
  w.floor.enabled = look.floor;
  w.floor.shadow_catcher = look.alpha;  // on a transparent background only the shadows show
  w.floor.height = floor_y;
  w.floor.colour = look.floor_colour;
  w.background = look.background;
  w.key.direction = light_direction(s.camera, look.lights.key);
  w.key.colour = Eigen::Vector3f::Constant(static_cast<float>(look.lights.key.intensity));
  w.key.angular_radius = static_cast<float>(look.lights.key.size / 2.0);
  w.key.shadows = true;
  w.fill.direction = light_direction(s.camera, look.lights.fill);
  w.fill.colour = Eigen::Vector3f::Constant(static_cast<float>(look.lights.fill.intensity));
  w.fill.angular_radius = static_cast<float>(look.lights.fill.size / 2.0);
  w.fill.shadows = false;
  w.ambient.sky *= static_cast<float>(look.lights.sky);
  w.ambient.ground *= static_cast<float>(look.lights.sky);

  s.options.width = picture.width;
  s.options.height = picture.height;
  s.options.spp = picture.spp;
  s.options.seed = look.seed;
  s.options.outline = picture.outline;
  s.options.kernels = look.kernels;
  return s;
}

RenderedStrobe render_strobe(const Clip& clip, const std::vector<KeyPose>& poses, const Rig& rig,
                             const StrobeLook& look, const PictureSettings& picture, const MaterialLibrary& materials,
                             StrobeSetup setup, const std::function<void(int)>& on_tile) {
  RenderedStrobe r;
  r.scene = build_strobe(clip, poses, rig, look, picture, materials, std::move(setup));
  r.scene.options.on_tile = on_tile;
  r.frame = render(r.scene.world, r.scene.camera, r.scene.options);
  r.report = measure_strobe(r.scene, r.frame);
  return r;
}

std::vector<size_t> time_order(const std::vector<KeyPose>& poses) {
  std::vector<size_t> order(poses.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return poses[a].frame < poses[b].frame; });
  return order;
}

std::vector<std::uint64_t> pose_masks(const Frame& frame, int poses) {
  SYNOPSIS_CHECK(poses >= 0 && poses <= kMaxInstances);
  const std::uint64_t keep = poses >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << poses) - 1;
  std::vector<std::uint64_t> masks(frame.mask.size());
  std::transform(frame.mask.begin(), frame.mask.end(), masks.begin(), [&](std::uint64_t m) { return m & keep; });
  return masks;
}

StrobeReport measure_strobe(const StrobeScene& scene, const Frame& frame) {
  const int k = static_cast<int>(scene.poses.size());
  const std::vector<std::uint64_t> overlap_masks = pose_masks(frame, k);
  const OverlapReport overlap = measure_overlap(overlap_masks, frame.width, frame.height, k);
  StrobeReport r;
  r.width = frame.width;
  r.height = frame.height;
  for (int i = 0; i < k; ++i) {
    const KeyPose& p = scene.poses[static_cast<size_t>(i)];
    const Silhouette& s = overlap.silhouettes[static_cast<size_t>(i)];
    const std::optional<PoseEllipse> e = ellipse_of(overlap_masks, frame.width, frame.height, i);
    r.poses.push_back(
        {0, p.rank, p.frame, p.time, scene.world.instances[static_cast<size_t>(i)].opacity, s.bbox, s.coverage, e});
  }
  r.total_overlap = overlap.total;
  for (const PairOverlap& o : overlap.pairs)
    r.pairs.push_back(
        {scene.poses[static_cast<size_t>(o.a)].rank, scene.poses[static_cast<size_t>(o.b)].rank, o.fraction});
  return r;
}

}  // namespace synopsis
