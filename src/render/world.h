// world.h — what the renderer draws: posed meshes with a per-instance style, a floor, two
// directional lights, an ambient sky and a background colour. Plain structs; renderer.h says
// how each field shows in the picture.
//
// Units and axes: world units are the meshes' (the clip's length units); up is +Y and the
// floor is the plane y = floor.height. Directions need not be unit length.
//
// Instances (at most 64: the per-pixel instance mask has one bit each, bit i = instances[i]):
//   mesh          borrowed, must outlive the render; a closed mesh (a body) is what the
//                 transparency rule below assumes.
//   opacity       1 = opaque; in (0, 1) = a ghost: the body shows with that opacity, whatever
//                 number of its own surfaces a ray crosses (see renderer.h).
//   desaturation  0 = the shaded colour, 1 = its grey (Rec. 709 luminance); ghosts in the
//                 paper's Figure 13 are low-contrast, i.e. desaturated and transparent.
//   id, rank      the caller's labels, reported per pixel in the Frame (e.g. the clip frame
//                 and the key-pose rank); not used for shading.
//
// Lights: `direction` points from the scene towards the light. `colour` is the light's
// strength: a white (base_colour 1) matte surface facing it, unshadowed, shows this colour.
// angular_radius (degrees, [0, 45]) is the light's apparent size: 0 gives hard shadows, the sun
// is 0.27, a few degrees give the soft shadows of an overcast studio. A light with shadows off
// lights everything it faces.
//
// Ambient: radiance from the sky (directions above the horizon) and from the ground (below:
// light bounced off the floor), occluded by anything within occlusion_distance of a surface
// (ambient occlusion); 0 = automatic, a quarter of the tallest instance's height (1 when every
// instance is flat).
//
// background: what writers put behind the image (Frame::rgba never contains it; flatten()
// in frame.h composites it). Floor.shadow_catcher makes the floor itself invisible except
// for the shadows and occlusion it receives, for figures on a plain background.
//
// Errors (InputError from validate(), which render() calls): more than 64 instances, a null
// mesh, a mesh with no triangles, an index out of range or a normal count different from its
// vertex count, a non-finite vertex or normal, opacity outside (0, 1], desaturation outside
// [0, 1], a material out of its ranges (material.h), a floor colour outside [0, 1], a light or
// ambient colour negative or not finite, a zero light direction, an angular radius outside
// [0, 45], a negative occlusion distance.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "render/camera.h"
#include "render/material.h"
#include "rig/mesh.h"

namespace synopsis {

constexpr int kMaxInstances = 64;

struct Instance {
  const TriangleMesh* mesh = nullptr;
  Material material;
  float opacity = 1.0f;
  float desaturation = 0.0f;
  int id = 0;
  int rank = 1;
};

struct Floor {
  bool enabled = true;
  float height = 0.0f;
  Eigen::Vector3f colour{0.8f, 0.8f, 0.8f};  // diffuse reflectance, linear
  bool shadow_catcher = false;
};

struct DirectionalLight {
  Eigen::Vector3f direction{0.0f, 1.0f, 0.0f};
  Eigen::Vector3f colour{1.0f, 1.0f, 1.0f};
  float angular_radius = 0.0f;  // degrees
  bool shadows = true;
};

struct Ambient {
  Eigen::Vector3f sky{0.35f, 0.37f, 0.42f};
  Eigen::Vector3f ground{0.18f, 0.17f, 0.16f};
  float occlusion_distance = 0.0f;  // 0 = automatic
};

struct World {
  std::vector<Instance> instances;
  Floor floor;
  // Defaults: a warm soft key high on the left and in front (a viewer looking down -Z), a dim
  // cool fill from the right; place_studio_lights() aims them for a given camera instead.
  DirectionalLight key{{-0.45f, 1.0f, 0.6f}, {1.0f, 0.97f, 0.92f}, 4.0f, true};
  DirectionalLight fill{{0.7f, 0.3f, 0.8f}, {0.24f, 0.25f, 0.27f}, 10.0f, false};
  Ambient ambient;
  Eigen::Vector3f background{1.0f, 1.0f, 1.0f};  // linear
};

void validate(const World& world);

// Aims the key and the fill for a camera, the way a portrait studio would: the key high on the
// camera's left and in front of the subject, soft (4 degrees), with shadows; the fill low on
// the camera's right, soft (10 degrees), without. Only directions, sizes and shadow flags
// change; colours and the world's other fields are left as they are.
void place_studio_lights(World& world, const Camera& camera);

}  // namespace synopsis
