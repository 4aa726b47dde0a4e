// material.h — how one instance's surface looks: a plain struct, filled in by whoever parses
// material files, read by the renderer (renderer.h says what each field does to the picture).
//
// Ranges (render() rejects others with InputError naming the instance): base_colour components
// in [0, 1] (linear, not sRGB: 0.5 is middle grey's reflectance, which sRGB writes as 188);
// roughness in [0.02, 1]; rim >= 0; outline >= 0 pixels.
#pragma once

#include <Eigen/Core>
#include <string>

namespace synopsis {

struct Material {
  std::string name;                               // for messages and reports only
  Eigen::Vector3f base_colour{0.6f, 0.6f, 0.6f};  // diffuse reflectance, linear RGB
  float roughness = 0.6f;  // GGX roughness of a dielectric coat (reflectance 4% head-on): 1 = matte
  float rim = 0.25f;       // strength of the sky-coloured rim light on grazing surfaces; 0 = none
  float outline = 1.5f;    // ink width in output pixels when the outline pass is on; 0 = no ink
};

}  // namespace synopsis
