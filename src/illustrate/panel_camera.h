// panel_camera.h — the cameras of a picture made of panels (strip, rows, panels, the segments'
// views): one pose a panel, seen the same way in every panel, so a reader compares poses, not
// camera moves.
//
// The rule, for poses posed as `meshes` and panels of one aspect:
//   view    the strobe's automatic view of all the poses together (strobe_framing: perpendicular
//           to the principal axis of the root's path, the start on the left): one direction and
//           elevation for every panel.
//   track   each panel's camera is that camera slid along its right() axis to the pose's centre
//           (the middle of the pose's extent along right()), like a camera on a dolly track
//           beside the action. The floor stays at the same image height in every panel.
//   scale   all poses are framed together as if they stood at one place (each moved along
//           right() by minus its centre), so the widest and the tallest pose both fit and every
//           panel shows the figure at the same size: a crouch reads smaller than a stretch.
// Sliding the camera by the same vector the pose was moved by gives exactly the stacked view,
// for orthographic and perspective cameras alike. A perspective view centres the stack in angle,
// not each pose, so each camera is then slid on until its pose's image is centred across the
// panel (exact for orthographic, to first order for perspective; the scale does not change). A scene with a fixed
// camera (eye and target) keeps it in every panel: the user chose the view.
//
// Errors: InputError from framing.h (e.g. poses that span no area); SYNOPSIS_CHECK for meshes not
// one per pose.
#pragma once

#include <vector>

#include "motion/clip.h"
#include "pipeline/key_poses.h"
#include "render/camera.h"
#include "rig/mesh.h"
#include "scene/scene_file.h"

namespace synopsis {

// One camera per pose, for panels of width / height = aspect. `dots`: empty, or for a direction
// cue (cues.h) the point on the floor under each pose, which its panel then frames too, moved
// towards the eye as the cue is drawn.
std::vector<Camera> panel_cameras(const Clip& clip, const std::vector<KeyPose>& poses,
                                  const std::vector<TriangleMesh>& meshes, const CameraSpec& camera, float aspect,
                                  const std::vector<Eigen::Vector3f>& dots = {});

}  // namespace synopsis
