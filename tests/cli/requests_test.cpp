// No request silently ignored: every `render` flag with every style is either honoured (the
// output changes as the flag says) or refused (exit 2, one line, nothing written). The table
// below is the contract; a style or flag added later gets a row or a column here.
#include <OpenImageIO/imageio.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/run_binary.h"
#include "test_paths.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

enum class Verdict { kHonoured, kRefused, kAlreadyOn };

struct Rendered {
  int exit_code = -1;
  std::string err, png, report, obj;
  int width = 0, height = 0, channels = 0;
};

// The clip each style is tried on: the walk, and for the segments a walk whose path winds.
std::string clip_for(const std::string& style) {
  return testing::test_mocap(style == "segments" ? "cmu_09_12_navigate_walk_forward_backward_sideways.bvh"
                                                 : "cmu_02_01_walk.bvh");
}

// One render into a fresh folder: the picture, its report and, with --obj, the meshes.
Rendered render(const std::string& style, const std::string& args, const std::string& tag) {
  const fs::path dir = testing::scratch_dir("requests_" + tag);
  const std::string out = (dir / "p.png").string(), report = (dir / "p.json").string(), obj = (dir / "p.obj").string();
  const std::string extra = args.find("--obj") != std::string::npos ? " " + obj : "";
  const testing::RunResult r = testing::run_synopsis(
      "render " + clip_for(style) + " -o " + out + " --report " + report + " " + args + extra, "requests_run_" + tag);
  Rendered run;
  run.exit_code = r.exit_code;
  run.err = r.err;
  run.png = testing::slurp(out);
  run.report = testing::slurp(report);
  run.obj = testing::slurp(obj);
  if (auto in = OIIO::ImageInput::open(out)) {
    run.width = in->spec().width;
    run.height = in->spec().height;
    run.channels = in->spec().nchannels;
  }
  return run;
}

nlohmann::json report_of(const Rendered& r) {
  return r.report.empty() ? nlohmann::json() : nlohmann::json::parse(r.report);
}

// Small pictures, one sample: each style's base request, less what `flag` sets itself.
std::string base(const std::string& style, const std::string& flag = "") {
  const std::map<std::string, std::pair<int, int>> sizes = {
      {"strip", {360, 120}}, {"rows", {480, 240}}, {"panels", {320, 240}}, {"segments", {320, 180}}};
  const auto it = sizes.find(style);
  const auto [w, h] = it != sizes.end() ? it->second : std::pair<int, int>{160, 90};
  std::string args = "--style " + style;
  for (const auto& [key, value] : {std::pair<std::string, int>{"--spp", 1}, {"--width", w}, {"--height", h}})
    if (flag.find(key) == std::string::npos) args += " " + key + " " + std::to_string(value);
  return args;
}

struct Flag {
  std::string name, args;
  // Expected verdict for a style, and how "honoured" shows besides the picture's bytes changing.
  std::function<Verdict(const std::string&)> verdict;
  std::function<void(const Rendered& base, const Rendered& with, const std::string& style)> honoured;
};

const std::vector<std::string> kStyles = {"auto",  "strobe", "plain",  "expanded", "thumbnail",
                                          "strip", "rows",   "panels", "segments"};

Verdict always(const std::string&) { return Verdict::kHonoured; }

std::vector<Flag> flags() {
  const auto none = [](const Rendered&, const Rendered&, const std::string&) {};
  const auto fixed_count = [](const std::string& s) {
    return s == "rows" || s == "panels" ? Verdict::kRefused : Verdict::kHonoured;
  };
  return {
      {"poses", "--poses 2", fixed_count,
       [](const Rendered&, const Rendered& with, const std::string& style) {
         const nlohmann::json j = report_of(with);
         if (style == "strobe" || style == "auto")
           EXPECT_EQ(j["candidates"].size(), 2u + 4u) << "2 asked for, 4 extra candidates";
         else if (style == "thumbnail") EXPECT_LE(j["poses"].size(), 2u);
         else if (style != "segments") EXPECT_EQ(j["poses"].size(), 2u);
       }},
      {"poses_as_fixed", "--poses 4",
       [](const std::string& s) { return s == "rows" ? Verdict::kRefused : Verdict::kHonoured; }, none},
      {"width", "--width 200", always,
       [](const Rendered&, const Rendered& with, const std::string&) { EXPECT_EQ(with.width, 200); }},
      {"height", "--height 150", always,
       [](const Rendered&, const Rendered& with, const std::string&) { EXPECT_EQ(with.height, 150); }},
      {"spp", "--spp 2", always,
       [](const Rendered&, const Rendered& with, const std::string&) { EXPECT_EQ(report_of(with)["spp"], 2); }},
      {"seed", "--seed 7", always, none},
      {"no-outline", "--no-outline", always, none},
      {"alpha", "--alpha", always,
       [](const Rendered&, const Rendered& with, const std::string&) { EXPECT_EQ(with.channels, 4); }},
      {"trajectory", "--trajectory",
       [](const std::string& s) { return s == "segments" ? Verdict::kAlreadyOn : Verdict::kHonoured; }, none},
      {"arrow", "--arrow",
       [](const std::string& s) { return s == "segments" ? Verdict::kAlreadyOn : Verdict::kHonoured; }, none},
      {"method", "--method uniform", always,
       [](const Rendered&, const Rendered& with, const std::string&) {
         EXPECT_EQ(report_of(with)["method"], "uniform");
       }},
      {"layout", "--layout strip-4",
       [](const std::string& s) { return s == "panels" ? Verdict::kHonoured : Verdict::kRefused; },
       [](const Rendered&, const Rendered& with, const std::string&) {
         EXPECT_EQ(report_of(with)["panels"].size(), 4u);
       }},
      {"rows", "--rows 2 3", [](const std::string& s) { return s == "rows" ? Verdict::kHonoured : Verdict::kRefused; },
       [](const Rendered&, const Rendered& with, const std::string&) {
         EXPECT_EQ(report_of(with)["panels"].size(), 2u + 3u)
             << "two rows of three columns, the first row's third empty";
       }},
      {"segments", "--segments 1",
       [](const std::string& s) { return s == "segments" ? Verdict::kHonoured : Verdict::kRefused; },
       [](const Rendered& plain, const Rendered& with, const std::string&) {
         EXPECT_EQ(report_of(with)["segments"].size(), 1u);
         EXPECT_GT(report_of(plain)["segments"].size(), 1u);
       }},
      {"mesh",
       "--mesh " + testing::source_path("scenes/meshes/makehuman_hm08_body_apose.obj") + " --rig-map " +
           testing::source_path("scenes/rigs/makehuman_cmu.json"),
       always, none},
      // 121 is an analysis frame of both clips (every 4th file frame from 1), so it is shown as it is.
      {"prior", "--prior 121", always,
       [](const Rendered& plain, const Rendered& with, const std::string&) {
         const auto rank_one_at = [](const nlohmann::json& report, int frame) {
           for (const nlohmann::json& p : report["poses"])
             if (p["rank"] == 1 && p["frame"] == frame) return true;
           return false;
         };
         EXPECT_FALSE(rank_one_at(report_of(plain), 121)) << "picked without asking";
         EXPECT_TRUE(rank_one_at(report_of(with), 121)) << with.report;
       }},
      // The walk is best seen from the side, so the picture may not change: the report shows it.
      {"fixed-view", "--fixed-view",
       [](const std::string& s) {
         return s == "auto" || s == "strobe" || s == "plain" || s == "thumbnail" ? Verdict::kHonoured
                                                                                 : Verdict::kRefused;
       },
       [](const Rendered& plain, const Rendered& with, const std::string&) {
         EXPECT_EQ(report_of(plain)["views"].size(), 12u) << "views tried without the flag";
         EXPECT_TRUE(report_of(with)["views"].is_null()) << "none with it";
       }},
      {"obj", "--obj", always,
       [](const Rendered&, const Rendered& with, const std::string&) {
         EXPECT_NE(with.obj.find("\nv "), std::string::npos) << "a mesh written";
       }},
  };
}

void walk_style(const std::string& style) {
  const Rendered plain = render(style, base(style), style + "_base");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_FALSE(plain.png.empty());
  for (const Flag& f : flags()) {
    SCOPED_TRACE(style + " " + f.args);
    const Rendered with = render(style, base(style, f.args) + " " + f.args, style + "_" + f.name);
    switch (f.verdict(style)) {
      case Verdict::kRefused:
        EXPECT_EQ(with.exit_code, 2) << "honoured, but the table says refused";
        EXPECT_EQ(testing::line_count(with.err), 1) << with.err;
        EXPECT_TRUE(with.png.empty() && with.report.empty()) << "nothing written";
        break;
      case Verdict::kAlreadyOn:
        ASSERT_EQ(with.exit_code, 0) << with.err;
        EXPECT_TRUE(with.png == plain.png) << "the style always draws it";
        break;
      case Verdict::kHonoured:
        ASSERT_EQ(with.exit_code, 0) << with.err;
        if (f.name != "obj" && f.name != "poses_as_fixed" && f.name != "fixed-view")
          EXPECT_TRUE(with.png != plain.png) << "the picture did not change: the request was dropped";
        f.honoured(plain, with, style);
        break;
    }
  }
}

TEST(Requests, Auto) { walk_style("auto"); }
TEST(Requests, Strobe) { walk_style("strobe"); }
TEST(Requests, Plain) { walk_style("plain"); }
TEST(Requests, Expanded) { walk_style("expanded"); }
TEST(Requests, Thumbnail) { walk_style("thumbnail"); }
TEST(Requests, Strip) { walk_style("strip"); }
TEST(Requests, Rows) { walk_style("rows"); }
TEST(Requests, Panels) { walk_style("panels"); }
TEST(Requests, Segments) { walk_style("segments"); }

// Priors a style cannot honour are refused in every style, with one line saying what would work:
// a frame outside the clip, more priors than the style shows poses, a method without priors.
TEST(Requests, PriorsThatCannotBeMetAreRefused) {
  const std::map<std::string, std::string> too_many = {
      {"auto", "--poses 2 --prior 61,121,181"},  {"strobe", "--poses 2 --prior 61,121,181"},
      {"plain", "--poses 2 --prior 61,121,181"}, {"expanded", "--poses 2 --prior 61,121,181"},
      {"thumbnail", "--poses 1 --prior 61,121"}, {"strip", "--poses 2 --prior 61,121,181"},
      {"rows", "--rows 1 2 --prior 61,121,181"}, {"panels", "--prior 61,121,181,241,301"},  // grid-2x2: 4 panels
      {"segments", "--poses 1 --prior 61,121"}};                                            // both in the first part
  for (const std::string& style : kStyles) {
    SCOPED_TRACE(style);
    for (const std::string& args :
         {std::string("--prior 9999"), too_many.at(style), std::string("--method uniform --prior 121")}) {
      SCOPED_TRACE(args);
      const Rendered r = render(style, base(style) + " " + args, style + "_bad_prior");
      EXPECT_EQ(r.exit_code, 2);
      EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
      EXPECT_TRUE(r.png.empty() && r.report.empty()) << "nothing written";
      if (args == "--prior 9999")
        EXPECT_NE(r.err.find(".bvh: prior frame 9999 is outside the clip's frames 0.."), std::string::npos) << r.err;
      else if (args.find("uniform") != std::string::npos)
        EXPECT_NE(r.err.find("so priors does not apply"), std::string::npos) << r.err;
      else EXPECT_NE(r.err.find("prior frames (--prior) but"), std::string::npos) << r.err;
    }
  }
  EXPECT_NE(render("rows", base("rows") + " " + too_many.at("rows"), "rows_prior_text")
                .err.find("3 prior frames (--prior) but the rows style shows 2 poses: give at most 2 prior frames, or "
                          "a larger last row (--rows)"),
            std::string::npos);
  EXPECT_NE(render("segments", base("segments") + " " + too_many.at("segments"), "segments_prior_text")
                .err.find("segments: part 1 (frames 0.."),
            std::string::npos);
}

// The analysis and selection flags work in every style alike; one style shows they are read.
TEST(Requests, AnalysisFlagsChangeThePicks) {
  const Rendered plain = render("plain", base("plain"), "analysis_base");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  for (const std::string args :
       {"--rate 15", "--no-smooth", "--loess-bandwidth 0.3", "--loess-degree 1", "--scale 2"}) {
    const Rendered with = render("plain", base("plain") + " " + args, "analysis");
    ASSERT_EQ(with.exit_code, 0) << args << ": " << with.err;
    EXPECT_NE(with.report, plain.report) << args << " changed nothing";
  }
}

// Settings a method does not use are refused in render as in select.
TEST(Requests, MethodSettingsTheMethodDoesNotUseAreRefused) {
  const fs::path dir = testing::scratch_dir("requests_method");
  const std::string scene = (dir / "s.json").string();
  std::ofstream(scene)
      << R"({"clip": ")" << testing::test_mocap("cmu_02_01_walk.bvh")
      << R"(", "selection": {"method": "uniform", "dims": 4}, "image": {"width": 64, "height": 36, "spp": 1}})";
  const testing::RunResult r =
      testing::run_synopsis("render " + scene + " -o " + (dir / "p.png").string(), "requests_method_run");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("method 'uniform' reduces no dimensions, so dims does not apply"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "p.png"));
  const testing::RunResult s = testing::run_synopsis(
      "select " + testing::test_mocap("cmu_02_01_walk.bvh") + " --method simplify --prior 120", "requests_select");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(
      s.err.find("method 'simplify' is a baseline without the paper's selection (Eq. 6-8), so priors does not apply"),
      std::string::npos)
      << s.err;
}

}  // namespace
}  // namespace synopsis
