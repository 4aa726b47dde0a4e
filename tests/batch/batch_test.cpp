// The batch stage as a library: a plan that checks before it writes, a run whose result counts
// what happened, resuming from the pictures, and a stop that still leaves manifest and sheet.
#include "batch/batch.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

fs::path make_library(const std::string& name) {
  const fs::path lib = testing::scratch_dir(name) / "library";
  fs::create_directories(lib / "walks");
  fs::copy_file(testing::test_mocap("cmu_02_01_walk.bvh"), lib / "walks" / "cmu_02_01_walk.bvh");
  std::ofstream(lib / "broken.bvh") << "HIERARCHY\nROOT Hips\n{\n";
  return lib;
}

BatchRequest quick_request(const fs::path& lib) {
  BatchRequest r;
  r.library = lib;
  r.outdir = lib.parent_path() / "out";
  r.scene.style = Style::kPlain;  // exactly the poses asked for
  r.scene.image.width = 64;
  r.scene.image.height = 36;
  r.scene.image.spp = 1;
  r.scene.selection.poses = 2;
  return r;
}

TEST(BatchRun, PlansBeforeWritingAndRefusesAFileAsOutput) {
  const fs::path lib = make_library("batch_plan");
  BatchRequest r = quick_request(lib);
  const BatchPlan plan = plan_batch(r);
  EXPECT_EQ(plan.clips.size(), 2u);
  EXPECT_EQ(plan.library_clips, 2);
  EXPECT_FALSE(plan.settings.empty());
  EXPECT_FALSE(fs::exists(r.outdir));  // nothing written by planning
  std::ofstream(r.outdir) << "a file";
  EXPECT_THROW(plan_batch(r), InputError);
  r.library = lib / "missing";
  EXPECT_THROW(plan_batch(r), InputError);
}

TEST(BatchRun, RendersRecordsTheBrokenClipAndResumes) {
  const fs::path lib = make_library("batch_run_lib");
  const BatchRequest r = quick_request(lib);
  const BatchResult first = run_batch(plan_batch(r));
  ASSERT_EQ(first.entries.size(), 2u);
  EXPECT_EQ(first.rendered, 1);
  EXPECT_EQ(first.failed, 1);
  EXPECT_FALSE(first.stopped);
  EXPECT_EQ(first.entries[0].clip, "broken.bvh");
  EXPECT_EQ(first.entries[0].status, EntryStatus::kError);
  EXPECT_NE(first.entries[0].error.find("broken.bvh"), std::string::npos);
  EXPECT_EQ(first.entries[1].frames, 344);
  ASSERT_TRUE(first.entries[1].ranks.has_value());
  EXPECT_EQ(first.entries[1].ranks->size(), 2u);
  EXPECT_TRUE(fs::exists(r.outdir / "walks" / "cmu_02_01_walk.png"));
  EXPECT_EQ(first.sheet, r.outdir / "contact-sheet.png");
  EXPECT_TRUE(fs::exists(first.sheet));
  EXPECT_EQ(nlohmann::json::parse(testing::slurp(r.outdir / "manifest.json")).size(), 2u);

  const BatchResult again = run_batch(plan_batch(r));
  EXPECT_EQ(again.rendered, 0);
  EXPECT_EQ(again.up_to_date, 1);
  EXPECT_EQ(again.entries[1].ranks, first.entries[1].ranks);  // read back from the picture
}

TEST(BatchRun, AStopBeforeTheFirstClipStillWritesManifestAndSheet) {
  const fs::path lib = make_library("batch_stop");
  const BatchRequest r = quick_request(lib);
  const BatchResult result = run_batch(plan_batch(r), nullptr, [] { return true; });
  EXPECT_TRUE(result.stopped);
  EXPECT_TRUE(result.entries.empty());
  EXPECT_EQ(result.clips, 2);
  EXPECT_EQ(testing::slurp(r.outdir / "manifest.json"), "[]\n");
  EXPECT_TRUE(fs::exists(result.sheet));
}

TEST(BatchRun, LibraryNameIsTheFolderName) {
  EXPECT_EQ(library_name("/data/mocap"), "mocap");
  EXPECT_EQ(library_name("/data/mocap/"), "mocap");
  EXPECT_EQ(library_name(fs::path(testing::test_mocap("")) / "."), "mocap");
}

}  // namespace
}  // namespace synopsis
