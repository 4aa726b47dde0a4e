// analysis.cpp — synopsis.aspects and synopsis.select: what `synopsis aspects --raw` and
// `synopsis select --json` give, as numpy arrays and Python objects.
//
// The defaults are the CLI's (select: 5 poses by the pose method at 30 analysis frames a second),
// so the same call gives the CLI's answer. The results are converted once, when the call returns.
#include <optional>
#include <string>
#include <vector>

#include "affinity/affinity.h"
#include "motion/clip.h"
#include "pipeline/key_poses.h"
#include "python/arrays.h"
#include "python/module.h"
#include "util/error.h"

namespace synopsis::python {

namespace {

struct AspectsResult {
  py::array frames;
  double frame_time = 0.0;
  py::object reference_frame;
  py::dict features, affinity, blocks;
  py::array body_pose;
};

struct SelectionResult {
  std::vector<KeyPose> poses;
  std::string method;
  int dims = 0;
  py::array curve, smooth_curve, r, analysis_frames;
  double analysis_frame_time = 0.0;
  py::object reference_frame, stress, delta, gamma;
  py::dict stress_per_matrix;
  int iterations = 0;
  bool converged = false, scalable = false;
};

py::object optional_int(const std::optional<int>& value) { return value ? py::cast(*value) : py::none(); }

AspectsResult aspects_of(const Clip& clip, bool time_window, double rate, bool keep_reference_frame, bool smooth,
                         double loess_bandwidth, int loess_degree, const py::object& weights, int threads) {
  const AspectOptions options =
      AnalysisArgs{rate, keep_reference_frame, smooth, loess_bandwidth, loess_degree, weights}.resolve();
  use_threads(threads);
  Aspects aspects;
  std::array<Eigen::MatrixXf, kAspectCount> matrices;
  {
    py::gil_scoped_release release;
    aspects = compute_aspects(clip.skeleton, clip.motion, options);
    matrices = affinity_matrices(aspects, {time_window});
  }
  AspectsResult out;
  out.frames = vector_array(aspects.frames);
  out.frame_time = aspects.frame_time;
  out.reference_frame = optional_int(aspects.skipped_reference_frame);
  for (AspectKind kind : kAllAspects) {
    const char* name = aspect_name(kind);
    out.features[name] = matrix_array(aspects[kind].features);
    out.affinity[name] = matrix_array(matrices[static_cast<int>(kind)]);
    py::list blocks;
    for (const FeatureBlock& b : aspects[kind].blocks)
      blocks.append(py::dict(py::arg("joint") = text(clip.skeleton.names[b.joint]), py::arg("columns") = b.width,
                             py::arg("weight") = b.weight));
    out.blocks[name] = blocks;
  }
  out.body_pose = matrix_array(aspects.body_pose);
  return out;
}

// select's own checks are the CLI's flag checks; the library checks the rest.
KeyPoseOptions selection_options(const std::optional<int>& poses, const std::optional<double>& threshold,
                                 const std::string& method, const std::optional<int>& dims,
                                 const std::vector<int>& priors, const std::optional<double>& delta,
                                 const std::optional<double>& gamma, bool time_window) {
  if (poses && threshold) throw InputError("select: give poses or threshold, not both");
  if (poses && *poses < 1) throw InputError("select: poses must be >= 1, not " + std::to_string(*poses));
  if (threshold && !(*threshold > 0)) throw InputError("select: threshold must be > 0");
  if (dims && *dims < 1) throw InputError("select: dims must be >= 1 (None: chosen from the stress)");
  for (const auto& [value, name] : {std::pair{delta, "delta"}, std::pair{gamma, "gamma"}})
    if (value && !(*value > 0))
      throw InputError(std::string("select: ") + name + " must be > 0 seconds (None: the method's own)");
  KeyPoseOptions o;
  o.method = parse_key_pose_method(method);
  o.selection.poses = poses.value_or(threshold ? 0 : 5);
  o.selection.threshold = threshold.value_or(0.0);
  o.embedding.dims = dims.value_or(0);  // 0: the library's own choice, as for every unset number here
  o.prior_frames = priors;
  o.delta_seconds = delta.value_or(0.0);
  o.gamma_seconds = gamma.value_or(0.0);
  o.embedding.affinity.time_window = time_window;
  return o;
}

SelectionResult select_poses(const Clip& clip, const std::optional<int>& poses, const std::optional<double>& threshold,
                             const std::string& method, const std::optional<int>& dims, const std::vector<int>& priors,
                             const std::optional<double>& delta, const std::optional<double>& gamma, bool time_window,
                             double rate, bool keep_reference_frame, bool smooth, double loess_bandwidth,
                             int loess_degree, const py::object& weights, int threads) {
  KeyPoseOptions options = selection_options(poses, threshold, method, dims, priors, delta, gamma, time_window);
  options.aspects = AnalysisArgs{rate, keep_reference_frame, smooth, loess_bandwidth, loess_degree, weights}.resolve();
  use_threads(threads);
  KeyPoseResult r;
  {
    py::gil_scoped_release release;
    r = find_key_poses(clip, options);
  }
  SelectionResult out;
  out.poses = r.poses;
  out.method = key_pose_method_name(options.method);
  out.dims = r.embedding.dims();
  out.curve = matrix_array(r.curve);
  out.smooth_curve = matrix_array(r.ranking.smooth_curve);
  out.r = vector_array(r.ranking.initial_r);
  out.analysis_frames = vector_array(r.aspects.frames);
  out.analysis_frame_time = r.aspects.frame_time;
  out.reference_frame = optional_int(r.aspects.skipped_reference_frame);
  const StressReport& s = r.embedding.stress;
  out.stress = s.overall ? py::cast(*s.overall) : py::none();
  if (r.ranking.delta > 0) {  // the paper's selection: its windows, in seconds
    out.delta = py::cast(r.ranking.delta * r.aspects.frame_time);
    out.gamma = py::cast(r.ranking.gamma * r.aspects.frame_time);
  } else {
    out.delta = out.gamma = py::none();
  }
  if (s.overall)
    for (AspectKind kind : kAllAspects) out.stress_per_matrix[aspect_name(kind)] = s.per_matrix[static_cast<int>(kind)];
  out.iterations = s.iterations;
  out.converged = s.converged;
  out.scalable = s.scalable;
  return out;
}

}  // namespace

void bind_analysis(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<KeyPose>(m, "Pose", "One ranked key pose.")
      .def_readonly("rank", &KeyPose::rank, "1 = the most important.")
      .def_readonly("frame", &KeyPose::frame, "The file frame (0-based).")
      .def_readonly("time", &KeyPose::time, "frame x the clip's frame time, seconds.")
      .def_readonly("score", &KeyPose::score,
                    "w_p r_p when it was picked (the paper's selection), or the method's own.")
      .def_readonly("index", &KeyPose::index, "The analysis frame (a row of Selection.curve).")
      .def("__repr__", [](const KeyPose& p) {
        return py::str("Pose(rank={}, frame={}, time={:.3f}, score={:.4f})").format(p.rank, p.frame, p.time, p.score);
      });

  py::class_<SelectionResult>(m, "Selection", "What select() found, as `synopsis select --json` reports it.")
      .def_readonly("poses", &SelectionResult::poses, "The key poses in rank order.")
      .def_readonly("method", &SelectionResult::method)
      .def_readonly("dims", &SelectionResult::dims, "The embedding's dimensions (0 for raw and the baselines).")
      .def_readonly("curve", &SelectionResult::curve,
                    "(N, d) the curve the selection ran on, one row an analysis frame.")
      .def_readonly("smooth_curve", &SelectionResult::smooth_curve,
                    "(N, d) C-bar before any pick (Eq. 6); empty for the baselines.")
      .def_readonly("r", &SelectionResult::r, "(N,) r_p before any pick (Eq. 7); empty for the baselines.")
      .def_readonly("analysis_frames", &SelectionResult::analysis_frames, "(N,) the file frame of each analysis frame.")
      .def_readonly("analysis_frame_time", &SelectionResult::analysis_frame_time, "Seconds between analysis frames.")
      .def_readonly("reference_frame", &SelectionResult::reference_frame,
                    "The leading reference pose the analysis skipped, or None.")
      .def_readonly("stress", &SelectionResult::stress,
                    "Kruskal stress-1 of the embedding; None for pca, raw, baselines.")
      .def_readonly("stress_per_matrix", &SelectionResult::stress_per_matrix)
      .def_readonly("iterations", &SelectionResult::iterations)
      .def_readonly("converged", &SelectionResult::converged)
      .def_readonly("scalable", &SelectionResult::scalable, "Whether the long-clip scheme replaced SMACOF.")
      .def_readonly("delta", &SelectionResult::delta, "Eq. 6's window in seconds; None for the baselines.")
      .def_readonly("gamma", &SelectionResult::gamma, "Eq. 8's window in seconds; None for the baselines.")
      .def("__repr__", [](const SelectionResult& s) {
        return "<synopsis.Selection: " + counted(static_cast<long>(s.poses.size()), "pose") + " by " + s.method + ">";
      });

  py::class_<AspectsResult>(m, "Aspects", "The four motion aspects (paper 4.1) and their affinity matrices (4.2).")
      .def_readonly("frames", &AspectsResult::frames, "(N,) the file frame of each analysis frame.")
      .def_readonly("frame_time", &AspectsResult::frame_time, "Seconds between analysis frames.")
      .def_readonly("reference_frame", &AspectsResult::reference_frame, "The skipped reference pose, or None.")
      .def_readonly("features", &AspectsResult::features,
                    "{aspect: (N, columns)}: positions, angles, velocities, angular_speeds.")
      .def_readonly("affinity", &AspectsResult::affinity,
                    "{aspect: (N, N) float32}: the distance matrices `synopsis aspects --raw` writes as .npy.")
      .def_readonly("blocks", &AspectsResult::blocks, "{aspect: [{joint, columns, weight}]}: what went in.")
      .def_readonly("body_pose", &AspectsResult::body_pose, "(N, 3 x joints) every joint in the body's own frame.");

  m.def("aspects", &aspects_of, "clip"_a, py::kw_only(), "time_window"_a = false, SYNOPSIS_ANALYSIS_KEYWORDS,
        "threads"_a = 0,
        "The aspects and affinity matrices of a clip, as `synopsis aspects --raw`. time_window: Eq. 2.\n"
        "Analysis keywords (all functions): rate (analysis fps; 0 = the file's), keep_reference_frame,\n"
        "smooth (Loess), loess_bandwidth (seconds), loess_degree (1 or 2), weights (a joint weights file\n"
        "or the same JSON as a dict). threads: 0 = all cores; results do not depend on it.");

  static const std::string select_doc =
      "The ranked key poses of a clip, as `synopsis select --json` (5 poses unless poses or threshold\n"
      "is given). method: " +
      key_pose_method_list() +
      ".\npriors: file frames picked first. dims, delta, gamma (seconds): None is the method's own.\n"
      "Returns a Selection: the poses, the curve, r_p and C-bar as arrays, the windows and the stress.";
  m.def("select", &select_poses, "clip"_a, py::kw_only(), "poses"_a = py::none(), "threshold"_a = py::none(),
        "method"_a = "pose", "dims"_a = py::none(), "priors"_a = std::vector<int>{}, "delta"_a = py::none(),
        "gamma"_a = py::none(), "time_window"_a = false, SYNOPSIS_ANALYSIS_KEYWORDS, "threads"_a = 0,
        select_doc.c_str());
}

}  // namespace synopsis::python
