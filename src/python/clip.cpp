// clip.cpp — synopsis.Clip, synopsis.load and Clip.from_arrays: a clip from a file or from numpy.
//
// A Clip is the library's Clip as load_clip returns it (Y-up, its rest pose a body: motion/
// convention.h), read-only from Python. from_arrays builds the same Skeleton and Motion from
// arrays and settles its convention as load_clip does, so the arrays a Clip gives back make the
// same clip again.
#include "motion/clip.h"

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "motion/kinematics.h"
#include "python/arrays.h"
#include "python/module.h"
#include "util/error.h"
#include "util/limits.h"

namespace synopsis::python {

namespace {

std::string axis_name(const Eigen::Vector3d& up) {
  int axis = 0;
  up.cwiseAbs().maxCoeff(&axis);
  return std::string(up[axis] < 0 ? "-" : "+") + "xyz"[axis];
}

void warn(const std::vector<std::string>& warnings) {
  const py::object python_warn = py::module_::import("warnings").attr("warn");
  for (const std::string& w : warnings) python_warn(text(w), py::handle(PyExc_UserWarning));
}

Clip load(const py::object& path, const py::object& asf, double scale, const std::string& up, int threads) {
  const std::string file = path_text(path);
  // The range scene files and --scale allow.
  if (!(scale >= 1e-6 && scale <= 1e6))
    throw InputError("load: scale must be in [1e-6, 1e6], not " + py::str(py::float_(scale)).cast<std::string>());
  LoadOptions options;
  options.scale = scale;
  if (!asf.is_none()) options.asf_path = path_text(asf);
  options.up = up_axis_named(up);
  use_threads(threads);
  Clip clip;
  {
    py::gil_scoped_release release;
    clip = load_clip(file, options);
  }
  warn(clip.warnings);
  return clip;
}

Skeleton skeleton_of(const std::vector<std::string>& names, const std::vector<int>& parents, const DoubleArray& offsets,
                     const py::object& end_sites) {
  const auto joints = static_cast<py::ssize_t>(names.size());
  if (joints == 0) throw InputError("from_arrays: expected at least one joint name");
  if (joints > int_limit(Limit::kJoints))
    throw InputError("from_arrays: " + counted(joints, "joint") +
                     " are too many joints: " + over_limit(Limit::kJoints));
  Skeleton s;
  s.names = names;
  std::set<std::string> seen;
  for (const std::string& n : names)
    if (!seen.insert(n).second) throw InputError("from_arrays: joint name '" + n + "' is given twice");
  if (parents.size() != names.size())
    throw InputError("from_arrays: expected " + counted(joints, "parent") + " (one a joint name), found " +
                     std::to_string(parents.size()));
  for (py::ssize_t j = 0; j < joints; ++j) {
    const int p = parents[static_cast<size_t>(j)];
    if (j == 0 && p != -1)
      throw InputError("from_arrays: parents[0] is " + std::to_string(p) + "; expected -1 (joint 0 is the root)");
    if (j > 0 && (p < 0 || p >= j))
      throw InputError("from_arrays: parents[" + std::to_string(j) + "] is " + std::to_string(p) +
                       "; expected a joint before it, 0.." + std::to_string(j - 1) +
                       " (parents come before their children)");
  }
  s.parents = parents;
  check_array(offsets, "from_arrays: offsets", {joints, 3}, "(" + std::to_string(joints) + ", 3), one row a joint");
  for (py::ssize_t j = 0; j < joints; ++j) s.offsets.emplace_back(offsets.at(j, 0), offsets.at(j, 1), offsets.at(j, 2));
  if (!end_sites.is_none()) {
    for (const py::handle site : end_sites) {
      const auto pair = site.cast<std::pair<int, DoubleArray>>();
      if (pair.first < 0 || pair.first >= joints)
        throw InputError("from_arrays: end site of joint " + std::to_string(pair.first) + ": expected a joint 0.." +
                         std::to_string(joints - 1));
      check_array(pair.second, "from_arrays: end site offset", {3}, "3 numbers");
      s.end_sites.push_back({pair.first, {pair.second.at(0), pair.second.at(1), pair.second.at(2)}});
    }
  }
  return s;
}

Clip from_arrays(const std::vector<std::string>& names, const std::vector<int>& parents, const DoubleArray& offsets,
                 const DoubleArray& rotations, const DoubleArray& translations, double frame_time,
                 const py::object& end_sites, const std::string& up, const std::string& name) {
  Clip clip;
  clip.path = name;
  clip.skeleton = skeleton_of(names, parents, offsets, end_sites);
  const int joints = clip.skeleton.joint_count();
  const std::string j = std::to_string(joints);
  check_array(rotations, "from_arrays: rotations", {-1, joints, 4},
              "(frames, " + j + ", 4): a unit quaternion (w, x, y, z) a joint a frame");
  const auto frames = static_cast<int>(rotations.shape(0));
  if (frames < 1) throw InputError("from_arrays: expected at least one frame of rotations");
  const std::string f = std::to_string(frames);
  if (static_cast<std::int64_t>(frames) * joints > limit(Limit::kJointPoses))
    throw InputError("from_arrays: " + f + " frames of " + counted(joints, "joint") +
                     " are too many joint poses: " + over_limit(Limit::kJointPoses));
  const bool root_only = translations.ndim() == 2;
  if (root_only)
    check_array(translations, "from_arrays: translations", {frames, 3},
                "(" + f + ", 3) root positions or (" + f + ", " + j + ", 3) local translations");
  else
    check_array(translations, "from_arrays: translations", {frames, joints, 3},
                "(" + f + ", 3) root positions or (" + f + ", " + j + ", 3) local translations");
  if (!(std::isfinite(frame_time) && frame_time > 0))
    throw InputError("from_arrays: frame_time must be a positive number of seconds");
  const UpAxis up_axis = up_axis_named(up);

  clip.motion = Motion(frames, joints, frame_time);
  const double* q = rotations.data();
  const double* t = translations.data();
  for (int k = 0; k < frames; ++k) {
    for (int i = 0; i < joints; ++i, q += 4) {
      Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
      const double norm2 = rotation.squaredNorm();
      if (norm2 < 1e-12)
        throw InputError("from_arrays: rotations[" + std::to_string(k) + ", " + std::to_string(i) +
                         "]: expected a unit quaternion (w, x, y, z), found a zero one");
      // One that is unit already, to rounding, is kept bit for bit: a loaded clip's arrays make
      // exactly that clip again.
      if (std::abs(norm2 - 1.0) > 1e-12) rotation.normalize();
      clip.motion.rotation(k, i) = rotation;
      if (root_only) {
        clip.motion.translation(k, i) = i == 0 ? Eigen::Vector3d(t[0], t[1], t[2]) : clip.skeleton.offsets[i];
      } else {
        clip.motion.translation(k, i) = Eigen::Vector3d(t[0], t[1], t[2]);
        t += 3;
      }
    }
    if (root_only) t += 3;
  }
  clip.convention = settle_convention(up_axis, &clip.skeleton, &clip.motion);
  return clip;
}

// Frames x joints x 4 of the local rotations, (w, x, y, z).
py::array_t<double> rotations_of(const Clip& clip) {
  const Motion& m = clip.motion;
  py::array_t<double> out(
      {static_cast<py::ssize_t>(m.frame_count), static_cast<py::ssize_t>(m.joint_count), static_cast<py::ssize_t>(4)});
  double* to = out.mutable_data();
  for (const Eigen::Quaterniond& q : m.rotations) {
    *to++ = q.w();
    *to++ = q.x();
    *to++ = q.y();
    *to++ = q.z();
  }
  return out;
}

std::vector<py::ssize_t> per_joint(const Clip& clip) {
  return {static_cast<py::ssize_t>(clip.motion.frame_count), static_cast<py::ssize_t>(clip.motion.joint_count), 3};
}

}  // namespace

void bind_clip(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<Clip>(m, "Clip",
                   "A motion clip: a skeleton and one local transform per joint per frame, turned Y-up, its rest\n"
                   "pose a standing body (as the library reads every clip). Frames are 0-based indices into the\n"
                   "file's motion section. Read-only; make one with load() or Clip.from_arrays().")
      .def_static("from_arrays", &from_arrays, "names"_a, "parents"_a, "offsets"_a, "rotations"_a, "translations"_a,
                  "frame_time"_a, py::kw_only(), "end_sites"_a = py::none(), "up"_a = "auto", "name"_a = "<arrays>",
                  "A clip from motion computed in Python, no file.\n\n"
                  "names: J unique joint names. parents: J indices, -1 for the root (joint 0), every other\n"
                  "joint's parent before it. offsets: (J, 3) rest offsets in the parent's frame.\n"
                  "rotations: (F, J, 4) local rotations as quaternions (w, x, y, z), normalised if not unit.\n"
                  "translations: (F, 3) root positions, the other joints at their offsets, or (F, J, 3)\n"
                  "local translations. frame_time: seconds between frames. end_sites: [(joint, (x, y, z))]\n"
                  "leaf points (heads, hands, feet tips; the mannequin's limbs end there). up: the data's up\n"
                  "axis, 'auto' (read from the motion), 'y' or 'z'; the clip is turned Y-up as load() does.\n"
                  "name: what messages and pictures call it. World joint i at frame f is\n"
                  "world(parent) * translate(translations[f, i]) * rotate(rotations[f, i]).\n"
                  "Raises ValueError for arrays of the wrong shape, values that are not finite, bad parents.")
      .def_property_readonly(
          "path", [](const Clip& c) { return c.path; }, "The path it was loaded from (from_arrays: its name).")
      .def_property_readonly(
          "skeleton_path", [](const Clip& c) { return c.skeleton_path; },
          "The .asf of an AMC clip; the path itself for BVH; empty for from_arrays.")
      .def_property_readonly(
          "joint_names",
          [](const Clip& c) {
            py::list names;
            for (const std::string& n : c.skeleton.names) names.append(text(n));
            return names;
          },
          "The joint names, parents before children.")
      .def_property_readonly(
          "parents", [](const Clip& c) { return c.skeleton.parents; }, "Each joint's parent index, -1 for the root.")
      .def_property_readonly(
          "offsets",
          [](const Clip& c) {
            return points_array(c.skeleton.offsets, {c.skeleton.joint_count(), 3});
          },
          "(J, 3) rest offsets, each in its parent's frame (after turning Y-up).")
      .def_property_readonly(
          "end_sites",
          [](const Clip& c) {
            py::list sites;
            for (const EndSite& e : c.skeleton.end_sites)
              sites.append(py::make_tuple(e.joint, points_array({e.offset}, {3})));
            return sites;
          },
          "[(joint, offset)]: the leaf points (BVH End Site), offset in the joint's frame.")
      .def_property_readonly(
          "frame_time", [](const Clip& c) { return c.motion.frame_time; }, "Seconds between frames.")
      .def_property_readonly(
          "frame_count", [](const Clip& c) { return c.motion.frame_count; }, "Every frame of the file.")
      .def_property_readonly(
          "joint_count", [](const Clip& c) { return c.motion.joint_count; }, "Joints (end sites not counted).")
      .def_property_readonly(
          "duration", [](const Clip& c) { return c.motion.duration(); }, "Seconds from the first frame to the last.")
      .def_property_readonly(
          "up", [](const Clip& c) { return axis_name(c.convention.file_up); },
          "The file's up axis ('+y', '+z', ...), before the clip was turned Y-up.")
      .def_property_readonly(
          "metres_per_unit", [](const Clip& c) { return c.convention.metres_per_unit; },
          "Metres per length unit, from the guessed units (or a 1.75 m person where none fits).")
      .def_property_readonly(
          "rest_frame",
          [](const Clip& c) { return c.convention.rest_frame >= 0 ? py::cast(c.convention.rest_frame) : py::none(); },
          "The frame the rest pose was rebased on, or None (the file's rest pose is a body).")
      .def_property_readonly(
          "warnings",
          [](const Clip& c) {
            py::list lines;
            for (const std::string& w : c.warnings) lines.append(text(w));
            return lines;
          },
          "What the reader read past or guessed, one line each.")
      .def(
          "positions",
          [](const Clip& c) {
            std::vector<Eigen::Vector3d> world;
            {
              py::gil_scoped_release release;
              world = joint_positions(c.skeleton, c.motion);
            }
            return points_array(world, per_joint(c));
          },
          "(F, J, 3) world positions of every joint (forward kinematics).")
      .def("rotations", &rotations_of, "(F, J, 4) local rotations, unit quaternions in (w, x, y, z) order.")
      .def(
          "translations", [](const Clip& c) { return points_array(c.motion.translations, per_joint(c)); },
          "(F, J, 3) local translations: the root's world position, the other joints' offsets (or their\n"
          "position channels).")
      .def("__repr__", [](const Clip& c) {
        return "<synopsis.Clip '" + c.path + "': " + counted(c.motion.frame_count, "frame") + ", " +
               counted(c.motion.joint_count, "joint") + ">";
      });

  m.def("load", &load, "path"_a, "asf"_a = py::none(), py::kw_only(), "scale"_a = LoadOptions{}.scale, "up"_a = "auto",
        "threads"_a = 0,
        "Reads a clip: a .bvh file, or an .amc file whose .asf lies beside it or is given as asf.\n"
        "scale multiplies every length; up is the file's up axis ('auto', 'y', 'z'). What the reader read\n"
        "past is a UserWarning (and in Clip.warnings). Raises ValueError with the CLI's message for a\n"
        "missing or bad file.");
}

}  // namespace synopsis::python
