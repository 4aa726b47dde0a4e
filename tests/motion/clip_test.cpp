#include "motion/clip.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

constexpr const char* kAsf = R"(:root
 order TX TY TZ RX RY RZ
 axis XYZ
:bonedata
begin
name leg
direction 0 -1 0
length 2
axis 0 0 0 XYZ
dof rx
end
:hierarchy
begin
root leg
end
)";

constexpr const char* kAmc = "1\nroot 0 0 0 0 0 0\nleg 10\n2\nroot 0 1 0 0 0 0\nleg 20\n";

constexpr const char* kBvh = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  End Site
  {
    OFFSET 0 1 0
  }
}
MOTION
Frames: 3
Frame Time: 0.04
0 0 0 0 0 0
0 0 0 0 0 0
0 0 0 0 0 0
)";

fs::path write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Clip, FormatNames) {
  EXPECT_STREQ(format_name(ClipFormat::kBvh), "bvh");
  EXPECT_STREQ(format_name(ClipFormat::kAmc), "amc");
}

TEST(Clip, FindAsfPicksTheLongestSubjectPrefix) {
  const fs::path dir = testing::scratch_dir("clip_prefix");
  const std::string amc = write(dir / "cmu_131_04_start_hop_stop.amc", kAmc).string();
  write(dir / "cmu.asf", kAsf);
  write(dir / "other.asf", kAsf);
  EXPECT_EQ(find_asf_for(amc), (dir / "cmu.asf").string());
  write(dir / "cmu_131.asf", kAsf);
  EXPECT_EQ(find_asf_for(amc), (dir / "cmu_131.asf").string());
  write(dir / "cmu_131_04.ASF", kAsf);  // the extension's case does not matter
  EXPECT_EQ(find_asf_for(amc), (dir / "cmu_131_04.ASF").string());
  write(dir / "cmu_131_04_start_hop_stop.asf", kAsf);  // the .amc's own name is the longest prefix
  EXPECT_EQ(find_asf_for(amc), (dir / "cmu_131_04_start_hop_stop.asf").string());
  // A prefix has to end at an '_': "cmu_1" is not the subject of cmu_131_... .
  const fs::path other = testing::scratch_dir("clip_partial");
  write(other / "cmu_1.asf", kAsf);
  write(other / "walk.asf", kAsf);
  EXPECT_THROW(find_asf_for((other / "cmu_131_04.amc").string()), InputError);
}

TEST(Clip, FindAsfFallsBackToTheOnlyOneInTheFolder) {
  const fs::path dir = testing::scratch_dir("clip_only");
  write(dir / "skeleton.asf", kAsf);
  EXPECT_EQ(find_asf_for((dir / "walk_fast.amc").string()), (dir / "skeleton.asf").string());
}

TEST(Clip, FindAsfFailsWithoutAnUnambiguousSkeleton) {
  const fs::path dir = testing::scratch_dir("clip_none");
  const std::string amc = (dir / "cmu_02_01.amc").string();
  fs::create_directory(dir / "decoy.asf");  // a folder, not a skeleton
  EXPECT_EQ(error_of([&] { find_asf_for(amc); }),
            amc +
                ": no skeleton .asf found beside it (looked for cmu_02_01.asf, cmu_02.asf, cmu.asf, then for the only "
                ".asf in " +
                dir.string() + ", found 0); give one with --asf FILE");
  write(dir / "a.asf", kAsf);
  write(dir / "b.asf", kAsf);
  EXPECT_EQ(error_of([&] { find_asf_for(amc); }),
            amc +
                ": no skeleton .asf found beside it (looked for cmu_02_01.asf, cmu_02.asf, cmu.asf, then for the only "
                ".asf in " +
                dir.string() + ", found 2); give one with --asf FILE");
}

TEST(Clip, LoadsAmcWithTheAsfBesideIt) {
  const fs::path dir = testing::scratch_dir("clip_amc");
  write(dir / "subj.asf", kAsf);
  const std::string amc = write(dir / "subj_01.AMC", kAmc).string();
  LoadOptions options;
  options.scale = 2.0;
  const Clip clip = load_clip(amc, options);
  EXPECT_EQ(clip.path, amc);
  EXPECT_EQ(clip.format, ClipFormat::kAmc);
  EXPECT_EQ(clip.skeleton_path, (dir / "subj.asf").string());
  EXPECT_EQ(clip.skeleton.names, (std::vector<std::string>{"root", "leg"}));
  EXPECT_EQ(clip.motion.frame_count, 2);
  EXPECT_DOUBLE_EQ(clip.motion.translation(1, 0).y(), 2.0);  // scaled
}

TEST(Clip, GivenAsfWins) {
  const fs::path dir = testing::scratch_dir("clip_given");
  write(dir / "subj.asf", "not a skeleton");
  const std::string given = write(dir / "real.skel", kAsf).string();
  LoadOptions options;
  options.asf_path = given;
  const Clip clip = load_clip(write(dir / "subj_01.amc", kAmc).string(), options);
  EXPECT_EQ(clip.skeleton_path, given);
  EXPECT_EQ(clip.skeleton.joint_count(), 2);
}

TEST(Clip, LoadsBvhWhateverTheExtensionCase) {
  const fs::path dir = testing::scratch_dir("clip_bvh");
  const std::string bvh = write(dir / "walk.BVH", kBvh).string();
  const Clip clip = load_clip(bvh);
  EXPECT_EQ(clip.format, ClipFormat::kBvh);
  EXPECT_EQ(clip.skeleton_path, bvh);
  EXPECT_EQ(clip.motion.frame_count, 3);
}

TEST(Clip, AnAsfGivenForABvhIsRefused) {
  const fs::path dir = testing::scratch_dir("clip_bvh_asf");
  const std::string bvh = write(dir / "walk.bvh", kBvh).string();
  LoadOptions options;
  options.asf_path = write(dir / "walk.asf", kAsf).string();
  EXPECT_EQ(error_of([&] { load_clip(bvh, options); }),
            bvh + ": a BVH file carries its own skeleton; --asf is only for .amc clips");
}

TEST(Clip, LoadsTheSharedCmuAmc) {
  const Clip clip = load_clip(testing::test_mocap("cmu_131_04_start_hop_stop.amc"));
  EXPECT_EQ(fs::path(clip.skeleton_path).filename(), "cmu_131.asf");
  EXPECT_EQ(clip.skeleton.joint_count(), 31);
  EXPECT_EQ(clip.motion.frame_count, 1086);
}

TEST(Clip, Errors) {
  const fs::path dir = testing::scratch_dir("clip_errors");
  const std::string c3d = write(dir / "walk.c3d", "x").string();
  EXPECT_EQ(error_of([&] { load_clip(c3d); }), c3d + ": expected a .bvh or .amc file");
  // A missing .amc is reported as missing, before any search for its skeleton.
  const std::string missing = (dir / "gone_01.amc").string();
  EXPECT_EQ(error_of([&] { load_clip(missing); }), missing + ": no such file");
  const std::string lonely = write(dir / "lonely_01.amc", kAmc).string();
  EXPECT_EQ(error_of([&] { load_clip(lonely); }),
            lonely +
                ": no skeleton .asf found beside it (looked for lonely_01.asf, lonely.asf, then for the only .asf "
                "in " +
                dir.string() + ", found 0); give one with --asf FILE");
}

}  // namespace
}  // namespace synopsis
