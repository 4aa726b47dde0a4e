#include "batch/library.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <set>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& p) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << "x";
}

TEST(Library, FindsClipsAtAnyDepthSortedWithMirroredOutputs) {
  const fs::path lib = testing::scratch_dir("library_find") / "lib";
  touch(lib / "z.BVH");
  touch(lib / "walks" / "b.bvh");
  touch(lib / "walks" / "a.amc");
  touch(lib / "skeletons" / "a.asf");  // a skeleton alone is no clip
  touch(lib / "notes.txt");
  const std::vector<LibraryClip> clips = find_clips(lib);
  ASSERT_EQ(clips.size(), 3u);
  EXPECT_EQ(clips[0].relative, "walks/a.amc");
  EXPECT_EQ(clips[1].relative, "walks/b.bvh");
  EXPECT_EQ(clips[2].relative, "z.BVH");
  EXPECT_EQ(clips[0].output, "walks/a.png");
  EXPECT_EQ(clips[2].output, "z.png");
  EXPECT_EQ(clips[1].file, lib / "walks" / "b.bvh");
}

TEST(Library, ClipsThatWouldShareAPictureKeepTheirExtension) {
  const fs::path lib = testing::scratch_dir("library_clash") / "lib";
  touch(lib / "walk.amc");
  touch(lib / "walk.bvh");
  touch(lib / "contact-sheet.bvh");  // would overwrite the sheet
  const std::vector<LibraryClip> clips = find_clips(lib);
  ASSERT_EQ(clips.size(), 3u);
  EXPECT_EQ(clips[0].output, "contact-sheet.bvh.png");
  EXPECT_EQ(clips[1].output, "walk.amc.png");
  EXPECT_EQ(clips[2].output, "walk.bvh.png");
}

TEST(Library, RefusesAMissingFolderAFileAndAFolderWithoutClips) {
  const fs::path dir = testing::scratch_dir("library_bad");
  touch(dir / "empty" / "a.asf");
  touch(dir / "file.bvh");
  EXPECT_THROW(find_clips(dir / "missing"), InputError);
  EXPECT_THROW(find_clips(dir / "file.bvh"), InputError);
  EXPECT_THROW(find_clips(dir / "empty"), InputError);
}

TEST(Library, ShardTextIsIOfN) {
  const Shard s = parse_shard("2/8");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 8);
  EXPECT_EQ(s.suffix(), "-2-of-8");
  EXPECT_EQ(Shard{}.suffix(), "");
  for (const char* bad : {"0/2", "3/2", "x", "1/2/3", "", "/2", "1/", " 1/2", "1/0", "+1/2"})
    EXPECT_THROW(parse_shard(bad), InputError) << bad;
}

TEST(Library, ShardsPartitionByTheFnv1aHashOfThePath) {
  // FNV-1a 64 known answers.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  std::multiset<std::string> seen;
  const std::vector<std::string> names = {"a.bvh", "walks/b.bvh", "c.amc", "d/e/f.bvh", "g.bvh"};
  for (int i = 1; i <= 3; ++i)
    for (const std::string& n : names) {
      const LibraryClip clip{n, n, n};
      if (in_shard(clip, Shard{i, 3})) {
        seen.insert(n);
        EXPECT_EQ(fnv1a64(n) % 3, static_cast<std::uint64_t>(i - 1)) << n;
      }
    }
  EXPECT_EQ(seen, std::multiset<std::string>(names.begin(), names.end()));  // each in exactly one
}

}  // namespace
}  // namespace synopsis
