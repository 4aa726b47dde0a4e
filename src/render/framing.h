// framing.h — automatic camera placement for a synopsis picture (paper section 6: "place the
// camera in perpendicular direction to [the principal motion] axis" so the instances spread as
// wide as possible).
//
// The rule, given the points to frame (e.g. every vertex of the posed meshes, or the corners of
// their bounding boxes), the root trajectory (world positions in time order: the whole clip or
// the selected frames) and the up axis:
//   1. Motion axis: the principal axis (PCA, largest eigenvalue) of the trajectory projected on
//      the floor plane (perpendicular to up). If the projected trajectory spans less than
//      min_travel x the points' extent along up along that axis (the clip barely travels: a
//      jump in place, a dance), `facing` projected on the floor is used instead, as if the
//      figure had walked the way it faces; pass a direction turned 90 degrees about up to see
//      such a clip from the front.
//   2. Left to right: the axis points the way the trajectory goes in time (the sign of the
//      least-squares slope of position along the axis against time), so the start is on the
//      left and the end on the right of the picture; the image's right() is the axis (at
//      azimuth 0).
//   3. View: horizontal and perpendicular to the axis, turned about up by `azimuth` degrees
//      (positive: the camera moves round towards the way the motion goes, so it sees the poses
//      a little from ahead; the image's right() is the axis turned the same way), and tilted down
//      by `elevation` degrees.
//   4. Fit: every point lands inside the image with a free border of margin x image height on
//      every side (the same number of pixels horizontally and vertically); the tighter of the
//      two directions touches that border, the other is centred.
//        orthographic: exact — the extreme points lie on the border (up to float rounding).
//        perspective:  exact as well for the given orientation and field of view: the eye is
//                      the nearest point from which all points are inside the border-shrunk
//                      frustum (four half-space constraints per point, solved in closed form);
//                      the looser direction is centred in angle.
//      The orthographic eye is put in front of every point (a view height in front of the
//      nearest), since nothing behind its image plane is seen.
//
// Errors (InputError): no points or no trajectory, a non-finite value, margin outside
// [0, min(1, aspect) / 2), elevation or azimuth outside (-90, 90), aspect <= 0, a field of view outside
// (0, 180), an up axis of zero length, a facing direction needed but parallel to up or zero, or
// points that span no area in the view (all in one place).
//
// Cost: O(points + trajectory), two passes over the points.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "motion/motion.h"
#include "render/camera.h"

namespace synopsis {

struct FramingRequest {
  std::vector<Eigen::Vector3f> points;      // must all be in the picture
  std::vector<Eigen::Vector3f> trajectory;  // root positions, in time order
  Eigen::Vector3f up{0.0f, 1.0f, 0.0f};
  Eigen::Vector3f facing{0.0f, 0.0f, 1.0f};  // the motion axis when the clip barely travels
  float min_travel = 0.25f;                  // fraction of the points' extent along up
  float elevation = 12.0f;                   // degrees the view looks down
  float azimuth = 0.0f;                      // degrees the view turns about up, |azimuth| < 90
  float margin = 0.05f;                      // free border, fraction of the image height
  float aspect = 16.0f / 9.0f;               // image width / height
  Camera::Projection projection = Camera::Projection::kPerspective;
  float vertical_fov = 30.0f;  // degrees, perspective only
};

struct Framing {
  Camera camera;
  Eigen::Vector3f motion_axis;  // unit, horizontal: the motion axis (camera.right() at azimuth 0)
  float travel = 0.0f;          // extent of the trajectory along the principal floor axis
  bool used_facing = false;     // the clip barely travelled: the axis is `facing`
};

Framing frame_motion(const FramingRequest& request);

// The root's path over frames [first, last] of `motion`, and the root's mean facing on the floor
// (its +z turned, summed over the span, y dropped, normalised; +z if it cancels): the trajectory
// and facing a picture of that span is framed by (strobe.h) and a pose sheet drawn by.
struct RootSpan {
  std::vector<Eigen::Vector3f> path;
  Eigen::Vector3d facing = Eigen::Vector3d::UnitZ();
};
RootSpan root_span(const Motion& motion, int first, int last);

// Steps 1 and 2 alone, for pictures that are not rendered (pose sheets): the motion axis of a
// root trajectory, given `min_travel_length`, the travel below which `facing` is used (frame_motion
// passes min_travel x the points' extent along up). up must be unit. InputError when facing is
// needed but zero or parallel to up.
struct MotionAxis {
  Eigen::Vector3d axis;  // unit, perpendicular to up: the picture's right()
  double travel = 0.0;   // extent of the trajectory along the principal floor axis
  bool used_facing = false;
};
MotionAxis motion_axis(std::span<const Eigen::Vector3f> trajectory, const Eigen::Vector3d& up,
                       const Eigen::Vector3d& facing, double min_travel_length);

}  // namespace synopsis
