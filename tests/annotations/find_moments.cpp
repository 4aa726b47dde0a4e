// find_moments — derives the annotated key moments of the development clips from rules on the
// skeleton, so the annotations in cmu_key_moments.json can be checked and regenerated:
//   build/find_moments > tests/annotations/cmu_key_moments.json
// Every moment was then checked by eye on stick-figure sheets (synopsis select --sheet).
//
// Heights are world Y above the floor, the floor being the 2nd percentile of the lowest foot point
// over the clip. Body height H = the standing height of the rest pose.
//   contact     a foot (ankle or toe joint) lower than 0.06 H
//   flight      neither foot in contact for at least 0.08 s
//   jump/hop    per flight: crouch = lowest hips in the 0.6 s before take-off; take-off = last
//               contact frame; apex = highest hips in flight; touchdown = first contact frame;
//               landing = lowest hips in the 0.6 s after touchdown
//   cartwheel   per stretch with the head below the hips: the inverted pose (head lowest
//               relative to the hips) and the first and last frames with a hand below 0.15 H
//   walk        the stride extremes: local maxima (over +-0.25 s) of the horizontal distance
//               between the ankles, i.e. the double-support "contact" poses of each step
//   navigate    the turns between walking forwards and backwards: where the hips' speed along
//               their facing direction changes sign, averaging over 3 units/s the other way for
//               0.5 s on each side
// Moments closer than 0.1 s are merged into one.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/clip_summary.h"
#include "motion/kinematics.h"
#include "motion/reference_frame.h"

namespace {

using synopsis::Clip;

struct Track {
  const Clip* clip = nullptr;
  int first = 0;  // first frame of motion
  int frames = 0;
  double dt = 0, height = 0, floor = 0;
  std::vector<Eigen::Vector3d> positions;
  int joints = 0;
  Eigen::Vector3d at(int f, const std::string& name) const {
    return positions[static_cast<size_t>(f) * joints + clip->skeleton.find(name)];
  }
  double y(int f, const std::string& name) const { return at(f, name).y() - floor; }
  int window(double seconds) const { return static_cast<int>(std::lround(seconds / dt)); }
};

Track track(const Clip& clip) {
  Track t;
  t.clip = &clip;
  t.joints = clip.skeleton.joint_count();
  const auto ref = synopsis::detect_reference_frame(clip.skeleton, clip.motion);
  t.first = ref ? *ref + 1 : 0;
  t.frames = clip.motion.frame_count;
  t.dt = clip.motion.frame_time;
  t.height = synopsis::summarize(clip).rest_height;
  t.positions = synopsis::joint_positions(clip.skeleton, clip.motion);
  std::vector<double> lows;
  for (int f = t.first; f < t.frames; ++f)
    lows.push_back(std::min(
        {t.at(f, "LeftFoot").y(), t.at(f, "LeftToeBase").y(), t.at(f, "RightFoot").y(), t.at(f, "RightToeBase").y()}));
  std::sort(lows.begin(), lows.end());
  t.floor = lows[lows.size() / 50];
  return t;
}

bool foot_down(const Track& t, int f, const char* side) {
  const std::string s(side);
  return std::min(t.y(f, s + "Foot"), t.y(f, s + "ToeBase")) < 0.06 * t.height;
}

template <class Score>
int argbest(int a, int b, Score score) {  // the frame in [a, b] with the largest score
  int best = a;
  for (int f = a; f <= b; ++f)
    if (score(f) > score(best)) best = f;
  return best;
}

nlohmann::json moment(const Track& t, int frame, const std::string& label) {
  return {{"frame", frame}, {"time", frame * t.dt}, {"label", label}};
}

nlohmann::json jumps(const Track& t) {
  nlohmann::json out = nlohmann::json::array();
  const int min_flight = t.window(0.08);
  for (int f = t.first; f < t.frames; ++f) {
    if (foot_down(t, f, "Left") || foot_down(t, f, "Right")) continue;
    int end = f;
    while (end + 1 < t.frames && !foot_down(t, end + 1, "Left") && !foot_down(t, end + 1, "Right")) ++end;
    if (end - f + 1 >= min_flight && f - 1 >= t.first && end + 1 < t.frames) {
      const int takeoff = f - 1, touchdown = end + 1;
      const auto low_hips = [&](int g) { return -t.y(g, "Hips"); };
      out.push_back(
          moment(t, argbest(std::max(t.first, takeoff - t.window(0.6)), takeoff, low_hips), "crouch before take-off"));
      out.push_back(moment(t, takeoff, "take-off (last foot contact)"));
      out.push_back(moment(t, argbest(f, end, [&](int g) { return t.y(g, "Hips"); }), "apex of flight"));
      out.push_back(moment(t, touchdown, "touchdown (first foot contact)"));
      out.push_back(moment(t, argbest(touchdown, std::min(t.frames - 1, touchdown + t.window(0.6)), low_hips),
                           "deepest landing crouch"));
    }
    f = end;
  }
  return out;
}

nlohmann::json cartwheels(const Track& t) {
  nlohmann::json out = nlohmann::json::array();
  const auto inverted = [&](int f) { return t.y(f, "Hips") - t.y(f, "Head"); };
  const auto hand_down = [&](int f) { return std::min(t.y(f, "LeftHand"), t.y(f, "RightHand")) < 0.15 * t.height; };
  for (int f = t.first; f < t.frames; ++f) {
    if (inverted(f) <= 0) continue;
    int end = f;
    while (end + 1 < t.frames && inverted(end + 1) > 0) ++end;
    int a = f, b = end;
    while (a > t.first && hand_down(a - 1)) --a;
    while (b + 1 < t.frames && hand_down(b + 1)) ++b;
    out.push_back(moment(t, a, "first hand down"));
    out.push_back(moment(t, argbest(f, end, inverted), "inverted, hands on the floor"));
    out.push_back(moment(t, b, "last hand leaves the floor"));
    f = end;
  }
  return out;
}

nlohmann::json strides(const Track& t) {
  nlohmann::json out = nlohmann::json::array();
  const auto spread = [&](int f) {
    Eigen::Vector3d d = t.at(f, "LeftFoot") - t.at(f, "RightFoot");
    d.y() = 0;
    return d.norm();
  };
  const int w = t.window(0.25);
  for (int f = t.first + w; f < t.frames - w; ++f)
    if (argbest(f - w, f + w, spread) == f && spread(f) > 0.15 * t.height) out.push_back(moment(t, f, "widest stride"));
  return out;
}

nlohmann::json turns(const Track& t) {
  nlohmann::json out = nlohmann::json::array();
  const int h = t.window(0.1);
  // Walking speed along the hips' facing direction (+Z at rest): > 0 forwards, < 0 backwards.
  std::vector<double> along(t.frames, 0.0);
  for (int f = t.first + h; f < t.frames - h; ++f) {
    Eigen::Vector3d v = (t.at(f + h, "Hips") - t.at(f - h, "Hips")) / (2 * h * t.dt);
    Eigen::Vector3d facing = t.clip->motion.rotation(f, 0) * Eigen::Vector3d::UnitZ();
    v.y() = facing.y() = 0;
    along[f] = v.dot(facing.normalized());
  }
  const int w = t.window(0.5);
  const auto mean = [&](int a, int b) {
    double sum = 0;
    for (int f = a; f < b; ++f) sum += along[f];
    return sum / (b - a);
  };
  for (int f = t.first + h + w; f < t.frames - h - w; ++f) {
    const bool flips = (along[f - 1] > 0) != (along[f] > 0);
    const double before = mean(f - w, f), after = mean(f, f + w);
    if (flips && std::abs(before) > 3.0 && std::abs(after) > 3.0 && (before > 0) != (after > 0))
      out.push_back(moment(
          t, f, before > 0 ? "turn from walking forwards to backwards" : "turn from walking backwards to forwards"));
  }
  return out;
}

// Moments closer than `gap` seconds are one moment (e.g. one hop's landing crouch is the next
// hop's crouch before take-off): the first is kept, with both labels.
nlohmann::json merge_close(const nlohmann::json& moments, double gap) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& m : moments) {
    if (!out.empty() && m["time"].get<double>() - out.back()["time"].get<double>() < gap) {
      out.back()["label"] = out.back()["label"].get<std::string>() + " / " + m["label"].get<std::string>();
      continue;
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace

int main() {
  const std::string mocap = SYNOPSIS_SOURCE_DIR "/tests/data/mocap/";
  struct Entry {
    const char* file;
    const char* split;
    const char* kind;
  };
  const Entry entries[] = {
      {"cmu_131_04_start_hop_stop.bvh", "development", "jump"},
      {"cmu_49_03_jump_up_down_hop_one_foot.bvh", "development", "jump"},
      {"cmu_02_01_walk.bvh", "development", "walk"},
      {"cmu_01_01_playground_forward_jumps.bvh", "test", "jump"},
      {"cmu_49_08_cartwheels.bvh", "test", "cartwheel"},
      {"cmu_09_12_navigate_walk_forward_backward_sideways.bvh", "test", "navigate"},
  };
  nlohmann::json doc;
  doc["tolerance"] = 0.1;
  doc["how"] =
      "derived by tests/annotations/find_moments.cpp (rules in its header), checked by eye on stick-figure sheets";
  for (const Entry& e : entries) {
    const Clip clip = synopsis::load_clip(mocap + e.file);
    const Track t = track(clip);
    const std::string kind = e.kind;
    const nlohmann::json moments = kind == "jump"        ? jumps(t)
                                   : kind == "cartwheel" ? cartwheels(t)
                                   : kind == "walk"      ? strides(t)
                                                         : turns(t);
    const nlohmann::json merged = merge_close(moments, 0.1);
    doc["clips"].push_back(
        {{"clip", std::string("../data/mocap/") + e.file}, {"split", e.split}, {"rule", kind}, {"moments", merged}});
  }
  std::cout << doc.dump(1) << "\n";
}
