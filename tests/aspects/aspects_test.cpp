#include "aspects/aspects.h"

#include <cmath>
#include <gtest/gtest.h>

#include "util/error.h"

namespace synopsis {
namespace {

constexpr double kPi = 3.14159265358979323846;

// root -> a (1 up) -> b (1 up) -> end site (1 up). The root slides along +X at 1 unit/s and `a`
// turns about Z at `omega` rad/s, sampled at 120 fps for one second.
struct Rig {
  Skeleton skeleton;
  Motion motion;
};

Rig sliding_arm(double omega, int frames = 121) {
  Rig r;
  r.skeleton.names = {"root", "a", "b"};
  r.skeleton.parents = {-1, 0, 1};
  r.skeleton.offsets = {Eigen::Vector3d::Zero(), {0, 1, 0}, {0, 1, 0}};
  r.skeleton.end_sites = {{2, {0, 1, 0}}};
  r.motion = Motion(frames, 3, 1.0 / 120);
  for (int f = 0; f < frames; ++f) {
    const double t = f / 120.0;
    r.motion.translation(f, 0) = {t, 0, 0};
    r.motion.translation(f, 1) = {0, 1, 0};
    r.motion.translation(f, 2) = {0, 1, 0};
    r.motion.rotation(f, 1) = Eigen::Quaterniond(Eigen::AngleAxisd(omega * t, Eigen::Vector3d::UnitZ()));
  }
  return r;
}

AspectOptions exact() {
  AspectOptions o;
  o.smooth = false;
  return o;
}

TEST(Aspects, AnalysisFramesStepFromTheFileRateToTheAnalysisRate) {
  const Rig r = sliding_arm(1.0);
  const Aspects a = compute_aspects(r.skeleton, r.motion, exact());
  ASSERT_EQ(a.frame_count(), 31);
  for (int k = 0; k < 31; ++k) EXPECT_EQ(a.frames[k], 4 * k);
  EXPECT_DOUBLE_EQ(a.frame_time, 4.0 / 120);
  EXPECT_FALSE(a.skipped_reference_frame);

  AspectOptions every = exact();
  every.analysis_rate = 0;
  EXPECT_EQ(compute_aspects(r.skeleton, r.motion, every).frame_count(), 121);
}

TEST(Aspects, TheAnalysisFramesAreKnownWithoutComputingTheAspects) {
  const Rig r = sliding_arm(1.0);
  for (double rate : {30.0, 0.0, 45.0}) {
    AspectOptions o = exact();
    o.analysis_rate = rate;
    EXPECT_EQ(analysis_file_frames(r.skeleton, r.motion, o), compute_aspects(r.skeleton, r.motion, o).frames) << rate;
  }
}

TEST(Aspects, PositionsAndVelocitiesHaveKnownValues) {
  const double omega = kPi / 2;
  const Rig r = sliding_arm(omega);
  const Aspects a = compute_aspects(r.skeleton, r.motion, exact());
  const Aspect& pos = a[AspectKind::kPositions];
  const Aspect& vel = a[AspectKind::kVelocities];
  ASSERT_EQ(pos.blocks.size(), 3u);
  ASSERT_EQ(pos.features.cols(), 9);
  for (int k = 1; k < a.frame_count() - 1; ++k) {
    const double t = a.frames[k] / 120.0, angle = omega * t;
    // b sits 1 above root, then 1 along a's rotated up axis.
    const Eigen::Vector3d b(t - std::sin(angle), 1 + std::cos(angle), 0);
    EXPECT_LT((pos.features.row(k).segment<3>(6).transpose() - b).norm(), 1e-12);
    EXPECT_LT((vel.features.row(k).segment<3>(0).transpose() - Eigen::Vector3d(1, 0, 0)).norm(), 1e-9);
    // b's velocity: central difference of the circular motion, (sin(w dt)/dt) times the tangent.
    const double dt = 1.0 / 120, gain = std::sin(omega * dt) / (omega * dt);
    const Eigen::Vector3d vb(1 - gain * omega * std::cos(angle), -gain * omega * std::sin(angle), 0);
    EXPECT_LT((vel.features.row(k).segment<3>(6).transpose() - vb).norm(), 1e-9);
  }
}

TEST(Aspects, AnglesHoldHingeQuaternionsAndTheRootTilt) {
  const Rig r = sliding_arm(1.0);
  const Aspects a = compute_aspects(r.skeleton, r.motion, exact());
  const Aspect& ang = a[AspectKind::kAngles];
  ASSERT_EQ(ang.blocks.size(), 2u);  // `a` has one child; `b` has none; then the root's tilt
  EXPECT_EQ(ang.blocks[0].joint, 1);
  EXPECT_TRUE(ang.blocks[0].quaternion);
  EXPECT_EQ(ang.blocks[1].joint, 0);
  EXPECT_FALSE(ang.blocks[1].quaternion);
  const int k = 10;
  const double half = 0.5 * a.frames[k] / 120.0;
  EXPECT_NEAR(ang.features(k, 0), std::cos(half), 1e-12);  // w
  EXPECT_NEAR(ang.features(k, 3), std::sin(half), 1e-12);  // z
  EXPECT_NEAR(ang.features(k, 5), 1.0, 1e-12);             // the root stands upright
}

TEST(Aspects, AngularSpeedIsTheRotationRate) {
  const double omega = 2.0;
  const Rig r = sliding_arm(omega);
  const Aspects a = compute_aspects(r.skeleton, r.motion, exact());
  const Aspect& spd = a[AspectKind::kAngularSpeeds];
  ASSERT_EQ(spd.blocks.size(), 2u);  // the root, then `a`
  for (int k = 1; k < a.frame_count() - 1; ++k) {
    EXPECT_NEAR(spd.features(k, 0), 0.0, 1e-12);
    EXPECT_NEAR(spd.features(k, 1), omega, 1e-9);
  }
}

TEST(Aspects, AngularSpeedIgnoresQuaternionSign) {
  Rig r = sliding_arm(2.0);
  for (int f = 0; f < r.motion.frame_count; f += 2) r.motion.rotation(f, 1).coeffs() *= -1;
  const Aspects a = compute_aspects(r.skeleton, r.motion, exact());
  for (int k = 1; k < a.frame_count() - 1; ++k) EXPECT_NEAR(a[AspectKind::kAngularSpeeds].features(k, 1), 2.0, 1e-9);
}

TEST(Aspects, SmoothingKeepsSmoothMotionAndDampsJitter) {
  Rig r = sliding_arm(1.0);
  const Aspects clean = compute_aspects(r.skeleton, r.motion, {});
  for (int k = 0; k < clean.frame_count(); ++k)
    EXPECT_NEAR(clean[AspectKind::kVelocities].features(k, 0), 1.0, 1e-6) << k;  // a line stays a line
  // +-0.01 jitter on the root's height, alternating every frame.
  for (int f = 0; f < r.motion.frame_count; ++f) r.motion.translation(f, 0).y() += (f % 2 ? 0.01 : -0.01);
  const Aspects smoothed = compute_aspects(r.skeleton, r.motion, {});
  const Aspects raw = compute_aspects(r.skeleton, r.motion, exact());
  EXPECT_NEAR(raw[AspectKind::kPositions].features.col(1).cwiseAbs().maxCoeff(), 0.01, 1e-12);
  EXPECT_LT(smoothed[AspectKind::kPositions].features.col(1).cwiseAbs().maxCoeff(), 0.003);
}

TEST(Aspects, ALeadingReferencePoseIsSkippedUnlessKept) {
  Rig r = sliding_arm(1.0);
  r.motion.rotation(0, 1) = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()));
  const Aspects a = compute_aspects(r.skeleton, r.motion, exact());
  ASSERT_TRUE(a.skipped_reference_frame);
  EXPECT_EQ(*a.skipped_reference_frame, 0);
  EXPECT_EQ(a.frames.front(), 1);
  EXPECT_EQ(a.frames[1], 5);
  AspectOptions keep = exact();
  keep.keep_reference_frame = true;
  const Aspects kept = compute_aspects(r.skeleton, r.motion, keep);
  EXPECT_FALSE(kept.skipped_reference_frame);
  EXPECT_EQ(kept.frames.front(), 0);
}

TEST(Aspects, ZeroWeightJointsAreLeftOut) {
  const Rig r = sliding_arm(1.0);
  AspectOptions o = exact();
  o.weight_overrides.all["b"] = 0.0;
  const Aspects a = compute_aspects(r.skeleton, r.motion, o);
  EXPECT_EQ(a[AspectKind::kPositions].blocks.size(), 2u);
  EXPECT_EQ(a[AspectKind::kPositions].features.cols(), 6);
}

TEST(Aspects, AllWeightsZeroIsAnInputError) {
  const Rig r = sliding_arm(1.0);
  AspectOptions o = exact();
  o.weight_overrides.all["*"] = 0.0;
  EXPECT_THROW(compute_aspects(r.skeleton, r.motion, o), InputError);
  o.weight_overrides.per_aspect[static_cast<int>(AspectKind::kAngles)]["*"] = 1.0;
  EXPECT_EQ(compute_aspects(r.skeleton, r.motion, o)[AspectKind::kPositions].blocks.size(), 0u);
}

TEST(Aspects, RejectsRequestsThatCannotBeMet) {
  const Rig r = sliding_arm(1.0);
  AspectOptions o = exact();
  o.analysis_rate = -1;
  EXPECT_THROW(compute_aspects(r.skeleton, r.motion, o), InputError);
  o = {};
  o.loess_bandwidth = 0;
  EXPECT_THROW(compute_aspects(r.skeleton, r.motion, o), InputError);
  o = {};
  o.loess_degree = 3;
  EXPECT_THROW(compute_aspects(r.skeleton, r.motion, o), InputError);
  const Rig one = sliding_arm(1.0, 1);
  EXPECT_THROW(compute_aspects(one.skeleton, one.motion, exact()), InputError);
}

TEST(Aspects, TwoFramesGiveFiniteAspects) {
  const Rig r = sliding_arm(1.0, 2);
  AspectOptions o;
  o.analysis_rate = 0;
  const Aspects a = compute_aspects(r.skeleton, r.motion, o);
  ASSERT_EQ(a.frame_count(), 2);
  for (const Aspect& x : a.aspects) EXPECT_TRUE(x.features.allFinite());
}

}  // namespace
}  // namespace synopsis
