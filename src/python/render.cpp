// render.cpp — synopsis.render and synopsis.render_scene: the picture `synopsis render` draws, as
// numpy arrays (and its file, when asked).
//
// render() builds the SceneSpec the CLI builds for a clip and its flags (cli/render_command.cpp),
// with the same defaults and checks, and runs the job on the Clip in memory; render_scene() reads
// a scene file as the CLI does. The picture's pixels are those of the PNG the CLI would write
// (io/page_file.h raster_page, frame_file.h png_pixels), and a file asked for is written by the
// CLI's writer with the CLI's metadata: the same bytes.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "illustrate/job_report.h"
#include "illustrate/picture_metadata.h"
#include "illustrate/render_job.h"
#include "io/page_file.h"
#include "python/arrays.h"
#include "python/module.h"
#include "util/error.h"
#include "util/limits.h"

namespace synopsis::python {

namespace {

struct Picture {
  int width = 0, height = 0;
  py::array image, rgba, depth, id, rank, normal, mask;
  std::string style;
  py::object layout_choice;
  py::object report;
};

// The CLI's flag checks (CLI11 ranges and cli/clip_options.h up_to_limit), as one line each.
void check_range(const char* what, const std::optional<int>& value, int low, int high, const char* raise = nullptr) {
  if (!value) return;
  if (*value < low)
    throw InputError(std::string("render: ") + what + " " + std::to_string(*value) + " is less than " +
                     std::to_string(low));
  if (*value > high)
    throw InputError(std::string("render: ") + what + " " + std::to_string(*value) + " is more than " +
                     std::to_string(high) + (raise ? std::string(" (") + raise + " raises it)" : ""));
}

struct RenderArgs {
  std::string style, method;
  std::optional<int> poses, width, height, spp, seed, segments;
  std::vector<int> priors;
  std::optional<std::string> layout;
  std::optional<std::vector<int>> rows;
  bool trajectory = false, arrow = false, outline = true, alpha = false, fixed_view = false, native_kernels = false;
  std::optional<std::string> mesh, rig_map;
};

// What cli/render_command.cpp scene_of makes of a clip and these flags.
SceneSpec scene_of(const Clip& clip, const RenderArgs& a) {
  const std::optional<Style> style = find_style(a.style);
  if (!style) {
    std::string names;
    for (const std::string& n : style_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("render: unknown style '" + a.style + "'; expected one of " + names);
  }
  check_range("poses", a.poses, 1, 64);
  check_range("width", a.width, 8, int_limit(Limit::kImageSide), limit_variable(Limit::kImageSide));
  check_range("height", a.height, 8, int_limit(Limit::kImageSide), limit_variable(Limit::kImageSide));
  check_range("spp", a.spp, 1, int_limit(Limit::kSpp), limit_variable(Limit::kSpp));
  check_range("seed", a.seed, 0, INT32_MAX);
  check_range("segments", a.segments, 1, 16);
  SceneSpec s;
  s.clip = clip.path;
  s.selection.method = a.method;
  s = with_style(std::move(s), *style);
  if (a.poses) s.selection.poses = *a.poses;
  s.selection.priors = a.priors;
  if (a.width) s.image.width = *a.width;
  if (a.height) s.image.height = *a.height;
  if (a.layout) s.layout = *a.layout;
  if (a.rows) {
    for (int r : *a.rows) check_range("rows", r, 1, 64);
    if (a.rows->empty() || !std::is_sorted(a.rows->begin(), a.rows->end()) ||
        std::adjacent_find(a.rows->begin(), a.rows->end()) != a.rows->end())
      throw InputError("render: rows expects poses per row growing from row to row, e.g. rows=[3, 5, 7]");
    s.rows = *a.rows;
  }
  if (a.segments) s.max_segments = *a.segments;
  s.trajectory = a.trajectory;
  s.arrow = a.arrow;
  if (a.spp) s.image.spp = *a.spp;
  if (a.seed) s.image.seed = *a.seed;
  s.outline = a.outline;
  s.image.alpha = a.alpha;
  s.image.native_kernels = a.native_kernels;
  if (a.fixed_view) s.camera.best_view = false;  // a style that does not search the view refuses it
  if (a.mesh || a.rig_map) {
    if (!a.mesh || !a.rig_map) throw InputError("render: mesh and rig_map go together");
    s.rig = {RigSpec::Kind::kObj, *a.mesh, *a.rig_map};
  }
  return s;
}

// What a render gives, made with the GIL released: the raster page, the PNG's pixels, the report.
struct Rendered {
  RenderJobResult job;
  RasterPage page;
  std::vector<std::uint8_t> pixels;  // 3 or 4 a pixel, as the PNG holds them
  std::string report;                // JSON
};

// The arrays, made with the GIL held.
Picture picture_of(const Rendered& r) {
  const Frame& f = r.page.frame;
  const py::ssize_t h = f.height, w = f.width;
  const size_t n = static_cast<size_t>(h * w);
  Picture out;
  out.width = f.width;
  out.height = f.height;
  // Always RGBA: an opaque picture's PNG is RGB, and its alpha here is 255.
  py::array_t<std::uint8_t> image({h, w, py::ssize_t{4}});
  std::uint8_t* to = image.mutable_data();
  const size_t channels = r.pixels.size() / n;
  for (size_t p = 0; p < n; ++p) {
    for (size_t c = 0; c < 3; ++c) to[4 * p + c] = r.pixels[channels * p + c];
    to[4 * p + 3] = channels == 4 ? r.pixels[4 * p + 3] : 255;
  }
  out.image = image;
  out.rgba = py::array_t<float>({h, w, py::ssize_t{4}}, f.rgba.data());
  out.depth = py::array_t<float>({h, w}, f.depth.data());
  out.id = py::array_t<int>({h, w}, f.id.data());
  out.rank = py::array_t<int>({h, w}, f.rank.data());
  py::array_t<float> normal({h, w, py::ssize_t{3}});
  float* nt = normal.mutable_data();
  for (const Eigen::Vector3f& v : f.normal) nt = std::copy(v.data(), v.data() + 3, nt);
  out.normal = normal;
  // A composed page always has one; a bare render made without silhouettes may not.
  std::vector<std::uint64_t> mask = f.mask;
  mask.resize(n, 0);
  out.mask = py::array_t<std::uint64_t>({h, w}, mask.data());
  out.style = style_name(r.job.plan.style);
  out.layout_choice = r.job.choice ? py::cast(r.job.choice->why()) : py::none();
  out.report = py::module_::import("json").attr("loads")(r.report);
  return out;
}

// Runs the job with the GIL released, writes `output` if given, and converts the picture.
template <typename Job>
Picture run(const Job& job, const std::optional<std::string>& output, int threads) {
  if (output && !is_page_file(*output))
    throw InputError(*output + ": expected an output file ending in .png, .exr, .pdf or .svg");
  use_threads(threads);
  Rendered r;
  {
    py::gil_scoped_release release;
    const auto start = std::chrono::steady_clock::now();
    r.job = job();
    if (output) write_page(*output, r.job.page, picture_metadata(r.job, r.job.clip.path));
    r.page = raster_page(r.job.page);
    r.pixels = png_pixels(r.page.frame, r.page.options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.report = render_report(r.job, seconds).dump();
  }
  return picture_of(r);
}

std::optional<std::string> optional_path(const py::object& path) {
  if (path.is_none()) return std::nullopt;
  return path_text(path);
}

Picture render(const Clip& clip, const std::string& style, const std::optional<int>& poses, const std::string& method,
               const std::vector<int>& priors, const py::object& layout, const std::optional<std::vector<int>>& rows,
               const std::optional<int>& segments, bool trajectory, bool arrow, const std::optional<int>& width,
               const std::optional<int>& height, const std::optional<int>& spp, const std::optional<int>& seed,
               bool outline, bool alpha, bool fixed_view, bool native_kernels, const py::object& mesh,
               const py::object& rig_map, const py::object& output, double rate, bool keep_reference_frame, bool smooth,
               double loess_bandwidth, int loess_degree, const py::object& weights, int threads) {
  const RenderArgs args{.style = style,
                        .method = method,
                        .poses = poses,
                        .width = width,
                        .height = height,
                        .spp = spp,
                        .seed = seed,
                        .segments = segments,
                        .priors = priors,
                        .layout = optional_path(layout),
                        .rows = rows,
                        .trajectory = trajectory,
                        .arrow = arrow,
                        .outline = outline,
                        .alpha = alpha,
                        .fixed_view = fixed_view,
                        .native_kernels = native_kernels,
                        .mesh = optional_path(mesh),
                        .rig_map = optional_path(rig_map)};
  const SceneSpec scene = scene_of(clip, args);
  const AspectOptions aspects =
      AnalysisArgs{rate, keep_reference_frame, smooth, loess_bandwidth, loess_degree, weights}.resolve();
  return run([&] { return run_render_job(scene, clip, aspects); }, optional_path(output), threads);
}

Picture render_scene(const py::object& path, const py::object& output, int threads) {
  const std::string file = path_text(path);
  std::optional<std::string> to;
  SceneSpec scene;
  {
    py::gil_scoped_release release;
    scene = read_scene_file(file);
  }
  if (py::isinstance<py::bool_>(output)) {
    if (output.cast<bool>()) {
      if (scene.output.empty())
        throw InputError(file + ": the scene names no \"output\"; give render_scene(path, output=FILE.png)");
      to = scene.output;
    }
  } else {
    to = optional_path(output);
  }
  return run([&] { return run_render_job(scene, AspectOptions{}); }, to, threads);
}

}  // namespace

void bind_render(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<Picture>(m, "Picture", "A rendered picture: the PNG's pixels and the AOVs of the EXR, rows top to bottom.")
      .def_readonly("width", &Picture::width)
      .def_readonly("height", &Picture::height)
      .def_readonly("image", &Picture::image,
                    "(H, W, 4) uint8 sRGB RGBA: the pixels of the CLI's PNG (alpha 255 unless alpha=True).")
      .def_readonly("rgba", &Picture::rgba, "(H, W, 4) float32 linear RGBA, alpha premultiplied (the EXR's).")
      .def_readonly("depth", &Picture::depth, "(H, W) float32 camera depth, inf where nothing is hit.")
      .def_readonly("id", &Picture::id, "(H, W) int32: the file frame of the front-most pose, -1 elsewhere.")
      .def_readonly("rank", &Picture::rank, "(H, W) int32: its rank, -1 elsewhere.")
      .def_readonly("normal", &Picture::normal, "(H, W, 3) float32 world-space normals, 0 where nothing is hit.")
      .def_readonly("mask", &Picture::mask,
                    "(H, W) uint64: bit i set where the pixel's centre ray passes through the i-th shown pose\n"
                    "of its panel, hidden parts included.")
      .def_readonly("style", &Picture::style, "The style rendered.")
      .def_readonly("layout_choice", &Picture::layout_choice,
                    "auto and thumbnail: why the strobe was kept or the poses laid out; else None.")
      .def_readonly("report", &Picture::report, "The `synopsis render --report` JSON, as a dict.")
      .def_property_readonly(
          "poses", [](const Picture& p) { return py::object(p.report["poses"]); },
          "The shown poses (rank, frame, time, opacity, bbox, coverage, ...), as the report lists them.")
      .def("__repr__", [](const Picture& p) {
        return "<synopsis.Picture " + std::to_string(p.width) + "x" + std::to_string(p.height) + ", " + p.style + ">";
      });

  m.def("render", &render, "clip"_a, py::kw_only(), "style"_a = "auto", "poses"_a = py::none(), "method"_a = "pose",
        "priors"_a = std::vector<int>{}, "layout"_a = py::none(), "rows"_a = py::none(), "segments"_a = py::none(),
        "trajectory"_a = false, "arrow"_a = false, "width"_a = py::none(), "height"_a = py::none(),
        "spp"_a = py::none(), "seed"_a = py::none(), "outline"_a = true, "alpha"_a = false, "fixed_view"_a = false,
        "native_kernels"_a = false, "mesh"_a = py::none(), "rig_map"_a = py::none(), "output"_a = py::none(),
        SYNOPSIS_ANALYSIS_KEYWORDS, "threads"_a = 0,
        "Ray-traces the clip's ranked key poses as `synopsis render CLIP` does, the keywords being its\n"
        "flags (None: the style's own; see the README's table). output: also write the picture there\n"
        "(.png, .exr, .pdf, .svg), the same bytes as the CLI's. Returns a Picture.");
  m.def("render_scene", &render_scene, "path"_a, py::kw_only(), "output"_a = py::none(), "threads"_a = 0,
        "Renders a scene file (scenes/*.json) as `synopsis render SCENE` does. output: None writes\n"
        "nothing, a path writes the picture there, True writes it where the scene's \"output\" says.\n"
        "The scene's \"report\" is not written: Picture.report holds it. Returns a Picture.");
}

}  // namespace synopsis::python
