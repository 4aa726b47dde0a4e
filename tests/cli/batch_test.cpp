// `synopsis batch` as a user meets it, on a small library (two real clips in two folders, a broken
// one, a lone .asf that is not a clip): the pictures, the manifest and the contact sheet; resuming
// (nothing re-rendered, --force, one touched clip); --prior for one clip (that clip alone changes
// and re-renders); shards that partition the library; the same bytes for any --jobs; and one-line
// errors for bad arguments.
#include <OpenImageIO/imageio.h>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/run_binary.h"
#include "figures/contact_sheet.h"
#include "test_paths.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;
using testing::slurp;

using Result = testing::RunResult;
Result run(const std::string& args) { return testing::run_synopsis(args, "batch_run"); }
int lines(const std::string& s) { return testing::line_count(s); }
using testing::slurp;

// Small and quick: the strobe (the thumbnail default is exercised by the README's measurement).
const std::string kQuick = " --style strobe --width 64 --height 36 --spp 1 --poses 3";

const std::vector<std::string> kClips = {"acrobatics/cmu_49_08_cartwheels.bvh", "broken.bvh", "cmu_02_01_walk.bvh"};
const std::vector<std::string> kPictures = {"acrobatics/cmu_49_08_cartwheels.png", "cmu_02_01_walk.png"};

// A fresh library under `name`.
fs::path make_library(const std::string& name) {
  const fs::path lib = testing::scratch_dir(name) / "library";
  fs::create_directories(lib / "acrobatics");
  fs::create_directories(lib / "skeletons");
  fs::copy_file(testing::test_mocap("cmu_49_08_cartwheels.bvh"), lib / "acrobatics" / "cmu_49_08_cartwheels.bvh");
  fs::copy_file(testing::test_mocap("cmu_02_01_walk.bvh"), lib / "cmu_02_01_walk.bvh");
  fs::copy_file(testing::test_mocap("cmu_131.asf"), lib / "skeletons" / "cmu_131.asf");  // not a clip
  std::ofstream(lib / "broken.bvh") << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n";
  return lib;
}

std::string batch(const fs::path& lib, const fs::path& out, const std::string& more = "") {
  return "batch " + lib.string() + " -o " + out.string() + kQuick + more;
}

std::map<std::string, fs::file_time_type> mtimes(const fs::path& out) {
  std::map<std::string, fs::file_time_type> m;
  for (const std::string& p : kPictures) m[p] = fs::last_write_time(out / p);
  return m;
}

std::string summary(int n, int rendered, int current, int failed) {
  return std::to_string(n) + " clips: " + std::to_string(rendered) + " rendered, " + std::to_string(current) +
         " up to date, " + std::to_string(failed) + " failed, ";
}

std::uint64_t fnv1a64(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return h;
}

TEST(Batch, RendersEveryClipAndRecordsTheBrokenOne) {
  const fs::path lib = make_library("batch_first");
  const fs::path out = lib.parent_path() / "out";
  const Result r = run(batch(lib, out));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out.rfind(summary(3, 2, 0, 1), 0), 0u) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("clips/s)"), std::string::npos) << r.out;
  // stderr is not a terminal here: no progress bar, only the failure.
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("broken.bvh"), std::string::npos) << r.err;

  const nlohmann::json m = nlohmann::json::parse(slurp(out / "manifest.json"));
  ASSERT_EQ(m.size(), kClips.size());
  for (size_t i = 0; i < kClips.size(); ++i) {
    const nlohmann::json& e = m[i];
    EXPECT_EQ(e["clip"], kClips[i]);
    for (const char* key : {"clip", "frames", "fps", "ranks", "output", "seconds", "status", "error"})
      EXPECT_TRUE(e.contains(key)) << key;
  }
  EXPECT_EQ(m[1]["status"], "error");
  EXPECT_NE(m[1]["error"].get<std::string>().find("broken.bvh:"), std::string::npos) << m[1]["error"];
  EXPECT_TRUE(m[1]["output"].is_null());
  EXPECT_TRUE(m[1]["ranks"].is_null());
  EXPECT_FALSE(fs::exists(out / "broken.png"));

  const nlohmann::json& walk = m[2];
  EXPECT_EQ(walk["status"], "rendered");
  EXPECT_TRUE(walk["error"].is_null());
  EXPECT_EQ(walk["frames"], 344);
  EXPECT_NEAR(walk["fps"].get<double>(), 120.0, 1e-6);
  EXPECT_EQ(walk["output"], "cmu_02_01_walk.png");
  ASSERT_TRUE(walk["ranks"].is_array());
  EXPECT_GE(walk["ranks"].size(), 1u);
  for (const auto& f : walk["ranks"]) EXPECT_TRUE(f.is_number_integer() && f.get<int>() >= 0 && f.get<int>() < 344);
  EXPECT_EQ(m[0]["output"], "acrobatics/cmu_49_08_cartwheels.png");  // folders mirrored

  for (const std::string& p : kPictures) {
    auto in = OIIO::ImageInput::open((out / p).string());
    ASSERT_TRUE(in) << p;
    EXPECT_EQ(in->spec().width, 64);
    EXPECT_EQ(in->spec().height, 36);
    EXPECT_FALSE(in->spec().get_string_attribute("synopsis:settings").empty());
    EXPECT_FALSE(in->spec().get_string_attribute("synopsis:ranks").empty());
  }
  auto walk_png = OIIO::ImageInput::open((out / "cmu_02_01_walk.png").string());
  ASSERT_TRUE(walk_png);
  // Relative: the picture does not depend on where the library is.
  EXPECT_EQ(walk_png->spec().get_string_attribute("synopsis:clip"), "cmu_02_01_walk.bvh");

  // The CSV: a header and one CRLF line per clip, the error's message quoted if it needs it.
  const std::string csv = slurp(out / "manifest.csv");
  EXPECT_EQ(csv.rfind("clip,frames,fps,ranks,output,seconds,status,error\r\n", 0), 0u) << csv;
  EXPECT_EQ(lines(csv), 4) << csv;
  EXPECT_NE(csv.find("\r\ncmu_02_01_walk.bvh,344,120,\"["), std::string::npos) << csv;
  EXPECT_NE(csv.find(",rendered,\r\n"), std::string::npos) << csv;

  // The sheet: 3 cells in 2 columns of 64 x 36's aspect.
  auto sheet = OIIO::ImageInput::open((out / "contact-sheet.png").string());
  ASSERT_TRUE(sheet);
  const ContactSheetLayout l = contact_sheet_layout(3, {"", 0, 240, 135});
  EXPECT_EQ(sheet->spec().width, l.width);
  EXPECT_EQ(sheet->spec().height, l.height);
  EXPECT_EQ(l.columns, 2);
}

TEST(Batch, ResumesAndRendersOnlyWhatChanged) {
  const fs::path lib = make_library("batch_resume");
  const fs::path out = lib.parent_path() / "out";
  ASSERT_EQ(run(batch(lib, out)).exit_code, 1);
  const auto first = mtimes(out);
  const std::string first_sheet = slurp(out / "contact-sheet.png");

  const Result again = run(batch(lib, out));
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_EQ(again.out.rfind(summary(3, 0, 2, 1), 0), 0u) << again.out;
  EXPECT_EQ(mtimes(out), first);
  const nlohmann::json m = nlohmann::json::parse(slurp(out / "manifest.json"));
  EXPECT_EQ(m[2]["status"], "up to date");
  EXPECT_EQ(m[2]["frames"], 344);  // read back from the picture
  EXPECT_TRUE(m[2]["ranks"].is_array() && !m[2]["ranks"].empty());
  EXPECT_EQ(slurp(out / "contact-sheet.png"), first_sheet);  // built from the skipped pictures alike

  // Other settings make every picture stale.
  const std::string seed = " --seed 7";
  const Result other = run(batch(lib, out, seed));
  EXPECT_EQ(other.out.rfind(summary(3, 2, 0, 1), 0), 0u) << other.out;
  const auto before = mtimes(out);

  // A touched clip is rendered again, alone.
  fs::last_write_time(lib / "cmu_02_01_walk.bvh", fs::file_time_type::clock::now());
  const Result touched = run(batch(lib, out, seed));
  EXPECT_EQ(touched.out.rfind(summary(3, 1, 1, 1), 0), 0u) << touched.out;
  const auto after = mtimes(out);
  EXPECT_EQ(after.at(kPictures[0]), before.at(kPictures[0]));
  EXPECT_GT(after.at(kPictures[1]), before.at(kPictures[1]));

  const Result forced = run(batch(lib, out, seed + " --force"));
  EXPECT_EQ(forced.out.rfind(summary(3, 2, 0, 1), 0), 0u) << forced.out;
  for (const std::string& p : kPictures) EXPECT_GT(fs::last_write_time(out / p), after.at(p)) << p;
}

// The synopsis:frames a picture records, as the PNG text says them.
std::string shown_frames(const fs::path& picture) {
  auto in = OIIO::ImageInput::open(picture.string());
  return in ? std::string(in->spec().get_string_attribute("synopsis:frames")) : "";
}

TEST(Batch, PriorsGoToTheirClipAloneAndChangingThemRendersItAgain) {
  const fs::path lib = make_library("batch_priors");
  const fs::path out = lib.parent_path() / "out";
  ASSERT_EQ(run(batch(lib, out)).exit_code, 1);
  const auto first = mtimes(out);
  const std::string wheels = slurp(out / kPictures[0]);
  // 121 and 201 are analysis frames of the walk (every 4th file frame from 1), shown as they are.
  ASSERT_EQ(shown_frames(out / kPictures[1]).find("121"), std::string::npos);

  const Result with = run(batch(lib, out, " --prior cmu_02_01_walk.bvh:121"));
  EXPECT_EQ(with.exit_code, 1) << with.err;  // broken.bvh
  EXPECT_EQ(with.out.rfind(summary(3, 1, 1, 1), 0), 0u) << with.out;
  EXPECT_EQ(shown_frames(out / kPictures[1]).rfind("[121, ", 0), 0u) << shown_frames(out / kPictures[1]);
  const nlohmann::json m = nlohmann::json::parse(slurp(out / "manifest.json"));
  EXPECT_EQ(m[2]["ranks"][0], 121);
  EXPECT_EQ(m[0]["status"], "up to date");
  EXPECT_EQ(fs::last_write_time(out / kPictures[0]), first.at(kPictures[0]));
  EXPECT_EQ(slurp(out / kPictures[0]), wheels);

  EXPECT_EQ(run(batch(lib, out, " --prior cmu_02_01_walk.bvh:121")).out.rfind(summary(3, 0, 2, 1), 0), 0u);
  const auto before = mtimes(out);
  const Result changed = run(batch(lib, out, " --prior cmu_02_01_walk.bvh:201"));
  EXPECT_EQ(changed.out.rfind(summary(3, 1, 1, 1), 0), 0u) << changed.out;
  EXPECT_EQ(shown_frames(out / kPictures[1]).rfind("[201, ", 0), 0u) << shown_frames(out / kPictures[1]);
  EXPECT_EQ(mtimes(out).at(kPictures[0]), before.at(kPictures[0]));
  EXPECT_EQ(slurp(out / kPictures[0]), wheels);

  // One --prior a clip, repeated for others; a frame outside its clip is that clip's failure.
  const Result both =
      run(batch(lib, out, " --prior cmu_02_01_walk.bvh:201 --prior acrobatics/cmu_49_08_cartwheels.bvh:5000"));
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_EQ(both.out.rfind(summary(3, 0, 1, 2), 0), 0u) << both.out;
  EXPECT_EQ(lines(both.err), 2) << both.err;
  EXPECT_NE(both.err.find("cmu_49_08_cartwheels.bvh: prior frame 5000 is outside the clip's frames 0.."),
            std::string::npos)
      << both.err;
}

TEST(Batch, APriorForNoClipOfTheLibraryExitsTwoWithOneLine) {
  const fs::path lib = make_library("batch_prior_unknown");
  const fs::path out = lib.parent_path() / "out";
  const Result r = run(batch(lib, out, " --prior walk.bvh:121"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "batch: --prior walk.bvh: no clip of " + lib.string() +
                       " has that path; expected a clip's path under it as the manifest names it, e.g. "
                       "acrobatics/cmu_49_08_cartwheels.bvh, broken.bvh or cmu_02_01_walk.bvh\n");
  EXPECT_TRUE(r.out.empty());
  EXPECT_FALSE(fs::exists(out)) << "nothing written";
  const Result folder = run(batch(lib, out, " --prior cmu_49_08_cartwheels.bvh:121"));
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_NE(folder.err.find("such as acrobatics/cmu_49_08_cartwheels.bvh\n"), std::string::npos) << folder.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Batch, ShardsPartitionTheLibraryByPathHash) {
  const fs::path lib = make_library("batch_shards");
  const fs::path out = lib.parent_path() / "out";
  std::set<std::string> seen;
  for (int i = 1; i <= 2; ++i) {
    const std::string part = std::to_string(i) + "-of-2";
    run(batch(lib, out, " --shard " + std::to_string(i) + "/2"));
    ASSERT_TRUE(fs::exists(out / ("manifest-" + part + ".json"))) << part;
    EXPECT_TRUE(fs::exists(out / ("manifest-" + part + ".csv"))) << part;
    EXPECT_TRUE(fs::exists(out / ("contact-sheet-" + part + ".png"))) << part;
    for (const auto& e : nlohmann::json::parse(slurp(out / ("manifest-" + part + ".json")))) {
      const std::string clip = e["clip"];
      EXPECT_TRUE(seen.insert(clip).second) << clip << " in two shards";
      EXPECT_EQ(fnv1a64(clip) % 2, static_cast<std::uint64_t>(i - 1)) << clip;
    }
  }
  EXPECT_EQ(seen, std::set<std::string>(kClips.begin(), kClips.end()));
  EXPECT_FALSE(fs::exists(out / "manifest.json"));
  EXPECT_FALSE(fs::exists(out / "contact-sheet.png"));
}

TEST(Batch, TheJobCountDoesNotChangeABit) {
  const fs::path lib = make_library("batch_jobs");
  const fs::path one = lib.parent_path() / "one", two = lib.parent_path() / "two";
  ASSERT_EQ(run(batch(lib, one, " --jobs 1 --threads 2")).exit_code, 1);
  ASSERT_EQ(run(batch(lib, two, " --jobs 2 --threads 2")).exit_code, 1);
  for (const std::string& p : kPictures) {
    const std::string a = slurp(one / p);
    EXPECT_FALSE(a.empty()) << p;
    EXPECT_EQ(a, slurp(two / p)) << p;
  }
  EXPECT_EQ(slurp(one / "contact-sheet.png"), slurp(two / "contact-sheet.png"));
}

TEST(Batch, HasHelpAndVersion) {
  const Result help = run("batch --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("Usage"), std::string::npos);
  EXPECT_NE(help.out.find("--shard"), std::string::npos);
  EXPECT_EQ(run("batch --version").out, "synopsis " SYNOPSIS_VERSION "\n");
}

TEST(Batch, OneSideAloneKeepsTheStylesProportions) {
  const fs::path dir = testing::scratch_dir("batch_one_side");
  fs::create_directories(dir / "lib");
  fs::copy_file(testing::test_mocap("cmu_02_01_walk.bvh"), dir / "lib" / "walk.bvh");
  const Result r = run("batch " + (dir / "lib").string() + " -o " + (dir / "o").string() + " --width 160 --spp 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto in = OIIO::ImageInput::open((dir / "o" / "walk.png").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 160);
  EXPECT_EQ(in->spec().height, 90) << "the thumbnail's 16:9";
}

TEST(Batch, BadArgumentsExitTwoWithOneLine) {
  const fs::path dir = testing::scratch_dir("batch_bad");
  fs::create_directories(dir / "empty");
  fs::copy_file(testing::test_mocap("cmu_131.asf"), dir / "empty" / "cmu_131.asf");  // an .asf alone is no clip
  const std::string lib = testing::test_mocap("");
  for (const std::string args : {"batch " + lib + " -o " + (dir / "o").string() + " --shard 0/2",
                                 "batch " + lib + " -o " + (dir / "o").string() + " --shard 3/2",
                                 "batch " + lib + " -o " + (dir / "o").string() + " --shard x",
                                 "batch " + lib + " -o " + (dir / "o").string() + " --shard 1/2/3",
                                 "batch " + lib + " -o " + (dir / "o").string() + " --width 4",
                                 "batch " + lib + " -o " + (dir / "o").string() + " --jobs 0",
                                 "batch " + lib + " -o " + (dir / "o").string() + " --style poster", "batch " + lib,
                                 "batch " + (dir / "missing").string() + " -o " + (dir / "o").string(),
                                 "batch " + (dir / "empty").string() + " -o " + (dir / "o").string()}) {
    const Result r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
  EXPECT_NE(run("batch " + lib + " -o " + (dir / "o").string() + " --shard 3/2").err.find("--shard"),
            std::string::npos);
  const std::string o = " -o " + (dir / "o").string();
  for (const std::string prior : {"cmu_02_01_walk.bvh", "cmu_02_01_walk.bvh:1,x", "no_such.bvh:1",
                                  "cmu_02_01_walk.bvh:1 --prior cmu_02_01_walk.bvh:5"}) {
    const Result r = run("batch " + lib + o + " --prior " + prior);
    EXPECT_EQ(r.exit_code, 2) << prior;
    EXPECT_EQ(lines(r.err), 1) << prior << ": " << r.err;
    EXPECT_NE(r.err.find("batch: --prior "), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << prior;
  }
  const Result too_many = run("batch " + lib + o + " --poses 2 --prior cmu_02_01_walk.bvh:1,5,9");
  EXPECT_EQ(too_many.exit_code, 2);
  EXPECT_EQ(too_many.err,
            "batch: --prior cmu_02_01_walk.bvh: 3 prior frames (--prior) but the thumbnail style shows 2 poses: give "
            "at most 2 prior frames, or more poses (--poses)\n");
  EXPECT_FALSE(fs::exists(dir / "o"));
}

}  // namespace
}  // namespace synopsis
