// The `synopsis` front end as a user meets it: exit codes, one-line errors, the JSON shapes other
// tools read, and the files it writes.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <cstdlib>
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

using Result = testing::RunResult;
using testing::slurp;
Result run(const std::string& args) { return testing::run_synopsis(args, "cli_run"); }
int lines(const std::string& s) { return testing::line_count(s); }

const std::string kWalk = testing::test_mocap("cmu_02_01_walk.bvh");
const std::string kAmc = testing::test_mocap("cmu_131_04_start_hop_stop.amc");

TEST(Cli, HelpAndVersionOnEveryCommand) {
  for (const std::string sub : {"", "info ", "aspects ", "select ", "eval ", "render ", "batch "}) {
    const Result help = run(sub + "--help");
    EXPECT_EQ(help.exit_code, 0) << sub;
    EXPECT_NE(help.out.find("Usage"), std::string::npos) << sub;
    const Result version = run(sub + "--version");
    EXPECT_EQ(version.exit_code, 0) << sub;
    EXPECT_EQ(version.out, "synopsis " SYNOPSIS_VERSION "\n") << sub;
  }
}

TEST(Cli, UsageErrorsExitTwoWithOneLine) {
  for (const std::string args : {"", "frobnicate", "info", "info a.bvh --scale -1", "aspects a.bvh --rate x"}) {
    const Result r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

TEST(Cli, AMistypedOptionIsNamedFirstWithTheNearestOne) {
  const Result r = run("render " + kWalk + " --sytle strip -o x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "synopsis render: unknown option --sytle (did you mean --style?); see synopsis render --help\n");
  const Result far = run("select " + kWalk + " --frobnicate");
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_EQ(far.err, "synopsis select: unknown option --frobnicate; see synopsis select --help\n");
  const Result value = run("batch dir --jbos=2");
  EXPECT_EQ(value.err, "synopsis batch: unknown option --jbos (did you mean --jobs?); see synopsis batch --help\n");
}

TEST(Cli, HelpSaysWhatTheDefaultsAndFormatsAre) {
  const Result render = run("render --help");
  EXPECT_NE(render.out.find("required unless the scene file names its"), std::string::npos) << render.out;
  EXPECT_NE(render.out.find("grid-2x2, grid-3x2, page-3rows, strip-4, strip-6"), std::string::npos) << render.out;
  EXPECT_NE(render.out.find("auto (the default"), std::string::npos);
  EXPECT_NE(run("eval --help").out.find("\"moments\": [{\"frame\": 715"), std::string::npos);
}

TEST(Cli, InfoJsonHasTheDocumentedShape) {
  const Result r = run("info " + kWalk + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["clip"], kWalk);
  EXPECT_EQ(j["format"], "bvh");
  EXPECT_EQ(j["frames"], 344);
  EXPECT_NEAR(j["frame_time"].get<double>(), 1.0 / 120, 1e-6);
  ASSERT_EQ(j["joints"].size(), 31u);
  EXPECT_EQ(j["joints"][0], "Hips");
  EXPECT_EQ(j["reference_frame"], 0);
  ASSERT_EQ(j["bbox"].size(), 2u);
  for (int axis = 0; axis < 3; ++axis) EXPECT_LT(j["bbox"][0][axis].get<double>(), j["bbox"][1][axis].get<double>());
  // Standing head about 24 CMU units above the floor.
  EXPECT_GT(j["bbox"][1][1].get<double>() - j["bbox"][0][1].get<double>(), 20.0);
  EXPECT_EQ(j["units"]["guess"], "CMU ASF units (1/0.45 inch)");
}

TEST(Cli, InfoReadsAnAmcWithItsAsfBeside) {
  const Result r = run("info " + kAmc + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "amc");
  EXPECT_EQ(j["frames"], 1086);
  EXPECT_TRUE(j["reference_frame"].is_null());
  EXPECT_NE(j["skeleton"].get<std::string>().find("cmu_131.asf"), std::string::npos);
}

TEST(Cli, BadFilesExitTwoWithFileAndLine) {
  const fs::path dir = testing::scratch_dir("cli_bad");
  std::ofstream(dir / "cut.bvh") << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n";
  std::ofstream(dir / "lonely.amc") << ":FULLY-SPECIFIED\n1\nroot 0 0 0 0 0 0\n";
  const Result cut = run("info " + (dir / "cut.bvh").string());
  EXPECT_EQ(cut.exit_code, 2);
  EXPECT_EQ(lines(cut.err), 1) << cut.err;
  EXPECT_NE(cut.err.find("cut.bvh:"), std::string::npos) << cut.err;
  const Result missing = run("info " + (dir / "nothing.bvh").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no such file"), std::string::npos) << missing.err;
  const Result lonely = run("info " + (dir / "lonely.amc").string());
  EXPECT_EQ(lonely.exit_code, 2);
  EXPECT_NE(lonely.err.find(".asf"), std::string::npos) << lonely.err;
}

TEST(Cli, AspectsWritesHeatmapsAndRawMatrices) {
  const fs::path dir = testing::scratch_dir("cli_aspects") / "walk";
  const Result r = run("aspects " + kWalk + " -o " + dir.string() + " --raw");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto meta = nlohmann::json::parse(slurp(dir / "aspects.json"));
  const auto frames = meta["frames"].get<std::vector<int>>();
  ASSERT_EQ(frames.size(), 86u);  // frames 1..343 at 30 fps: every 4th file frame
  EXPECT_EQ(frames.front(), 1);
  EXPECT_EQ(frames[1], 5);
  for (const std::string name : {"positions", "angles", "velocities", "angular_speeds"}) {
    auto in = OIIO::ImageInput::open((dir / (name + ".png")).string());
    ASSERT_TRUE(in) << name;
    EXPECT_GT(in->spec().width, 86);
    const std::string npy = slurp(dir / (name + ".npy"));
    EXPECT_EQ(npy.substr(1, 5), "NUMPY");
    EXPECT_GE(npy.size(), 86u * 86u * 4u);
  }
  EXPECT_TRUE(fs::exists(dir / "affinity.png"));
}

TEST(Cli, AFailedRunWritesNothing) {
  const fs::path dir = testing::scratch_dir("cli_nothing") / "out";
  const Result r = run("aspects " + kWalk + " -o " + dir.string() + " --weights " + (dir / "missing.json").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Cli, OutputDoesNotDependOnTheThreadCount) {
  const fs::path dir = testing::scratch_dir("cli_threads");
  ASSERT_EQ(run("aspects " + kWalk + " --raw --threads 1 -o " + (dir / "one").string()).exit_code, 0);
  ASSERT_EQ(run("aspects " + kWalk + " --raw --threads 2 -o " + (dir / "two").string()).exit_code, 0);
  for (const std::string f : {"positions.npy", "angles.npy", "velocities.npy", "angular_speeds.npy", "affinity.png"})
    EXPECT_EQ(slurp(dir / "one" / f), slurp(dir / "two" / f)) << f;
}

// The README's main command on the bundled clip, against a golden image: the whole chain from the
// BVH file to the Figure-4 overview. On failure the difference image is left beside the output.
TEST(Cli, DefaultClipHeatmapsMatchTheGolden) {
  const fs::path dir = testing::scratch_dir("cli_golden");
  const Result r =
      run("aspects " + testing::source_path("scenes/clips/cmu_131_04_start_hop_stop.bvh") + " -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const OIIO::ImageBuf made((dir / "affinity.png").string());
  const OIIO::ImageBuf golden(testing::source_path("tests/golden/cmu_131_04_affinity.png"));
  ASSERT_EQ(made.spec().width, golden.spec().width);
  ASSERT_EQ(made.spec().height, golden.spec().height);
  const auto cmp = OIIO::ImageBufAlgo::compare(made, golden, 2.0 / 255, 0.0);
  if (cmp.nfail > 0) OIIO::ImageBufAlgo::absdiff(made, golden).write((dir / "diff.png").string());
  EXPECT_LT(cmp.meanerror, 0.5 / 255) << "see " << (dir / "diff.png");
  EXPECT_LT(cmp.nfail, made.spec().image_pixels() / 1000) << "see " << (dir / "diff.png");
}

TEST(Cli, SelectJsonHasTheDocumentedShape) {
  const Result r = run("select " + kWalk + " --poses 4 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["clip"], kWalk);
  EXPECT_EQ(j["frames"], 344);
  EXPECT_NEAR(j["frame_time"].get<double>(), 1.0 / 120, 1e-6);
  EXPECT_EQ(j["method"], "pose");
  EXPECT_GE(j["dims"].get<int>(), 5);
  EXPECT_GT(j["stress"].get<double>(), 0.0);
  ASSERT_EQ(j["poses"].size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const auto& p = j["poses"][i];
    EXPECT_EQ(p["rank"], i + 1);
    EXPECT_NEAR(p["time"].get<double>(), p["frame"].get<int>() * j["frame_time"].get<double>(), 1e-9);
    EXPECT_GE(p["frame"].get<int>(), 1);
  }
  const Result uniform = run("select " + kWalk + " --poses 3 --method uniform --json");
  ASSERT_EQ(uniform.exit_code, 0) << uniform.err;
  EXPECT_TRUE(nlohmann::json::parse(uniform.out)["stress"].is_null());
}

// salient: k interior keys (never the first or last analysis frame), no embedding.
TEST(Cli, SelectSalient) {
  const Result r = run("select " + kWalk + " --method salient --poses 5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "salient");
  EXPECT_EQ(j["dims"], 0);
  EXPECT_TRUE(j["stress"].is_null());
  ASSERT_EQ(j["poses"].size(), 5u);
  for (const auto& p : j["poses"]) {
    EXPECT_GT(p["frame"].get<int>(), 1);  // analysis frames are 1, 5, ..., 341
    EXPECT_LT(p["frame"].get<int>(), 341);
    EXPECT_GT(p["score"].get<double>(), 0.0);
  }
  for (const std::string args : {"--poses 85", "--dims 3", "--prior 100", "--threshold 0.1", "--rate 0 --poses 5000"}) {
    const Result bad = run("select " + kWalk + " --method salient " + args);
    EXPECT_EQ(bad.exit_code, 2) << args;
    EXPECT_EQ(lines(bad.err), 1) << args << ": " << bad.err;
  }
}

TEST(Cli, SelectRefusesRequestsThatCannotBeMet) {
  for (const std::string args :
       {"--poses 0", "--poses 5000", "--method best", "--prior 9999", "--dims 0", "--poses 3 --threshold 0.1"}) {
    const Result r = run("select " + kWalk + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  }
}

// At --rate 1 the walk has 3 analysis frames: 7 poses are refused with one line naming the clip
// and what would work, and both suggestions do.
TEST(Cli, SelectWithMorePosesThanAnalysisFramesSaysWhatWouldWork) {
  const Result r = run("select " + kWalk + " --rate 1 --poses 7");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, kWalk +
                       ": asked for 7 poses but the clip has only 3 analysis frames (at --rate 1); ask for at most 3 "
                       "poses, or use --rate 0 to analyse every file frame (343 frames)\n");
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(run("select " + kWalk + " --rate 1 --poses 3").exit_code, 0);
  EXPECT_EQ(run("select " + kWalk + " --rate 0 --poses 7").exit_code, 0);
}

TEST(Cli, SelectDrawsItsFigures) {
  const fs::path dir = testing::scratch_dir("cli_select_plot");
  const Result r = run("select " + kWalk + " --poses 4 --plot " + (dir / "plot.png").string() + " --sheet " +
                       (dir / "sheet.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string f : {"plot.png", "sheet.png"}) {
    auto in = OIIO::ImageInput::open((dir / f).string());
    ASSERT_TRUE(in) << f;
    EXPECT_GT(in->spec().width, 400) << f;
  }
}

TEST(Cli, EvalScoresAnnotatedMoments) {
  const fs::path dir = testing::scratch_dir("cli_eval");
  std::ofstream(dir / "notes.json") << R"({"tolerance": 0.1, "clips": [{"clip": ")" << kWalk
                                    << R"(", "split": "development", "moments": [{"frame": 77}, {"frame": 210}]}]})";
  const Result r = run("eval " + (dir / "notes.json").string() + " --methods uniform,rmds,salient --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("  salient"), std::string::npos) << "a column for each method";
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find("\n[")));
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["k"], 4);
  for (const std::string m : {"uniform", "rmds", "salient"}) {
    const int hits = j[0]["methods"][m]["hits"].get<int>();
    EXPECT_GE(hits, 0);
    EXPECT_LE(hits, 2);
  }
  EXPECT_EQ(run("eval " + (dir / "missing.json").string()).exit_code, 2);
}

const std::string kSmall = " --width 96 --height 48 --spp 2 --poses 3";

TEST(Cli, RenderWritesThePictureAndTheReportShape) {
  const fs::path dir = testing::scratch_dir("cli_render");
  const Result r = run("render " + kWalk + kSmall + " --style plain --fixed-view -o " + (dir / "walk.png").string() +
                       " --report " + (dir / "walk.json").string() + " --obj " + (dir / "walk.obj").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines(r.out), 1) << "the summary; the view is fixed, so no line says it changed";
  auto in = OIIO::ImageInput::open((dir / "walk.png").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 96);
  EXPECT_EQ(in->spec().nchannels, 3);
  EXPECT_EQ(in->spec().get_string_attribute("synopsis:clip"), kWalk);
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "walk.json"));
  EXPECT_EQ(j["width"], 96);
  EXPECT_EQ(j["height"], 48);
  ASSERT_EQ(j["poses"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& p = j["poses"][static_cast<size_t>(i)];
    EXPECT_EQ(p["rank"], i + 1);
    EXPECT_TRUE(p["frame"].is_number_integer());
    EXPECT_TRUE(p["opacity"].is_number());
    EXPECT_TRUE(p["coverage"].is_number());
    ASSERT_TRUE(p["bbox"].is_array());
    EXPECT_EQ(p["bbox"].size(), 4u);
  }
  EXPECT_TRUE(j["overlap"]["total"].is_number());
  ASSERT_EQ(j["overlap"]["pairs"].size(), 3u);
  EXPECT_EQ(j["overlap"]["pairs"][0].size(), 3u);
  EXPECT_FALSE(j.contains("candidates"));
  const std::string obj = slurp(dir / "walk.obj"), mtl = slurp(dir / "walk.mtl");
  EXPECT_NE(obj.find("usemtl"), std::string::npos);
  EXPECT_NE(mtl.find("newmtl"), std::string::npos);
}

TEST(Cli, TheDefaultStyleSaysWhyAndAWalkIsAStrobeThatReportsEveryCandidatesVerdict) {
  const fs::path dir = testing::scratch_dir("cli_render_strobe");
  const Result r = run("render " + kWalk + kSmall + " -o " + (dir / "walk.png").string() + " --report " +
                       (dir / "walk.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\n  auto strobe: the strobe would show 3 of the 3 poses"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "walk.json"));
  EXPECT_EQ(j["style"], "auto");
  EXPECT_EQ(j["layout_choice"]["chosen"], "strobe");
  EXPECT_EQ(j["layout_choice"]["left_out"], 0);
  ASSERT_EQ(j["candidates"].size(), 3u + 4u);  // --poses 3 and 4 extra candidates
  size_t shown = 0;
  for (const nlohmann::json& c : j["candidates"]) {
    const std::string state = c["state"];
    EXPECT_TRUE(state == "opaque" || state == "ghost" || state == "left out") << state;
    shown += state != "left out";
  }
  EXPECT_EQ(j["poses"].size(), shown);
  EXPECT_EQ(j["overlap"]["pairs"].size(), shown * (shown - 1) / 2);
}

TEST(Cli, TheExpandedStyleReportsItsLayout) {
  const fs::path dir = testing::scratch_dir("cli_render_expanded");
  const Result r = run("render " + kWalk + kSmall + " --style expanded -o " + (dir / "walk.png").string() +
                       " --report " + (dir / "walk.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "walk.json"));
  for (const char* key : {"energy_before", "energy_after", "overlap_before", "overlap_after"})
    EXPECT_TRUE(j["layout"][key].is_number()) << key;
  EXPECT_EQ(j["layout"]["overlap_after"], j["overlap"]["total"]);
}

TEST(Cli, PageStylesWritePngPdfOrSvgAndReportEachPosesPanel) {
  const fs::path dir = testing::scratch_dir("cli_render_pages");
  const std::string strip = "render " + kWalk + " --style strip --poses 3 --width 240 --height 80 --spp 1 ";
  const Result r = run(strip + "-o " + (dir / "strip.png").string() + " --report " + (dir / "strip.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "strip.json"));
  EXPECT_EQ(j["style"], "strip");
  ASSERT_EQ(j["panels"].size(), 3u);
  ASSERT_EQ(j["poses"].size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const nlohmann::json& p = j["poses"][i];
    EXPECT_EQ(p["panel"], i) << "one pose a panel, in time order";
    ASSERT_TRUE(p["ellipse"].is_object());
    EXPECT_EQ(p["ellipse"]["centre"].size(), 2u);
    EXPECT_EQ(p["ellipse"]["axes"].size(), 2u);
    const nlohmann::json& rect = j["panels"][i];
    EXPECT_GE(p["bbox"][0].get<int>(), rect[0].get<int>());
    EXPECT_LE(p["bbox"][2].get<int>(), rect[0].get<int>() + rect[2].get<int>());
  }
  for (const std::string ext : {"pdf", "svg"}) {
    const Result v = run(strip + "-o " + (dir / ("strip." + ext)).string());
    ASSERT_EQ(v.exit_code, 0) << v.err;
  }
  EXPECT_EQ(slurp(dir / "strip.pdf").rfind("%PDF-", 0), 0u);
  EXPECT_NE(slurp(dir / "strip.svg").find("<svg"), std::string::npos);
  for (const std::string args : {"render " + kWalk + " --style panels --layout no-such -o " + (dir / "x.png").string(),
                                 "render " + kWalk + " --style rows --rows 5 3 -o " + (dir / "x.png").string(),
                                 "render " + kWalk + " --style rows --rows 20 40 60 -o " + (dir / "x.png").string(),
                                 "render " + kWalk + " --style comic -o " + (dir / "x.png").string()}) {
    const Result bad = run(args);
    EXPECT_EQ(bad.exit_code, 2) << args;
    EXPECT_EQ(lines(bad.err), 1) << args << ": " << bad.err;
  }
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(Cli, RenderWritesExrWithItsAovs) {
  const fs::path dir = testing::scratch_dir("cli_render_exr");
  const Result r = run("render " + kWalk + kSmall + " -o " + (dir / "walk.exr").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto in = OIIO::ImageInput::open((dir / "walk.exr").string());
  ASSERT_TRUE(in);
  const std::vector<std::string>& names = in->spec().channelnames;
  for (const char* c : {"R", "G", "B", "A", "Z", "id", "rank", "normal.X"})
    EXPECT_NE(std::find(names.begin(), names.end(), c), names.end()) << c;
  EXPECT_FALSE(in->spec().get_string_attribute("synopsis:frames").empty());
  // A single render keeps its alpha for compositing: the background is transparent.
  const int a = static_cast<int>(std::find(names.begin(), names.end(), "A") - names.begin());
  std::vector<float> alpha(static_cast<size_t>(in->spec().width) * in->spec().height);
  ASSERT_TRUE(in->read_image(0, 0, a, a + 1, OIIO::TypeDesc::FLOAT, alpha.data()));
  EXPECT_EQ(*std::min_element(alpha.begin(), alpha.end()), 0.0f);
}

TEST(Cli, RenderRefusesBadRequestsAndWritesNothing) {
  const fs::path dir = testing::scratch_dir("cli_render_bad");
  fs::create_directories(dir / "scenes");
  std::ofstream(dir / "scenes" / "bad.json") << "{\"clip\": \"" << kWalk << "\", \"camera\": {\"fov\": 500}}";
  std::ofstream(dir / "scenes" / "typo.json") << "{\"clip\": \"" << kWalk << "\", \"imgae\": {}}";
  for (const std::string args :
       {"render " + kWalk + " -o " + (dir / "x.jpg").string(), "render " + kWalk + kSmall,
        "render /nonexistent.bvh -o " + (dir / "x.png").string(),
        "render " + kWalk + " --poses 0 -o " + (dir / "x.png").string(),
        "render " + (dir / "scenes" / "bad.json").string() + " -o " + (dir / "x.png").string(),
        "render " + (dir / "scenes" / "typo.json").string() + " -o " + (dir / "x.png").string(),
        "render " + kWalk + " --mesh a.obj -o " + (dir / "x.png").string()}) {
    const Result r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  }
  EXPECT_NE(run("render " + (dir / "scenes" / "bad.json").string() + " -o " + (dir / "x.png").string())
                .err.find("/camera/fov"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  EXPECT_FALSE(fs::exists(dir / "x.jpg"));
}

// --prior as in select: those file frames are picked first (121 is an analysis frame of the walk,
// every 4th file frame from 1, so it is shown as it is), and on a scene it replaces its priors.
TEST(Cli, RenderPicksThePriorFramesFirst) {
  const fs::path dir = testing::scratch_dir("cli_render_prior");
  const Result r = run("render " + kWalk + kSmall + " --style plain --prior 121 -o " + (dir / "walk.png").string() +
                       " --report " + (dir / "walk.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "walk.json"));
  ASSERT_EQ(j["poses"].size(), 3u);
  EXPECT_EQ(j["poses"][0]["rank"], 1);
  EXPECT_EQ(j["poses"][0]["frame"], 121);
  EXPECT_NE(r.out.find("3 key poses (frames [121, "), std::string::npos) << r.out;
  auto in = OIIO::ImageInput::open((dir / "walk.png").string());
  ASSERT_TRUE(in);
  const std::string frames(in->spec().get_string_attribute("synopsis:frames"));
  EXPECT_EQ(frames.rfind("[121, ", 0), 0u) << frames;

  // The scene's two priors are picked first; --prior replaces them (kept, the two would be more
  // priors than the one pose asked for).
  std::ofstream(dir / "scene.json") << R"({"clip": ")" << kWalk
                                    << R"(", "selection": {"priors": [61, 201]}, "style": {"name": "plain"},)"
                                    << R"( "image": {"width": 96, "height": 48, "spp": 1}})";
  const Result scene = run("render " + (dir / "scene.json").string() + " --poses 2 -o " + (dir / "s.png").string());
  ASSERT_EQ(scene.exit_code, 0) << scene.err;
  EXPECT_NE(scene.out.find("2 key poses (frames [61, 201])"), std::string::npos) << scene.out;
  const Result replaced =
      run("render " + (dir / "scene.json").string() + " --poses 1 --prior 121 -o " + (dir / "r.png").string());
  ASSERT_EQ(replaced.exit_code, 0) << replaced.err;
  EXPECT_NE(replaced.out.find("1 key poses (frames [121])"), std::string::npos) << replaced.out;
}

TEST(Cli, RenderRefusesPriorsItCannotHonour) {
  const fs::path dir = testing::scratch_dir("cli_render_bad_prior");
  const std::string out = " -o " + (dir / "x.png").string();
  const Result outside = run("render " + kWalk + kSmall + " --prior 9999" + out);
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_EQ(outside.err, kWalk + ": prior frame 9999 is outside the clip's frames 0..343\n");
  const Result too_many = run("render " + kWalk + kSmall + " --prior 61,121,181,241" + out);
  EXPECT_EQ(too_many.exit_code, 2);
  EXPECT_EQ(too_many.err,
            "4 prior frames (--prior) but the auto style shows 3 poses: give at most 3 prior frames, or more poses "
            "(--poses)\n");
  const Result bad = run("render " + kWalk + kSmall + " --prior 61,x" + out);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(Cli, RenderIsTheSameWithOneThreadOrTwo) {
  const fs::path dir = testing::scratch_dir("cli_render_threads");
  ASSERT_EQ(run("render " + kWalk + kSmall + " --threads 1 -o " + (dir / "one.png").string()).exit_code, 0);
  ASSERT_EQ(run("render " + kWalk + kSmall + " --threads 2 -o " + (dir / "two.png").string()).exit_code, 0);
  EXPECT_EQ(slurp(dir / "one.png"), slurp(dir / "two.png"));
}

}  // namespace
}  // namespace synopsis
