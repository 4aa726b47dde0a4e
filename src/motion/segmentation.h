// segmentation.h — cutting a long clip whose path winds into a few parts, each drawn as its own
// strobe panel (paper section 6, Figure 8: "when the action is long and too complex, more than one
// image is required ... a non-trivial trajectory ... requires applying a segmentation method and
// displaying the key poses from each segment separately"). It decides where to cut and nothing
// else: the caller selects key poses in each part (sub_clip) and draws the panels.
//
// What a cut is for. One strobe panel reads well while the character travels one way: the poses
// line up along the path. When the path turns back on itself, the poses after the turn land on top
// of those before it and the order of the action is lost; a walk that stops and comes back is the
// worst case. So the cuts go where the direction of travel changes a lot, and nowhere else: a
// clip that stays in place (jumps, dances) or goes straight is one panel whatever its length
// (the expanded layout, expanded_layout.h, is what spreads out poses that pile up on one spot).
//
// The path. The root joint's position on the floor: (x, z) of motion.translation(f, 0), the up
// axis being +Y as in every clip synopsis reads. A detected leading reference pose
// (reference_frame.h) is not motion and is left out of the analysis unless keep_reference_frame;
// it still belongs to the first segment. The path is smoothed with a degree-1 loess
// (motion/loess.h) whose window spans smoothing_seconds, which removes the sway of the gait (the
// hips swing sideways once a stride, forwards and back once a step) and keeps the route. The
// speed is the length of the central-difference velocity of the smoothed path; the arc length is
// the length of the smoothed path so far.
//
// Scales. Body height H: body_height, or when that is 0 the vertical extent of the skeleton's rest
// pose, end sites included (motion/kinematics.h rest_height). Typical travelling speed V: the 75th
// percentile of the speed over the analysed frames. A percentile and not the mean: the clip may
// stand for up to three quarters of its length (a stop, a wait before a jump) and a few fast
// frames (a jump's flight) must not set the pace either.
//
// One panel or more. A clip whose smoothed path fits in a floor area min_travel_heights body
// heights across (the largest distance between two points of the path, sampled every 0.1 s) is
// one segment: a picture of that width holds the whole action at a readable scale, and cutting
// would only split one place into several pictures of the same place. 2 body heights keeps the
// dances and jumps in place (at most 1.54 H on the development clips) in one panel.
//
// Travel direction. At each analysed frame f the heading before f is the direction of the chord
// from the point of the smoothed path one travel window back (L of arc length before f) to f, and
// the heading after f the chord from f to the point L ahead, where
//   L = max(V turn_window_seconds, min_window_heights H).
// Windows of travel, not of time: at a stop the chord reaches past the stop to where the
// character was really going, so a stop-and-turn-back measures as the 180-degree turn it is
// instead of as the direction of a shuffle. At least a body height of path: a change of direction
// within less than that is a weave or a sidestep of the gait, not a change of route, and poses
// that close overlap in any one panel anyway (CMU 131_04 weaves 69 degrees over 0.4 H of path
// before its hop; over 1 H the same walk turns 25 degrees at most). A chord shorter than
// chord_fraction L has no direction (the window's path winds or comes back: a dance step, a
// circle), nor has a window that runs past either end of the clip. The turn at f is the angle
// between the two chords, in [0, 180] degrees, where both have one.
//
// Candidates.
//   kTurn   a frame whose turn is at least turn_degrees and is a local maximum of the turn within
//           turn_window_seconds either side (strictly above the frames before, at least the frames
//           after, frames without a turn left out: the first frame of a plateau).
//   kStill  a frame whose speed is below still_fraction V and a local minimum of the speed within
//           turn_window_seconds either side (same tie rule), and whose turn is at least
//           turn_degrees: the character stopped and went on in another direction (walks forward,
//           stops, walks backward). A kTurn candidate less than L of path away from a kStill
//           one is dropped: it is the same change of direction, and the stop is the better place
//           for the cut (the quiet pose ends one panel and starts the next).
//
// Choosing cuts. Greedy, strongest first: the candidates sorted by turn (descending), kStill
// before kTurn at equal turn, then by frame; each is taken if every segment it leaves lasts at
// least min_seconds ((last - first) frame_time; the first segment measured from its first
// analysed frame), until max_segments - 1 cuts are taken. A cut at frame c ends one segment at
// c - 1 and starts the next at c. Same clip and options, same segments.
//
// Figures on the development clips (CMU, cgspeed BVH, defaults; times are file frame x frame time;
// H about 25 units, so L = H on all of them):
//   09_12 walk forward, backward, sideways  3.13 H across, V 20.2/s: cuts at 4.28 s (kTurn 116:
//         the U-turn), 7.72 s (kTurn 134: the sharp turn, speed halved) and 11.20 s (kStill 172:
//         stops, then walks backwards). Four panels, each one straight walk.
//   01_01 forward jumps                     2.60 H: cuts at 8.85 s and 18.07 s (kStill 180 both:
//         jumps out, turns on the spot, jumps back, turns, jumps out again). Three panels.
//   02_01 walk, 131_04 start-hop-stop, 49_08 cartwheels: 2.34, 2.51, 3.27 H across, but no turn
//         over 26 degrees anywhere (3.7, 25.1, 14.9). One panel each.
//   49_03 jumps in place 0.35 H, 93_06 and 55_01 dances 0.68 and 1.53 H, 01_03 climb 1.54 H (its
//         action is vertical): one panel each. Without the extent test 55_01 would be cut three
//         times (turns of 97-162 degrees, dance figures) and 01_03 three times.
//
// sub_clip. Frames [first, last] of a clip as a clip of their own: the same skeleton, the same
// frame time, paths and format kept; frame k of the result is frame first + k of the original.
//
// Errors (InputError): a clip without frames or joints, or a frame time not finite and > 0;
// max_segments < 1; min_seconds, turn_window_seconds not finite and > 0; smoothing_seconds,
// min_window_heights, min_travel_heights, body_height not finite and >= 0; turn_degrees not in
// (0, 180]; still_fraction, chord_fraction not in (0, 1); no body height to measure (body_height 0
// and a rest pose without vertical extent). sub_clip: first > last or a frame outside the clip.
//
// Cost: O(n (log n + w)) for n frames and w = turn_window_seconds of frames, plus O(k^2) for the
// extent over k = duration / 0.1 s samples and the reference-frame test (forward kinematics of
// 242 frames): 1.2 ms for 09_12 (1919 frames), 2.2 ms for 01_03 (4511 frames), one core.
#pragma once

#include <vector>

#include "motion/clip.h"

namespace synopsis {

struct SegmentationOptions {
  int max_segments = 4;               // 1 = never cut
  double min_seconds = 2.0;           // no segment shorter
  double turn_degrees = 60.0;         // a change of travel direction at least this large is a cut candidate
  double smoothing_seconds = 0.5;     // width of the path's loess window; 0 = the raw path
  double turn_window_seconds = 0.75;  // the travel window: L = typical speed x this, either side,
  double min_window_heights = 1.0;    // and at least this many body heights
  double chord_fraction = 0.5;        // a window's chord shorter than this x L has no direction
  double still_fraction = 0.25;       // below this x the typical speed the character is standing
  double min_travel_heights = 2.0;    // a path less than this many body heights across: one segment
  double body_height = 0.0;           // in the clip's length units; 0 = the rest pose's vertical extent
  bool keep_reference_frame = false;  // analyse a detected leading reference pose as motion
};

struct ClipSegment {
  enum class Cut { kStart, kTurn, kStill };
  int first = 0, last = 0;  // file frames, inclusive
  Cut starts_at = Cut::kStart;
  double turn_degrees = 0.0;  // the change of travel direction at its first frame; 0 for kStart
};

const char* cut_name(ClipSegment::Cut cut);  // "start" | "turn" | "still"

struct CutCandidate {
  int frame = 0;  // file frame: the cut would start a segment here
  ClipSegment::Cut kind = ClipSegment::Cut::kTurn;
  double turn_degrees = 0.0;
  bool taken = false;
};

// What the rule measured, for reports and tests. With fewer than 3 analysed frames nothing is
// measured beyond first_frame and body_height.
struct SegmentationDetails {
  int first_frame = 0;                   // first analysed file frame (1 when a reference pose was skipped)
  double body_height = 0.0;              // H
  double path_extent = 0.0;              // largest distance between two points of the smoothed path
  double typical_speed = 0.0;            // V, length units per second
  double travel_window = 0.0;            // L, length units
  bool travels = false;                  // path_extent >= min_travel_heights H (and V > 0)
  std::vector<double> speed;             // per analysed frame (file frame first_frame + i)
  std::vector<double> turn;              // per analysed frame, degrees; -1 where a heading is missing
  std::vector<CutCandidate> candidates;  // in the order they were considered
};

// Consecutive segments covering every frame of the clip exactly once, in order. `details`, when
// given, receives what was measured.
std::vector<ClipSegment> segment_clip(const Clip& clip, const SegmentationOptions& options = {},
                                      SegmentationDetails* details = nullptr);

// Frames [first, last] (file frames, inclusive) as a clip.
Clip sub_clip(const Clip& clip, int first, int last);

}  // namespace synopsis
