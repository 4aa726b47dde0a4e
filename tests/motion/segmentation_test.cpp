#include "motion/segmentation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <vector>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

using Eigen::Vector2d;

constexpr double kFps = 60.0;
constexpr double kHeight = 1.7;  // metres: the synthetic skeleton's rest height
constexpr double kPi = 3.14159265358979323846;

// A one-joint skeleton whose root walks the floor path `at(t)` (metres, x and z), sampled at kFps
// for `seconds`; an end site 1.7 m above the root gives it a body height.
Clip path_clip(const std::function<Vector2d(double)>& at, double seconds) {
  Clip clip;
  clip.path = "synthetic.bvh";
  clip.skeleton.names = {"Hips"};
  clip.skeleton.parents = {-1};
  clip.skeleton.offsets = {Eigen::Vector3d::Zero()};
  clip.skeleton.end_sites = {EndSite{0, Eigen::Vector3d(0, kHeight, 0)}};
  const int frames = static_cast<int>(std::lround(seconds * kFps)) + 1;
  clip.motion = Motion(frames, 1, 1.0 / kFps);
  for (int f = 0; f < frames; ++f) {
    const Vector2d p = at(f / kFps);
    clip.motion.translation(f, 0) = Eigen::Vector3d(p.x(), 1.0, p.y());
  }
  return clip;
}

// The hips sway sideways once a stride (1 s) by a few centimetres: added across the direction d.
Vector2d sway(double t, const Vector2d& d) { return 0.04 * std::sin(2 * kPi * t) * Vector2d(-d.y(), d.x()); }

// 6 s along +x at 1.4 m/s, then 6 s along +z: the corner at t = 6 s.
Clip l_shape() {
  return path_clip(
      [](double t) {
        if (t <= 6.0) return Vector2d(Vector2d(1.4 * t, 0) + sway(t, Vector2d::UnitX()));
        return Vector2d(Vector2d(8.4, 1.4 * (t - 6.0)) + sway(t, Vector2d::UnitY()));
      },
      12.0);
}

// Forward along +x at `speed`, slowing to a stand at 6 s, standing until 7 s, then the same
// backwards: v(t) piecewise linear, x its integral (6.6 m out and back at 1.2 m/s).
Clip forward_stop_backward(double speed = 1.2) {
  const auto v = [speed](double t) {
    if (t < 5) return speed;
    if (t < 6) return speed * (6 - t);
    if (t < 7) return 0.0;
    if (t < 8) return -speed * (t - 7);
    return -speed;
  };
  const int n = static_cast<int>(13 * kFps) + 1;
  std::vector<double> x(static_cast<size_t>(n), 0.0);
  for (int f = 1; f < n; ++f) x[f] = x[f - 1] + v((f - 0.5) / kFps) / kFps;
  return path_clip([x](double t) { return Vector2d(x[static_cast<size_t>(std::lround(t * kFps))], 0.0); }, 13.0);
}

// Legs of 1.5 s at 1.4 m/s heading alternately +45 and -45 degrees from +x: a 90-degree turn at
// every multiple of 1.5 s.
Clip zigzag(int legs) {
  return path_clip(
      [](double t) {
        const double leg = 1.5 * 1.4;
        const int k = std::min(static_cast<int>(t / 1.5), 1000);
        const Vector2d a(std::sqrt(0.5), std::sqrt(0.5)), b(std::sqrt(0.5), -std::sqrt(0.5));
        Vector2d p = Vector2d::Zero();
        for (int i = 0; i < k; ++i) p += leg * (i % 2 == 0 ? a : b);
        return Vector2d(p + 1.4 * (t - 1.5 * k) * (k % 2 == 0 ? a : b));
      },
      1.5 * legs);
}

double seconds(const Clip& clip, int frame) { return frame * clip.motion.frame_time; }

// Consecutive, covering every frame once, each at least min_seconds unless the clip is shorter,
// the first one kStart and every later one a cut of at least turn_degrees.
void expect_valid(const Clip& clip, const std::vector<ClipSegment>& segments, const SegmentationOptions& o,
                  const std::string& name) {
  ASSERT_FALSE(segments.empty()) << name;
  EXPECT_EQ(segments.front().first, 0) << name;
  EXPECT_EQ(segments.back().last, clip.motion.frame_count - 1) << name;
  EXPECT_LE(static_cast<int>(segments.size()), o.max_segments) << name;
  EXPECT_EQ(segments.front().starts_at, ClipSegment::Cut::kStart) << name;
  for (size_t k = 0; k < segments.size(); ++k) {
    const ClipSegment& s = segments[k];
    EXPECT_LE(s.first, s.last) << name << " segment " << k;
    if (k > 0) {
      EXPECT_EQ(s.first, segments[k - 1].last + 1) << name << " segment " << k;
      EXPECT_NE(s.starts_at, ClipSegment::Cut::kStart) << name << " segment " << k;
      EXPECT_GE(s.turn_degrees, o.turn_degrees) << name << " segment " << k;
    }
    if (segments.size() > 1) {
      EXPECT_GE((s.last - s.first) * clip.motion.frame_time, o.min_seconds) << name << " segment " << k;
    }
  }
}

TEST(Segmentation, AnLShapedPathIsCutAtTheCorner) {
  const Clip clip = l_shape();
  SegmentationDetails d;
  const std::vector<ClipSegment> s = segment_clip(clip, {}, &d);
  expect_valid(clip, s, {}, "L");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].starts_at, ClipSegment::Cut::kTurn);
  EXPECT_NEAR(seconds(clip, s[1].first), 6.0, 0.1);
  // 90 degrees, less the few the smoothing takes off by rounding the corner (the cut frame lies
  // on the rounded path, a few centimetres inside the corner).
  EXPECT_GT(s[1].turn_degrees, 80.0);
  EXPECT_LE(s[1].turn_degrees, 90.5);
  EXPECT_TRUE(d.travels);
  EXPECT_NEAR(d.body_height, kHeight, 1e-12);
  EXPECT_NEAR(d.typical_speed, 1.4, 0.1);
  EXPECT_NEAR(d.travel_window, kHeight, 1e-9);  // 1.4 m/s x 0.75 s is less than a body height
  EXPECT_NEAR(d.path_extent, 8.4 * std::sqrt(2.0), 0.1);

  SegmentationOptions raw;  // without smoothing the corner is still found
  raw.smoothing_seconds = 0;
  const std::vector<ClipSegment> r = segment_clip(clip, raw);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(seconds(clip, r[1].first), 6.0, 0.1);
}

TEST(Segmentation, AStraightPathIsOneSegment) {
  const Clip clip =
      path_clip([](double t) { return Vector2d(Vector2d(1.4 * t, 0) + sway(t, Vector2d::UnitX())); }, 15.0);
  SegmentationDetails d;
  const std::vector<ClipSegment> s = segment_clip(clip, {}, &d);
  ASSERT_EQ(s.size(), 1u);
  expect_valid(clip, s, {}, "straight");
  EXPECT_TRUE(d.travels);
  EXPECT_TRUE(d.candidates.empty());
  for (const double turn : d.turn) EXPECT_LT(turn, 10.0);
}

TEST(Segmentation, ForwardStopBackwardIsCutAtTheStop) {
  const Clip clip = forward_stop_backward();
  SegmentationDetails d;
  const std::vector<ClipSegment> s = segment_clip(clip, {}, &d);
  expect_valid(clip, s, {}, "forward-back");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].starts_at, ClipSegment::Cut::kStill);
  EXPECT_GE(seconds(clip, s[1].first), 6.0);  // the stand is [6, 7] s
  EXPECT_LE(seconds(clip, s[1].first), 7.0);
  EXPECT_GT(s[1].turn_degrees, 170.0);
  // The turn seen by the travel windows is the same reversal: no second cut beside the stop.
  for (const CutCandidate& c : d.candidates) EXPECT_EQ(c.kind, ClipSegment::Cut::kStill);
}

TEST(Segmentation, APathThatStaysInPlaceIsOneSegment) {
  // Small circles of 15 cm and back and forth swaying, 20 s: it turns all the time, going nowhere.
  const Clip clip = path_clip(
      [](double t) { return Vector2d(0.15 * std::cos(kPi * t) + 0.1 * std::sin(3 * t), 0.15 * std::sin(kPi * t)); },
      20.0);
  SegmentationDetails d;
  const std::vector<ClipSegment> s = segment_clip(clip, {}, &d);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_FALSE(d.travels);
  EXPECT_LT(d.path_extent, 0.6);
  // A step forward, a stand and a step back (55 cm) is the reversal of ForwardStopBackward, in
  // place: one segment.
  const Clip step = forward_stop_backward(0.1);
  EXPECT_EQ(segment_clip(step, {}, &d).size(), 1u);
  EXPECT_FALSE(d.travels);
  EXPECT_NEAR(d.path_extent, 0.55, 0.01);
}

TEST(Segmentation, OneSegmentAtMostMeansNoCut) {
  SegmentationOptions o;
  o.max_segments = 1;
  for (const Clip& clip : {l_shape(), forward_stop_backward(), zigzag(8)}) {
    const std::vector<ClipSegment> s = segment_clip(clip, o);
    ASSERT_EQ(s.size(), 1u);
    expect_valid(clip, s, o, "max 1");
  }
}

TEST(Segmentation, MinSecondsIsRespectedAndMaxSegmentsCaps) {
  const Clip clip = zigzag(8);  // corners at 1.5, 3, ..., 10.5 s
  SegmentationOptions o;
  o.max_segments = 20;
  o.min_seconds = 1.0;  // every corner can be cut
  std::vector<ClipSegment> s = segment_clip(clip, o);
  expect_valid(clip, s, o, "zigzag 1 s");
  ASSERT_EQ(s.size(), 8u);
  for (size_t k = 1; k < s.size(); ++k) {
    EXPECT_NEAR(seconds(clip, s[k].first), 1.5 * static_cast<double>(k), 0.1) << k;
    EXPECT_NEAR(s[k].turn_degrees, 90.0, 5.0) << k;
  }

  o.min_seconds = 2.0;  // corners 1.5 s apart: never two neighbours
  s = segment_clip(clip, o);
  expect_valid(clip, s, o, "zigzag 2 s");
  EXPECT_GE(s.size(), 3u);
  EXPECT_LE(s.size(), 4u);  // 12 s in segments of at least 2 s, cut only at multiples of 1.5 s
  for (size_t k = 1; k < s.size(); ++k) {
    const double t = seconds(clip, s[k].first);
    EXPECT_NEAR(t, 1.5 * std::round(t / 1.5), 0.1) << k;
  }

  o.max_segments = 3;
  s = segment_clip(clip, o);
  expect_valid(clip, s, o, "zigzag max 3");
  EXPECT_EQ(s.size(), 3u);

  // A corner nearer the start than min_seconds is not cut; nor is any clip shorter than
  // 2 min_seconds.
  o = {};
  o.min_seconds = 6.5;
  EXPECT_EQ(segment_clip(l_shape(), o).size(), 1u);
}

TEST(Segmentation, RealClipsThatGoStraightOrStayInPlaceAreOnePanel) {
  for (const char* name :
       {"cmu_02_01_walk.bvh", "cmu_49_03_jump_up_down_hop_one_foot.bvh", "cmu_55_01_dance_whirl.bvh",
        "cmu_93_06_lindy_hop_dance.bvh", "cmu_49_08_cartwheels.bvh", "cmu_131_04_start_hop_stop.bvh"}) {
    const Clip clip = load_clip(testing::test_mocap(name));
    SegmentationDetails d;
    const std::vector<ClipSegment> s = segment_clip(clip, {}, &d);
    EXPECT_EQ(s.size(), 1u) << name;
    expect_valid(clip, s, {}, name);
    EXPECT_EQ(d.first_frame, 1) << name;  // cgspeed's T-pose in frame 0
  }
  SegmentationDetails walk, jumps;
  segment_clip(load_clip(testing::test_mocap("cmu_02_01_walk.bvh")), {}, &walk);
  segment_clip(load_clip(testing::test_mocap("cmu_49_03_jump_up_down_hop_one_foot.bvh")), {}, &jumps);
  EXPECT_TRUE(walk.travels);  // travels, but straight: no turn anywhere near 60 degrees
  for (const double turn : walk.turn) EXPECT_LT(turn, 20.0);
  EXPECT_FALSE(jumps.travels);  // 0.35 body heights across
  EXPECT_LT(jumps.path_extent, 0.5 * jumps.body_height);
}

TEST(Segmentation, TheWindingWalkIsCutWhereItChangesDirection) {
  // CMU 09_12: forward along +z bending into a U-turn (3.5-5.3 s, the heading crosses 90 degrees
  // at 4.3 s), back along -z, a sharp turn at 7.2-8.0 s (the speed halves), forward again,
  // slowing to a stand at 11.2 s, then walking backwards along -z to the end.
  const Clip clip = load_clip(testing::test_mocap("cmu_09_12_navigate_walk_forward_backward_sideways.bvh"));
  SegmentationDetails d;
  const std::vector<ClipSegment> s = segment_clip(clip, {}, &d);
  expect_valid(clip, s, {}, "09_12");
  EXPECT_EQ(d.first_frame, 1);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[1].starts_at, ClipSegment::Cut::kTurn);
  EXPECT_GE(seconds(clip, s[1].first), 4.0);
  EXPECT_LE(seconds(clip, s[1].first), 4.6);
  EXPECT_EQ(s[2].starts_at, ClipSegment::Cut::kTurn);
  EXPECT_GE(seconds(clip, s[2].first), 7.4);
  EXPECT_LE(seconds(clip, s[2].first), 8.0);
  EXPECT_EQ(s[3].starts_at, ClipSegment::Cut::kStill);
  EXPECT_GE(seconds(clip, s[3].first), 11.0);
  EXPECT_LE(seconds(clip, s[3].first), 11.4);
  EXPECT_GT(s[3].turn_degrees, 150.0);  // a reversal

  // Fewer panels keep the strongest changes: the stop first, then the sharp turn.
  SegmentationOptions o;
  o.max_segments = 2;
  const std::vector<ClipSegment> two = segment_clip(clip, o);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].first, s[3].first);
  o.max_segments = 3;
  const std::vector<ClipSegment> three = segment_clip(clip, o);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_EQ(three[1].first, s[2].first);
  EXPECT_EQ(three[2].first, s[3].first);

  // Same clip and options, same segments.
  const std::vector<ClipSegment> again = segment_clip(clip);
  ASSERT_EQ(again.size(), s.size());
  for (size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(again[k].first, s[k].first);
    EXPECT_EQ(again[k].last, s[k].last);
    EXPECT_EQ(again[k].turn_degrees, s[k].turn_degrees);
  }
}

TEST(Segmentation, ForwardJumpsThereAndBackAreCutAtTheReversals) {
  // CMU 01_01: jumps along +z until 7.5 s, shuffles on the spot until 10.3 s, jumps back along -z
  // until 17.5 s, stands at 18 s and jumps along +z again.
  const Clip clip = load_clip(testing::test_mocap("cmu_01_01_playground_forward_jumps.bvh"));
  const std::vector<ClipSegment> s = segment_clip(clip);
  expect_valid(clip, s, {}, "01_01");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_GE(seconds(clip, s[1].first), 7.5);
  EXPECT_LE(seconds(clip, s[1].first), 10.5);
  EXPECT_GE(seconds(clip, s[2].first), 16.0);
  EXPECT_LE(seconds(clip, s[2].first), 18.5);
}

TEST(Segmentation, SegmentsCoverEveryFrameOnceOnEveryClip) {
  std::vector<Clip> clips = {l_shape(), forward_stop_backward(), zigzag(8), zigzag(2)};
  for (const char* name :
       {"cmu_01_03_playground_climb_hang_swing.bvh", "cmu_09_12_navigate_walk_forward_backward_sideways.bvh"})
    clips.push_back(load_clip(testing::test_mocap(name)));
  for (const int max_segments : {1, 2, 4, 10})
    for (const double min_seconds : {0.5, 2.0, 5.0})
      for (const Clip& clip : clips) {
        SegmentationOptions o;
        o.max_segments = max_segments;
        o.min_seconds = min_seconds;
        o.min_travel_heights = 0;  // let the dances and climbs be cut too
        const std::vector<ClipSegment> s = segment_clip(clip, o);
        expect_valid(clip, s, o,
                     clip.path + " max " + std::to_string(max_segments) + " min " + std::to_string(min_seconds));
        if (clip.motion.duration() < 2 * min_seconds) {
          EXPECT_EQ(s.size(), 1u) << clip.path;
        }
      }
}

TEST(SegmentationSubClip, RoundTripsTheFrames) {
  const Clip clip = load_clip(testing::test_mocap("cmu_09_12_navigate_walk_forward_backward_sideways.bvh"));
  const std::vector<ClipSegment> segments = segment_clip(clip);
  ASSERT_GT(segments.size(), 1u);
  int frames = 0;
  for (const ClipSegment& s : segments) {
    const Clip part = sub_clip(clip, s.first, s.last);
    ASSERT_EQ(part.motion.frame_count, s.last - s.first + 1);
    EXPECT_EQ(part.motion.joint_count, clip.motion.joint_count);
    EXPECT_EQ(part.motion.frame_time, clip.motion.frame_time);
    EXPECT_EQ(part.skeleton.names, clip.skeleton.names);
    EXPECT_EQ(part.path, clip.path);
    for (const auto& [mine, theirs] : {std::pair{0, s.first}, std::pair{part.motion.frame_count - 1, s.last}})
      for (int j = 0; j < clip.motion.joint_count; ++j) {
        EXPECT_EQ(part.motion.translation(mine, j), clip.motion.translation(theirs, j)) << j;
        EXPECT_EQ(part.motion.rotation(mine, j).coeffs(), clip.motion.rotation(theirs, j).coeffs()) << j;
      }
    frames += part.motion.frame_count;
  }
  EXPECT_EQ(frames, clip.motion.frame_count);

  const Clip whole = sub_clip(clip, 0, clip.motion.frame_count - 1);
  EXPECT_EQ(whole.motion.translations, clip.motion.translations);
  const Clip one = sub_clip(clip, 7, 7);
  EXPECT_EQ(one.motion.frame_count, 1);
  EXPECT_EQ(one.motion.translation(0, 3), clip.motion.translation(7, 3));

  EXPECT_THROW(sub_clip(clip, -1, 5), InputError);
  EXPECT_THROW(sub_clip(clip, 5, 4), InputError);
  EXPECT_THROW(sub_clip(clip, 0, clip.motion.frame_count), InputError);
}

TEST(SegmentationErrors, BadOptionsAndClipsAreInputErrors) {
  const Clip clip = l_shape();
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto fails = [&](const std::function<void(SegmentationOptions&)>& change) {
    SegmentationOptions o;
    change(o);
    EXPECT_THROW(segment_clip(clip, o), InputError);
  };
  fails([](SegmentationOptions& o) { o.max_segments = 0; });
  fails([](SegmentationOptions& o) { o.max_segments = -3; });
  for (const double bad : {0.0, -1.0, nan, inf}) {
    fails([&](SegmentationOptions& o) { o.min_seconds = bad; });
    fails([&](SegmentationOptions& o) { o.turn_window_seconds = bad; });
    fails([&](SegmentationOptions& o) { o.turn_degrees = bad; });
    fails([&](SegmentationOptions& o) { o.still_fraction = bad; });
    fails([&](SegmentationOptions& o) { o.chord_fraction = bad; });
  }
  for (const double bad : {-0.1, nan, inf}) {
    fails([&](SegmentationOptions& o) { o.smoothing_seconds = bad; });
    fails([&](SegmentationOptions& o) { o.min_window_heights = bad; });
    fails([&](SegmentationOptions& o) { o.min_travel_heights = bad; });
    fails([&](SegmentationOptions& o) { o.body_height = bad; });
  }
  fails([](SegmentationOptions& o) { o.turn_degrees = 181; });
  fails([](SegmentationOptions& o) { o.still_fraction = 1; });
  fails([](SegmentationOptions& o) { o.chord_fraction = 1.5; });

  // A skeleton with no height needs the body height given.
  Clip flat = clip;
  flat.skeleton.end_sites.clear();
  EXPECT_THROW(segment_clip(flat), InputError);
  SegmentationOptions o;
  o.body_height = kHeight;
  EXPECT_EQ(segment_clip(flat, o).size(), 2u);

  Clip empty = clip;
  empty.motion = Motion(0, 1, 1.0 / kFps);
  EXPECT_THROW(segment_clip(empty), InputError);
  Clip no_time = clip;
  no_time.motion.frame_time = 0;
  EXPECT_THROW(segment_clip(no_time), InputError);
}

TEST(SegmentationErrors, TinyClipsAreOneSegment) {
  for (const double seconds_long : {0.0, 1.0 / kFps, 0.5}) {
    const Clip clip = path_clip([](double t) { return Vector2d(10 * t, 0); }, seconds_long);
    const std::vector<ClipSegment> s = segment_clip(clip);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].first, 0);
    EXPECT_EQ(s[0].last, clip.motion.frame_count - 1);
  }
}

}  // namespace
}  // namespace synopsis
