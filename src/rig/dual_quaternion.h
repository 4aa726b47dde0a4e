// dual_quaternion.h — rigid transforms as unit dual quaternions, the algebra of dual-quaternion skinning.
//
// A rigid transform x -> R x + t is the pair (real, dual) with real = the unit quaternion of R and
// dual = (0, t) * real / 2. Blending is a weighted sum of the eight coefficients followed by
// normalised(): dividing by the real part's norm makes the sum a rigid transform again (Kavan,
// Collins, Zara, O'Sullivan 2008), so blended vertices are rotated and moved, never scaled.
//
// q and -q are the same rotation but sum to nothing: before summing, a caller flips every term
// whose real part points away from a reference term's (aligned_with), so all terms lie in one
// hemisphere and the blend takes the short way round.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace synopsis {

struct DualQuaternion {
  Eigen::Vector4d real = Eigen::Vector4d(0, 0, 0, 1);  // (x, y, z, w), as Eigen::Quaterniond::coeffs()
  Eigen::Vector4d dual = Eigen::Vector4d::Zero();

  static DualQuaternion rigid(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation) {
    const Eigen::Quaterniond q = rotation.normalized();
    const Eigen::Quaterniond d = Eigen::Quaterniond(0, translation.x(), translation.y(), translation.z()) * q;
    return {q.coeffs(), 0.5 * d.coeffs()};
  }

  // The zero sum, to accumulate into.
  static DualQuaternion zero() { return {Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()}; }

  void add(double weight, const DualQuaternion& other) {
    real += weight * other.real;
    dual += weight * other.dual;
  }

  // -1 if this term must be flipped to lie in the hemisphere of `reference`, else +1.
  double aligned_with(const DualQuaternion& reference) const { return real.dot(reference.real) < 0 ? -1.0 : 1.0; }

  // The rigid transform a blend stands for. The real part must not be zero (a blend of aligned
  // unit terms with positive weights never is).
  DualQuaternion normalised() const {
    const double n = real.norm();
    return {real / n, dual / n};
  }

  // For a unit dual quaternion: R x + t, with t = 2 vec(dual * conj(real)).
  Eigen::Vector3d transform_point(const Eigen::Vector3d& x) const { return rotate(x) + translation(); }
  Eigen::Vector3d rotate(const Eigen::Vector3d& x) const {
    const Eigen::Vector3d v = real.head<3>();
    const double w = real.w();
    return x + 2.0 * v.cross(v.cross(x) + w * x);
  }
  Eigen::Vector3d translation() const {
    const Eigen::Vector3d v = real.head<3>(), ve = dual.head<3>();
    return 2.0 * (real.w() * ve - dual.w() * v + v.cross(ve));
  }
};

}  // namespace synopsis
