// `synopsis diff` as a CI job meets it: exit 0 for a clip against itself and against a retimed
// copy (the offsets found), 1 against a copy with one joint turned for a second (that pose and
// that joint named) and against another clip, 2 for bad input with one line and no output; the
// picture and the report it writes.
#include <OpenImageIO/imageio.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/run_binary.h"
#include "test_paths.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;
using testing::slurp;

const std::string kQuick = " --poses 5 --width 400 --spp 1";
const std::string kWalk = testing::test_mocap("cmu_02_01_walk.bvh");

RunResult run(const std::string& args) { return testing::run_synopsis(args, "diff_run"); }

// The walk's BVH text with its motion lines rewritten by `edit` (frame index, its values).
template <typename Edit>
fs::path edited_walk(const std::string& name, Edit edit) {
  std::istringstream in(slurp(kWalk));
  std::vector<std::string> header, frames;
  std::string line;
  bool motion = false;
  while (std::getline(in, line)) {
    if (motion && line.rfind("Frame Time", 0) == 0) {
      header.push_back(line);
      continue;
    }
    if (!motion || line.rfind("Frames", 0) == 0 || line.find_first_not_of(" \t\r") == std::string::npos) {
      if (line.rfind("MOTION", 0) == 0) motion = true;
      if (!(motion && line.rfind("Frames", 0) == 0) && !(motion && line.empty())) header.push_back(line);
      continue;
    }
    frames.push_back(line);
  }
  const std::vector<std::string> out_frames = edit(frames);
  const fs::path path = testing::scratch_dir("diff_" + name) / (name + ".bvh");
  std::ofstream out(path);
  for (const std::string& h : header) {
    out << h << "\n";
    if (h.rfind("MOTION", 0) == 0) out << "Frames: " << out_frames.size() << "\n";
  }
  for (const std::string& f : out_frames) out << f << "\n";
  return path;
}

nlohmann::json report(const fs::path& path) { return nlohmann::json::parse(slurp(path)); }

TEST(Diff, AClipAgainstItselfExitsZeroWithAPictureAndAReport) {
  const fs::path dir = testing::scratch_dir("diff_self");
  const RunResult r = run("diff " + kWalk + " " + kWalk + kQuick + " -o " + (dir / "d.png").string() + " --report " +
                          (dir / "d.json").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("every key pose agrees"), std::string::npos) << r.out;
  const nlohmann::json j = report(dir / "d.json");
  EXPECT_FALSE(j["differs"].get<bool>());
  ASSERT_EQ(j["key_poses"].size(), 5u);
  for (const auto& p : j["key_poses"]) {
    EXPECT_EQ(p["offset"].get<double>(), 0.0);
    EXPECT_EQ(p["max_distance"]["metres"].get<double>(), 0.0);
    EXPECT_EQ(p["image"]["pixels_differ"].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(p["image"]["ssim"].get<double>(), 1.0);
  }
  auto in = OIIO::ImageInput::open((dir / "d.png").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().height > in->spec().width / 2, true);  // three rows of standing figures
}

TEST(Diff, ARetimedCopyExitsZeroAndFindsTheOffsets) {
  // The first second at half speed (every frame twice): later moments come 1 s late.
  const fs::path b = edited_walk("retimed", [](const std::vector<std::string>& f) {
    std::vector<std::string> out;
    for (size_t k = 0; k < 240; ++k) out.push_back(f[k / 2]);
    out.insert(out.end(), f.begin() + 120, f.end());
    return out;
  });
  const fs::path json = b.parent_path() / "d.json";
  const RunResult r = run("diff " + kWalk + " " + b.string() + kQuick + " --report " + json.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = report(json);
  for (const auto& p : j["key_poses"]) {
    const int a = p["a_frame"].get<int>(), bf = p["b_frame"].get<int>();
    EXPECT_EQ(bf, a < 120 ? 2 * a : a + 120) << p.dump();  // 2a or 2a + 1 both hold frame a: the first
    EXPECT_EQ(p["max_distance"]["metres"].get<double>(), 0.0);
  }
}

TEST(Diff, OneJointTurnedForASecondExitsOneNamingThatPoseAndJoint) {
  // RightArm's channels are 79-81 of the walk's 96 (Z, Y, X rotation): +30 degrees on Y over
  // frames 145..265, the second around rank 1 (frame 205).
  const fs::path b = edited_walk("turned", [](std::vector<std::string> f) {
    for (size_t k = 145; k <= 265; ++k) {
      std::istringstream values(f[k]);
      std::vector<double> v;
      for (double x; values >> x;) v.push_back(x);
      v[79] += 30.0;
      std::ostringstream line;
      for (double x : v) line << x << " ";
      f[k] = line.str();
    }
    return f;
  });
  const fs::path json = b.parent_path() / "d.json";
  const RunResult r = run("diff " + kWalk + " " + b.string() + kQuick + " --report " + json.string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("differ"), std::string::npos);
  bool rank_one = false;
  const nlohmann::json j = report(json);
  for (const auto& p : j["key_poses"]) {
    const int frame = p["a_frame"].get<int>();
    EXPECT_EQ(p["differs"].get<bool>(), frame >= 145 && frame <= 265) << p.dump();
    if (!p["differs"].get<bool>()) continue;
    EXPECT_EQ(p["most_rotated"]["joint"], "RightArm");
    EXPECT_NEAR(p["most_rotated"]["degrees"].get<double>(), 30.0, 0.5);
    EXPECT_LT(p["image"]["ssim"].get<double>(), 0.99);
    rank_one = rank_one || p["rank"] == 1;
  }
  EXPECT_TRUE(rank_one);
}

TEST(Diff, AnotherClipExitsOne) {
  const RunResult r =
      run("diff " + kWalk + " " + testing::test_mocap("cmu_01_01_playground_forward_jumps.bvh") + kQuick);
  EXPECT_EQ(r.exit_code, 1) << r.err;
}

TEST(Diff, BadInputExitsTwoWithOneLineAndNoOutput) {
  const fs::path dir = testing::scratch_dir("diff_bad");
  std::ofstream(dir / "broken.bvh") << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n";
  const std::string out = " -o " + (dir / "d.png").string() + " --report " + (dir / "d.json").string();
  for (const std::string& args :
       {"diff " + kWalk + " " + (dir / "broken.bvh").string() + out,
        "diff " + kWalk + " " + (dir / "missing.bvh").string() + out,
        "diff " + kWalk + " " + testing::test_mocap("cmu_07_01_walk.amc") + out,  // another skeleton
        "diff " + kWalk + " " + kWalk + " -o " + (dir / "d.gif").string(),
        "diff " + kWalk + " " + kWalk + " --tolerance -1"}) {
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "d.png")) << args;
    EXPECT_FALSE(fs::exists(dir / "d.json")) << args;
  }
}

}  // namespace
}  // namespace synopsis
