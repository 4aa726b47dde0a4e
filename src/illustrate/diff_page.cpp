#include "illustrate/diff_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "illustrate/panel_camera.h"
#include "rig/mannequin.h"
#include "scene/material_file.h"
#include "util/error.h"
#include "util/srgb.h"

namespace synopsis {

namespace {

// Page geometry, pixels.
constexpr int kMargin = 12, kGap = 8, kLabel = 56, kTitle = 64, kCaption = 50, kMaxColumn = 300;
constexpr double kAspect = 0.62;  // a column's panels: width / height, a standing figure's
constexpr float kOverlayOpacity = 0.6f;
const Eigen::Vector3f kColourA(0.18f, 0.44f, 0.82f), kColourB(0.90f, 0.48f, 0.12f);  // sRGB
const Eigen::Vector3f kNeutral(0.62f, 0.63f, 0.66f);  // sRGB: rows A and B, one material for both
const Eigen::Vector3f kDiffers(0.80f, 0.10f, 0.10f), kAgrees(0.35f, 0.35f, 0.35f);

TriangleMesh scaled(TriangleMesh mesh, double scale) {
  for (Eigen::Vector3f& v : mesh.positions) v *= static_cast<float>(scale);
  return mesh;
}

// Points only: what the framing of a column looks at.
TriangleMesh both(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m;
  m.positions = a.positions;
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  return m;
}

std::string text(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace

DiffPage render_diff_page(const Clip& a, const Clip& b, const MotionDiff& diff, const StrobeLook& look,
                          const DiffPageOptions& options) {
  SYNOPSIS_CHECK(!diff.poses.empty());
  std::vector<KeyPose> by_rank;
  for (const PoseDifference& p : diff.poses) by_rank.push_back(p.a);
  const std::vector<size_t> order = time_order(by_rank);
  std::vector<KeyPose> poses_a, poses_b;
  std::vector<int> frames_a, frames_b;
  for (const size_t i : order) {
    const PoseDifference& p = diff.poses[i];
    poses_a.push_back(p.a);
    poses_b.push_back({p.a.rank, p.b_frame, p.b_time, 0.0, 0});
    frames_a.push_back(p.a.frame);
    frames_b.push_back(p.b_frame);
  }
  const Rig rig_a = make_mannequin(a.skeleton), rig_b = make_mannequin(b.skeleton);
  const std::vector<TriangleMesh> meshes_a = pose_frames(rig_a, a.skeleton, a.motion, frames_a);
  std::vector<TriangleMesh> meshes_b = pose_frames(rig_b, b.skeleton, b.motion, frames_b);
  for (TriangleMesh& m : meshes_b) m = scaled(std::move(m), diff.b_scale);
  std::vector<TriangleMesh> framed;
  for (size_t k = 0; k < meshes_a.size(); ++k) framed.push_back(both(meshes_a[k], meshes_b[k]));

  const int columns = static_cast<int>(order.size());
  const int width = std::clamp((options.width - kLabel - 2 * kMargin - (columns - 1) * kGap) / columns, 48, kMaxColumn);
  const int height = static_cast<int>(std::lround(width / kAspect));
  const std::vector<Camera> cameras =
      panel_cameras(a, poses_a, framed, look.camera, static_cast<float>(width) / static_cast<float>(height));
  const float floor = strobe_floor_height(a, poses_a, meshes_a);
  const MaterialLibrary& materials = default_materials();
  const PictureSettings picture{width, height, options.spp, options.outline};

  DiffPage out;
  out.images.resize(diff.poses.size());
  Page& page = out.page;
  page.width = kLabel + 2 * kMargin + columns * width + (columns - 1) * kGap;
  page.height = kTitle + 3 * height + 2 * kGap + kCaption + kMargin;
  page.background = Eigen::Vector3f::Ones();
  const int differ = static_cast<int>(
      std::count_if(diff.poses.begin(), diff.poses.end(), [](const PoseDifference& p) { return p.differs; }));
  const std::string cm = text("%.1f cm", 100.0 * options.tolerance);
  page.texts.push_back({"A  " + a.path, kMargin, 22, 15, true, PageText::Align::kLeft, kColourA, std::nullopt});
  page.texts.push_back({"B  " + b.path, kMargin, 42, 15, true, PageText::Align::kLeft, kColourB, std::nullopt});
  page.texts.push_back({differ == 0 ? "every key pose of A agrees within " + cm
                                    : std::to_string(differ) + " of " + std::to_string(columns) +
                                          " key poses of A differ by more than " + cm,
                        static_cast<double>(page.width - kMargin), 22, 13, differ > 0, PageText::Align::kRight,
                        differ > 0 ? kDiffers : kAgrees, std::nullopt});
  // Row labels: A, B, and the overlay's two colours.
  const double label_x = kMargin + kLabel / 2.0;
  const auto row_middle = [&](int r) { return kTitle + r * (height + kGap) + height / 2.0; };
  page.texts.push_back({"A", label_x, row_middle(0) + 6, 15, true, PageText::Align::kCentre, kColourA, std::nullopt});
  page.texts.push_back({"B", label_x, row_middle(1) + 6, 15, true, PageText::Align::kCentre, kColourB, std::nullopt});
  page.texts.push_back({"A", label_x, row_middle(2) - 4, 15, true, PageText::Align::kCentre, kColourA, std::nullopt});
  page.texts.push_back({"B", label_x, row_middle(2) + 16, 15, true, PageText::Align::kCentre, kColourB, std::nullopt});

  const RankLook solid = materials.look(1);
  for (int k = 0; k < columns; ++k) {
    const PoseDifference& p = diff.poses[order[static_cast<size_t>(k)]];
    StrobeSetup setup;
    setup.camera = cameras[static_cast<size_t>(k)];
    setup.floor_height = floor;
    setup.solid = true;
    // A alone, B alone in the same material (B's mesh in A's units put in A's place), and both.
    const auto look_of = [&](const Eigen::Vector3f& srgb) {
      return Material{solid.material, linear_from_srgb(srgb), std::max(0.02f, solid.roughness), solid.rim,
                      solid.outline};
    };
    StrobeScene alone = build_strobe(a, {poses_a[static_cast<size_t>(k)]}, rig_a, look, picture, materials, setup);
    alone.world.instances[0].material = look_of(kNeutral);
    Frame frame_a = render(alone.world, alone.camera, alone.options);
    alone.meshes[0] = meshes_b[static_cast<size_t>(k)];
    alone.world.instances[0].id = p.b_frame;
    Frame frame_b = render(alone.world, alone.camera, alone.options);
    StrobeScene overlay = std::move(alone);
    overlay.meshes[0] = meshes_a[static_cast<size_t>(k)];
    overlay.meshes.push_back(meshes_b[static_cast<size_t>(k)]);
    Instance second = overlay.world.instances[0];
    second.id = p.b_frame;
    second.rank = 2;
    overlay.world.instances.push_back(second);
    const Eigen::Vector3f colours[] = {kColourA, kColourB};
    for (size_t i = 0; i < 2; ++i) {
      Instance& instance = overlay.world.instances[i];
      instance.mesh = &overlay.meshes[i];  // the push_back may have moved the meshes
      instance.material = look_of(colours[i]);
      instance.opacity = kOverlayOpacity;
      instance.desaturation = 0.0f;
    }
    Frame frame_both = render(overlay.world, overlay.camera, overlay.options);
    out.stats += frame_a.stats;
    out.stats += frame_b.stats;
    out.stats += frame_both.stats;
    out.images[order[static_cast<size_t>(k)]] = image_difference(frame_a, frame_b, look.background);

    const int x = kMargin + kLabel + k * (width + kGap);
    Frame* frames[] = {&frame_a, &frame_b, &frame_both};
    for (int r = 0; r < 3; ++r)
      page.panels.push_back({{x, kTitle + r * (height + kGap), width, height},
                             std::move(*frames[r]),
                             p.differs ? 2.5 : 1.0,
                             p.differs ? kDiffers : Eigen::Vector3f(0.75f, 0.75f, 0.75f)});

    const JointDifference& turned = p.joints[static_cast<size_t>(p.most_rotated)];
    const PageRect clip{x, kTitle + 3 * height + 2 * kGap, width, kCaption};
    const double y = clip.y + 15, centre = x + width / 2.0;
    const std::string when = "rank " + std::to_string(p.a.rank) + " · " + text("%.2f s", p.a.time) + " → " +
                             text("%.2f s", p.b_time) + (p.at_b_end ? " (B's end)" : "");
    const Eigen::Vector3f colour = p.differs ? kDiffers : kAgrees;
    const double moved = 100.0 * p.max_distance * diff.metres_per_unit;
    page.texts.push_back({when, centre, y, 11, false, PageText::Align::kCentre, kAgrees, clip});
    page.texts.push_back({text(p.differs ? "differs: moved %.1f cm" : "agrees: %.1f cm", moved), centre, y + 15, 11,
                          p.differs, PageText::Align::kCentre, colour, clip});
    if (p.differs)
      page.texts.push_back(
          {a.skeleton.names[static_cast<size_t>(turned.joint_a)] + text(" turned %.0f°", turned.rotation), centre,
           y + 30, 11, false, PageText::Align::kCentre, colour, clip});
  }
  return out;
}

}  // namespace synopsis
