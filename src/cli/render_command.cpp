// synopsis render CLIP|SCENE [--style NAME] [--poses K] [--prior F,..] [--width W --height H --spp S] [--threads N]
// -o out/NAME.png|.exr|.pdf|.svg [--report FILE.json] [--obj FILE.obj]: the ranked key poses
// ray traced into one picture or page, in any style (illustrate/render_job.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <tuple>

#include "cli/clip_options.h"
#include "cli/commands.h"
#include "illustrate/job_report.h"
#include "illustrate/picture_metadata.h"
#include "illustrate/render_job.h"
#include "io/atomic_file.h"
#include "io/obj_export.h"
#include "io/page_file.h"
#include "pipeline/key_poses.h"
#include "scene/material_file.h"
#include "util/error.h"
#include "util/parallel.h"
#include "util/progress.h"

namespace synopsis::cli {

namespace {

struct RenderCommand {
  std::string input;
  AnalysisOptions analysis;
  std::string asf, up, method, style, layout, rig_mesh, rig_map, output, report, obj, obj_units = "metres";
  std::optional<double> scale;
  std::optional<int> poses, width, height, spp, seed, segments;
  std::vector<int> rows, priors;
  int threads = 0;
  bool no_outline = false, alpha = false, trajectory = false, arrow = false, native_kernels = false, fixed_view = false;
};

// --obj-units: metres (Blender's and most tools' unit) from the clip's guessed units, or the clip's own.
ObjUnits obj_units(const std::string& choice, const Convention& c) {
  if (choice == "clip") return {1.0, "units: the clip's own (" + c.units.name + ")"};
  std::ostringstream note;
  note << "units: metres (clip units x " << c.metres_per_unit << "; the clip's are " << c.units.name;
  if (c.units.metres_per_unit == 0) note << ", taken as a person 1.75 m tall";
  note << ")";
  return {c.metres_per_unit, note.str()};
}

bool is_scene(const std::string& path) { return std::filesystem::path(path).extension() == ".json"; }

SceneSpec scene_of(const RenderCommand& cmd) {
  SceneSpec s;
  if (is_scene(cmd.input)) s = read_scene_file(cmd.input);
  else s.clip = cmd.input;
  if (!cmd.asf.empty()) s.asf = cmd.asf;
  if (cmd.scale) s.scale = *cmd.scale;
  if (!cmd.up.empty()) s.up = cmd.up;
  if (!cmd.method.empty()) s.selection.method = cmd.method;
  if (!cmd.style.empty()) s = with_style(std::move(s), *find_style(cmd.style));
  if (cmd.poses) s.selection.poses = *cmd.poses;
  if (!cmd.priors.empty()) s.selection.priors = cmd.priors;  // replaces the scene's
  // One side given on the command line keeps the scene's proportions.
  if (cmd.width.has_value() != cmd.height.has_value() && s.image.width > 0 && s.image.height > 0)
    std::tie(s.image.width, s.image.height) =
        keep_proportions(cmd.width.value_or(0), cmd.height.value_or(0), {s.image.width, s.image.height});
  if (cmd.width) s.image.width = *cmd.width;
  if (cmd.height) s.image.height = *cmd.height;
  if (!cmd.layout.empty()) s.layout = cmd.layout;
  if (!cmd.rows.empty()) {
    if (!std::is_sorted(cmd.rows.begin(), cmd.rows.end()) ||
        std::adjacent_find(cmd.rows.begin(), cmd.rows.end()) != cmd.rows.end())
      throw InputError("render: --rows expects poses per row growing from row to row, e.g. --rows 3 5 7");
    s.rows = cmd.rows;
  }
  if (cmd.segments) s.max_segments = *cmd.segments;
  if (cmd.trajectory) s.trajectory = true;
  if (cmd.arrow) s.arrow = true;
  if (cmd.spp) s.image.spp = *cmd.spp;
  if (cmd.seed) s.image.seed = *cmd.seed;
  if (cmd.no_outline) s.outline = false;
  if (cmd.alpha) s.image.alpha = true;
  if (cmd.native_kernels) s.image.native_kernels = true;
  if (cmd.fixed_view) {
    if (s.camera.eye)
      throw InputError("render: --fixed-view is for the automatic camera; the scene's camera is fixed already");
    s.camera.best_view = false;  // a style that does not search the view refuses it (style_plan.h)
  }
  if (!cmd.rig_mesh.empty() || !cmd.rig_map.empty()) {
    if (cmd.rig_mesh.empty() || cmd.rig_map.empty()) throw InputError("render: --mesh and --rig-map go together");
    s.rig = {RigSpec::Kind::kObj, cmd.rig_mesh, cmd.rig_map};
  }
  if (!cmd.output.empty()) s.output = cmd.output;
  if (!cmd.report.empty()) s.report = cmd.report;
  return s;
}

void run_render(RenderCommand& cmd) {
  const auto start = std::chrono::steady_clock::now();
  const SceneSpec scene = scene_of(cmd);
  if (scene.output.empty())
    throw InputError("render: give an output file with -o FILE.png|FILE.exr (or \"output\" in the scene)");
  if (!is_page_file(scene.output))
    throw InputError(scene.output + ": expected an output file ending in .png, .exr, .pdf or .svg");
  if (!cmd.obj.empty() && std::filesystem::path(cmd.obj).extension() != ".obj")
    throw InputError(cmd.obj + ": expected a mesh file ending in .obj");
  set_thread_count(cmd.threads);
  RenderJobResult r;
  {
    // A bar on stderr while the picture renders, when stderr is a terminal.
    Progress bar(1000);
    bar.set_label(scene.output);
    r = run_render_job(scene, cmd.analysis.resolve(),
                       [&bar](double share) { bar.set_done(static_cast<int>(share * 1000.0)); });
  }

  for (const std::string& w : r.clip.warnings) std::cerr << "warning: " << w << "\n";
  write_page(scene.output, r.page, picture_metadata(r, r.clip.path));
  if (!cmd.obj.empty()) {
    std::vector<ObjGroup> groups;
    for (size_t k = 0; k < r.panels.size(); ++k) {
      const StrobeScene& shown = r.panels[k].scene;
      for (size_t i = 0; i < shown.poses.size() && i < shown.world.instances.size(); ++i) {
        const Instance& inst = shown.world.instances[i];
        const std::string panel = r.panels.size() > 1 ? "panel" + std::to_string(k + 1) + "_" : "";
        groups.push_back({panel + "rank" + std::to_string(inst.rank) + "_frame" + std::to_string(inst.id), inst.mesh,
                          inst.material.base_colour, inst.opacity});
      }
    }
    write_obj(cmd.obj, groups, obj_units(cmd.obj_units, r.clip.convention));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!scene.report.empty()) write_file_atomically(scene.report, render_report(r, seconds).dump(2) + "\n");
  std::printf("%s: %s, %zu key poses (frames %s), %dx%d, %d spp, overlap %.3f, %.2f s\n", scene.output.c_str(),
              style_name(r.plan.style), r.report.poses.size(),
              list_text(pose_values(r.report, &PoseReport::frame)).c_str(), r.page.width, r.page.height, r.plan.spp,
              r.report.total_overlap, seconds);
  if (r.views && r.views->chosen != 0) {
    const ViewTrial& v = r.views->trials[static_cast<size_t>(r.views->chosen)];
    std::printf(
        "  view: azimuth %+.0f, elevation %.0f degrees, %s: overlap %.2f against %.2f seen from the side (%zu views "
        "tried; --fixed-view keeps the side view)\n",
        v.azimuth, v.elevation, v.orthographic ? "orthographic" : "perspective", v.overlap, r.views->trials[0].overlap,
        r.views->trials.size());
  }
  if (r.choice) std::printf("  %s %s\n", style_name(r.plan.style), r.choice->why().c_str());
}

}  // namespace

void add_render_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("render", "Ray-trace the ranked key poses of a clip into one picture (a strobe)");
  auto state = std::make_shared<RenderCommand>();
  cmd->add_option("INPUT", state->input, "A clip (.bvh, .amc) or a scene file (.json, see scenes/)")->required();
  cmd->add_option(
      "-o,--output", state->output,
      "Picture to write (required unless the scene file names its \"output\"): .png (8-bit sRGB), .exr (linear, "
      "with depth, ids, normals), .pdf or .svg (vector marks)");
  cmd->add_option("--report", state->report, "Write a JSON report: pose boxes, coverage and overlaps");
  cmd->add_option("--obj-units", state->obj_units, "OBJ lengths: metres (from the clip's units) or clip")
      ->check(CLI::IsMember({"metres", "clip"}))
      ->capture_default_str();
  cmd->add_option("--obj", state->obj, "Also write the posed meshes as OBJ (+ MTL with per-rank materials)");
  cmd->add_option(
         "--poses", state->poses,
         "Number of key poses (the style's own by default: 7, thumbnail 3, segments 4 a view, rows and panels theirs)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--method", state->method, key_pose_method_list());
  cmd->add_option("--prior", state->priors,
                  "File frames to pick first, e.g. --prior 120,340 (replaces a scene's selection priors)")
      ->delimiter(',');
  cmd->add_option(
         "--style", state->style,
         "auto (the default: a strobe where the poses stand apart, else expanded; the summary says why), strobe "
         "(poses placed by their silhouettes), plain (all K as ranked), expanded (occluding poses moved apart), "
         "thumbnail, strip (storyboard), rows (the hierarchy), panels (a comic page from "
         "--layout), segments (one view per part of a winding path)")
      ->check(CLI::IsMember(style_names()));
  std::string layouts;
  for (const std::string& name : bundled_layouts()) layouts += (layouts.empty() ? "" : ", ") + name;
  cmd->add_option("--layout", state->layout,
                  "panels: a template of layout/ (" + layouts + "; default grid-2x2) or a layout file (.json)");
  cmd->add_option("--rows", state->rows, "rows: poses per row (default 3 5 7)")->check(CLI::Range(1, 64));
  cmd->add_option("--segments", state->segments, "segments: at most this many views (default 4)")
      ->check(CLI::Range(1, 16));
  cmd->add_flag("--trajectory", state->trajectory, "Draw the root's path on the floor, in front of the figures");
  cmd->add_flag("--arrow", state->arrow, "Draw an arrow the way the action goes");
  cmd->add_option("--width", state->width, "Image width in pixels")->check(up_to_limit(8, Limit::kImageSide));
  cmd->add_option("--height", state->height, "Image height in pixels")->check(up_to_limit(8, Limit::kImageSide));
  cmd->add_option("--spp", state->spp, "Samples per pixel")->check(up_to_limit(1, Limit::kSpp));
  cmd->add_option("--seed", state->seed, "Sampling seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--mesh", state->rig_mesh,
                  "A character mesh (.obj) to bind instead of the mannequin; needs --rig-map");
  cmd->add_option("--rig-map", state->rig_map, "The joint map binding --mesh (e.g. scenes/rigs/makehuman_cmu.json)");
  cmd->add_flag("--no-outline", state->no_outline, "No ink lines");
  cmd->add_flag("--alpha", state->alpha, "PNG with a transparent background");
  cmd->add_flag(
      "--fixed-view", state->fixed_view,
      "Keep the automatic view (perpendicular to the motion) instead of the best of the views tried around it");
  cmd->add_flag("--native-kernels", state->native_kernels,
                "Embree's widest kernels for this CPU: faster, but the bytes may differ a little from another CPU's");
  cmd->add_option("--asf", state->asf, "Skeleton (.asf) for an .amc clip, if not found beside it");
  cmd->add_option("--scale", state->scale, "Multiply every length of the clip by this factor")->check(kScaleRange);
  cmd->add_option("--up", state->up, std::string(kUpHelp) + " (default auto)")->check(up_choices());
  cmd->add_option("--threads", state->threads, "Worker threads (0 = all cores); the output does not depend on it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  state->analysis.add_to(cmd);
  cmd->callback([state] { run_render(*state); });
}

}  // namespace synopsis::cli
