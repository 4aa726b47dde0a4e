// cues.h — marks drawn over the renders that say which way the action goes and how views relate.
//
// Section 6: "digital strobing is prone to temporal ambiguities. A man jumping backwards is likely
// to be perceived as jumping forward. Adding an arrow or various symbolic means can alleviate such
// ambiguities" — and a clip cut into several views "requires to render some auxiliary markers to
// assist its understanding and the spatial relation among the different views" (Figure 8).
//
// The path. The root's path over a span of frames, dropped onto the floor and averaged over
// 0.3 s so the sideways sway of each step does not draw as a wobble (floor_path). Drawn where the
// root went it would cut through the figures' feet; instead each point is moved across the floor
// towards the eye by `lead` (half the figures' depth extent and a bit: track_lead), so the path
// runs in front of them like a track, every turn and every reversal kept, each dot under its
// figure.
//   trajectory  the path as a line (path_marks), with a dot under each shown pose's root
//   arrow       an arrowhead at the path's end (alone: the path is a straight arrow from the
//               first shown pose to the last)
// Overview (overview_marks): the whole clip's path seen from above, fitted into a rect, each
// segment in its colour with its number at its start (stepped aside, up or down the page, where
// an earlier number already sits) and an arrowhead at the clip's end — the
// map that relates a segmented clip's views. The segments' panels carry the same numbers. The map
// is turned (a rotation about up, never a mirror) so that the path's principal axis is horizontal
// and the first segment heads right, as the first view's poses do: the map reads the way the
// views read, and a path that runs one way fills the panel's width.
//
// Every mark is clipped to its panel's rect. Line widths and marker sizes follow the panel's
// height, so a thumbnail and a poster look alike.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "render/camera.h"
#include "render/page.h"
#include "rig/mesh.h"

namespace synopsis {

struct CueOptions {
  bool trajectory = false;
  bool arrow = false;
};

// The colours that tell segments apart, sRGB; index modulo their number.
Eigen::Vector3f segment_colour(int segment);

// The root's path over file frames [first, last] on the floor plane y = floor_height, averaged.
std::vector<Eigen::Vector3f> floor_path(const Clip& clip, int first, int last, float floor_height);

// How far in front of the figures the path runs: half the widest extent of `meshes` along the
// camera's horizontal view direction, plus a twentieth of their height.
float track_lead(const Camera& camera, std::span<const TriangleMesh> meshes);

struct PathStyle {
  Eigen::Vector3f colour{0.25f, 0.25f, 0.28f};
  bool arrow = true;                  // arrowhead at the end
  bool line = true;                   // false: a straight arrow from the first dot to the last
  std::vector<Eigen::Vector3f> dots;  // world points (on the path) marked with a dot
  std::string start_label;            // a numbered marker at the start ("" = none)
  std::string end_label;              // and at the end
  Eigen::Vector3f end_colour{0.25f, 0.25f, 0.28f};
};

// `path` seen by `camera` in `rect` (the panel's place on the page), moved towards the camera
// by `lead` world units. Points behind the camera are dropped.
std::vector<PageMark> path_marks(const std::vector<Eigen::Vector3f>& path, float lead, const Camera& camera,
                                 const PageRect& rect, const PathStyle& style);

// The top-down map: `path` (the whole clip on the floor) cut at segment_starts (indices into
// path, ascending, the first 0), fitted into rect with a margin. The map spans at least
// `min_span` world units, so a clip that stays in place draws as the small scribble it is.
std::vector<PageMark> overview_marks(const std::vector<Eigen::Vector3f>& path,
                                     const std::vector<size_t>& segment_starts, const PageRect& rect, float min_span);

}  // namespace synopsis
