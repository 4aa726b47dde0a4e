#include "motion/segmentation.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "motion/kinematics.h"
#include "motion/loess.h"
#include "motion/reference_frame.h"
#include "util/error.h"
#include "util/quantile.h"

namespace synopsis {

namespace {

using Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTypicalSpeedPercentile = 0.75;
constexpr double kExtentSampleSeconds = 0.1;

void validate(const Clip& clip, const SegmentationOptions& o) {
  const Motion& m = clip.motion;
  if (m.frame_count < 1) throw InputError("segmentation: the clip has no frames");
  if (m.joint_count < 1 || clip.skeleton.joint_count() < 1) throw InputError("segmentation: the clip has no joints");
  if (!std::isfinite(m.frame_time) || !(m.frame_time > 0))
    throw InputError("segmentation: the frame time must be finite and > 0");
  if (o.max_segments < 1) throw InputError("segmentation: max segments must be >= 1");
  const auto positive = [](double v, const char* name) {
    if (!std::isfinite(v) || !(v > 0))
      throw InputError(std::string("segmentation: ") + name + " must be finite and > 0");
  };
  const auto non_negative = [](double v, const char* name) {
    if (!std::isfinite(v) || !(v >= 0))
      throw InputError(std::string("segmentation: ") + name + " must be finite and >= 0");
  };
  const auto fraction = [](double v, const char* name) {
    if (!std::isfinite(v) || !(v > 0 && v < 1))
      throw InputError(std::string("segmentation: ") + name + " must be in (0, 1)");
  };
  positive(o.min_seconds, "min seconds");
  positive(o.turn_window_seconds, "the turn window");
  non_negative(o.smoothing_seconds, "the smoothing window");
  non_negative(o.min_window_heights, "the minimum travel window");
  non_negative(o.min_travel_heights, "the minimum travel");
  non_negative(o.body_height, "the body height");
  if (!std::isfinite(o.turn_degrees) || !(o.turn_degrees > 0 && o.turn_degrees <= 180))
    throw InputError("segmentation: the turn must be in (0, 180] degrees");
  fraction(o.still_fraction, "the still fraction");
  fraction(o.chord_fraction, "the chord fraction");
}

// Largest distance between two points of the path, sampled every `stride` points and at the end.
double extent(const std::vector<Vector2d>& path, int stride) {
  std::vector<Vector2d> samples;
  for (size_t i = 0; i < path.size(); i += static_cast<size_t>(stride)) samples.push_back(path[i]);
  if ((path.size() - 1) % static_cast<size_t>(stride) != 0) samples.push_back(path.back());
  double best = 0.0;
  for (size_t i = 0; i < samples.size(); ++i)
    for (size_t j = i + 1; j < samples.size(); ++j) best = std::max(best, (samples[i] - samples[j]).squaredNorm());
  return std::sqrt(best);
}

// Angle between two vectors, degrees in [0, 180].
double angle_degrees(const Vector2d& a, const Vector2d& b) {
  const double cross = a.x() * b.y() - a.y() * b.x();
  return std::atan2(std::abs(cross), a.dot(b)) * 180.0 / kPi;
}

// Whether v[i] is a local extremum over [i - w, i + w] (clipped to the valid entries): `better`
// strictly against the entries before, at least as good as those after. Entries with valid[k]
// false are ignored.
template <class Better>
bool local_extremum(const std::vector<double>& v, const std::vector<bool>& valid, int i, int w, Better better) {
  const int n = static_cast<int>(v.size());
  for (int k = std::max(0, i - w); k < i; ++k)
    if (valid[k] && !better(v[i], v[k])) return false;
  for (int k = i + 1; k <= std::min(n - 1, i + w); ++k)
    if (valid[k] && better(v[k], v[i])) return false;
  return true;
}

}  // namespace

const char* cut_name(ClipSegment::Cut cut) {
  switch (cut) {
    case ClipSegment::Cut::kStart: return "start";
    case ClipSegment::Cut::kTurn: return "turn";
    case ClipSegment::Cut::kStill: return "still";
  }
  return "?";
}

namespace {

// The analysed frames' floor path (x, z of the root), smoothed.
std::vector<Vector2d> smoothed_floor_path(const Motion& motion, int first, const SegmentationOptions& options) {
  const double dt = motion.frame_time;
  const int m = motion.frame_count - first;
  std::vector<double> x(static_cast<size_t>(m)), z(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) {
    const Eigen::Vector3d& p = motion.translation(first + i, 0);
    x[i] = p.x();
    z[i] = p.z();
  }
  const int h = static_cast<int>(std::lround(options.smoothing_seconds / (2.0 * dt)));
  if (h >= 1) {
    const LoessFilter filter(h, 1);
    std::vector<double> sx(x.size()), sz(z.size());
    filter.apply(x.data(), sx.data(), m);
    filter.apply(z.data(), sz.data(), m);
    x.swap(sx);
    z.swap(sz);
  }
  std::vector<Vector2d> path(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) path[i] = Vector2d(x[i], z[i]);
  return path;
}

// Headings over a window of travel either side, and the turn between them (d.turn, -1 where a
// window runs off the path or its chord is too short); true where there is a turn.
std::vector<bool> measure_turns(const std::vector<Vector2d>& path, const std::vector<double>& arc,
                                const SegmentationOptions& options, SegmentationDetails& d) {
  const int m = static_cast<int>(path.size());
  const double L = d.travel_window;
  const double min_chord = options.chord_fraction * L;
  std::vector<bool> has_turn(static_cast<size_t>(m), false);
  for (int i = 0; i < m; ++i) {
    // Before: the last frame g with arc[g] <= arc[i] - L; after: the first with arc[g] >= arc[i] + L.
    const auto back = std::upper_bound(arc.begin(), arc.end(), arc[i] - L);
    if (back == arc.begin()) continue;
    const auto ahead = std::lower_bound(arc.begin(), arc.end(), arc[i] + L);
    if (ahead == arc.end()) continue;
    const Vector2d before = path[i] - path[static_cast<size_t>(back - arc.begin() - 1)];
    const Vector2d after = path[static_cast<size_t>(ahead - arc.begin())] - path[i];
    if (before.norm() < min_chord || after.norm() < min_chord) continue;
    d.turn[i] = angle_degrees(before, after);
    has_turn[i] = true;
  }
  return has_turn;
}

// Candidates: the still points and the turns away from them, strongest first (d.candidates).
void find_candidates(const std::vector<double>& arc, const std::vector<bool>& has_turn, double dt, int first,
                     const SegmentationOptions& options, SegmentationDetails& d) {
  const int m = static_cast<int>(arc.size());
  const double L = d.travel_window;
  const int w = std::max(1, static_cast<int>(std::lround(options.turn_window_seconds / dt)));
  const std::vector<bool> every(static_cast<size_t>(m), true);
  std::vector<int> turns, stills;
  for (int i = 0; i < m; ++i) {
    if (!has_turn[i] || d.turn[i] < options.turn_degrees) continue;
    if (local_extremum(d.turn, has_turn, i, w, [](double a, double b) { return a > b; })) turns.push_back(i);
    if (d.speed[i] < options.still_fraction * d.typical_speed &&
        local_extremum(d.speed, every, i, w, [](double a, double b) { return a < b; }))
      stills.push_back(i);
  }
  for (const int s : stills) d.candidates.push_back({first + s, ClipSegment::Cut::kStill, d.turn[s], false});
  for (const int t : turns) {
    const bool near_still =
        std::any_of(stills.begin(), stills.end(), [&](int s) { return std::abs(arc[s] - arc[t]) <= L; });
    if (!near_still) d.candidates.push_back({first + t, ClipSegment::Cut::kTurn, d.turn[t], false});
  }
  std::sort(d.candidates.begin(), d.candidates.end(), [](const CutCandidate& a, const CutCandidate& b) {
    if (a.turn_degrees != b.turn_degrees) return a.turn_degrees > b.turn_degrees;
    if (a.kind != b.kind) return a.kind == ClipSegment::Cut::kStill;
    return a.frame < b.frame;
  });
}

// Greedy, strongest first. A cut at c leaves [lo, c - 1] and [c, hi]: both must last min_seconds.
// The first segment is measured from the first analysed frame: a reference pose is not motion.
// Marks the candidates taken; returns the cuts, sorted file frames.
std::vector<int> choose_cuts(int first, int n, double dt, const SegmentationOptions& options, SegmentationDetails& d) {
  std::vector<int> cuts;  // sorted file frames
  for (CutCandidate& c : d.candidates) {
    if (static_cast<int>(cuts.size()) >= options.max_segments - 1) break;
    const auto next = std::lower_bound(cuts.begin(), cuts.end(), c.frame);
    if (next != cuts.end() && *next == c.frame) continue;
    const int lo = next == cuts.begin() ? first : *(next - 1);
    const int hi = next == cuts.end() ? n - 1 : *next - 1;
    if ((c.frame - 1 - lo) * dt < options.min_seconds || (hi - c.frame) * dt < options.min_seconds) continue;
    cuts.insert(next, c.frame);
    c.taken = true;
  }
  return cuts;
}

// The segments between the cuts, each with the kind of cut that starts it.
std::vector<ClipSegment> segments_between(const std::vector<int>& cuts, int n, const SegmentationDetails& d) {
  std::vector<ClipSegment> out;
  int start = 0;
  ClipSegment::Cut kind = ClipSegment::Cut::kStart;
  double turn = 0.0;
  for (const int c : cuts) {
    out.push_back({start, c - 1, kind, turn});
    const auto taken = std::find_if(d.candidates.begin(), d.candidates.end(),
                                    [&](const CutCandidate& k) { return k.taken && k.frame == c; });
    SYNOPSIS_CHECK(taken != d.candidates.end());
    start = c;
    kind = taken->kind;
    turn = taken->turn_degrees;
  }
  out.push_back({start, n - 1, kind, turn});
  SYNOPSIS_CHECK(out.front().first == 0 && out.back().last == n - 1);
  for (size_t k = 1; k < out.size(); ++k) SYNOPSIS_CHECK(out[k].first == out[k - 1].last + 1);
  return out;
}

}  // namespace

std::vector<ClipSegment> segment_clip(const Clip& clip, const SegmentationOptions& options,
                                      SegmentationDetails* details) {
  validate(clip, options);
  const Motion& motion = clip.motion;
  const double dt = motion.frame_time;
  const int n = motion.frame_count;

  SegmentationDetails local;
  SegmentationDetails& d = details ? *details : local;
  d = SegmentationDetails{};
  d.body_height = options.body_height > 0 ? options.body_height : rest_height(clip.skeleton);
  if (!(d.body_height > 0))
    throw InputError("segmentation: the skeleton's rest pose has no height to measure the path by; give a body height");

  const std::vector<ClipSegment> whole = {ClipSegment{0, n - 1, ClipSegment::Cut::kStart, 0.0}};
  std::optional<int> reference;
  if (!options.keep_reference_frame) reference = detect_reference_frame(clip.skeleton, motion);
  d.first_frame = reference ? *reference + 1 : 0;
  const int first = d.first_frame;
  const int m = n - first;  // analysed frames
  if (m < 3) return whole;
  const std::vector<Vector2d> path = smoothed_floor_path(motion, first, options);

  // Speed and arc length from the smoothed path: the raw one adds the gait's sway to both.
  d.speed.resize(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) {
    const int a = std::max(0, i - 1), b = std::min(m - 1, i + 1);
    d.speed[i] = (path[b] - path[a]).norm() / ((b - a) * dt);
  }
  std::vector<double> arc(static_cast<size_t>(m), 0.0);
  for (int i = 1; i < m; ++i) arc[i] = arc[i - 1] + (path[i] - path[i - 1]).norm();

  d.typical_speed = quantile(d.speed, kTypicalSpeedPercentile);
  d.path_extent = extent(path, std::max(1, static_cast<int>(std::lround(kExtentSampleSeconds / dt))));
  d.travel_window = std::max(d.typical_speed * options.turn_window_seconds, options.min_window_heights * d.body_height);
  d.travels = d.typical_speed > 0 && d.path_extent >= options.min_travel_heights * d.body_height;
  d.turn.assign(static_cast<size_t>(m), -1.0);
  if (!d.travels) return whole;
  const std::vector<bool> has_turn = measure_turns(path, arc, options, d);
  if (options.max_segments == 1) return whole;
  find_candidates(arc, has_turn, dt, first, options, d);
  return segments_between(choose_cuts(first, n, dt, options, d), n, d);
}

Clip sub_clip(const Clip& clip, int first, int last) {
  const Motion& m = clip.motion;
  if (first < 0 || last >= m.frame_count || first > last)
    throw InputError("sub clip: frames [" + std::to_string(first) + ", " + std::to_string(last) +
                     "] are not inside the clip's " + std::to_string(m.frame_count) + " frames");
  Clip out;
  out.path = clip.path;
  out.format = clip.format;
  out.skeleton_path = clip.skeleton_path;
  out.skeleton = clip.skeleton;
  out.motion = Motion(last - first + 1, m.joint_count, m.frame_time);
  const auto begin = static_cast<std::ptrdiff_t>(first) * m.joint_count;
  const auto end = static_cast<std::ptrdiff_t>(last + 1) * m.joint_count;
  std::copy(m.translations.begin() + begin, m.translations.begin() + end, out.motion.translations.begin());
  std::copy(m.rotations.begin() + begin, m.rotations.begin() + end, out.motion.rotations.begin());
  return out;
}

}  // namespace synopsis
