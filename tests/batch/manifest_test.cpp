#include "batch/manifest.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_paths.h"

namespace synopsis {
namespace {

std::vector<BatchEntry> two_entries() {
  BatchEntry ok;
  ok.clip = "walks/a, b.bvh";
  ok.status = EntryStatus::kRendered;
  ok.frames = 344;
  ok.fps = 120;
  ok.ranks = std::vector<int>{77, 210};
  ok.output = "walks/a, b.png";
  ok.seconds = 1.5;
  BatchEntry bad;
  bad.clip = "broken.bvh";
  bad.status = EntryStatus::kError;
  bad.error = "broken.bvh:4: expected \"}\"";
  bad.seconds = 0.25;
  return {ok, bad};
}

TEST(Manifest, JsonHasTheDocumentedKeysInOrderAndNullsForAnError) {
  const std::string text = manifest_json(two_entries());
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  ASSERT_EQ(j.size(), 2u);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j[0].items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"clip", "frames", "fps", "ranks", "output", "seconds", "status", "error"}));
  EXPECT_EQ(j[0]["ranks"], nlohmann::ordered_json({77, 210}));
  EXPECT_EQ(j[0]["status"], "rendered");
  EXPECT_TRUE(j[0]["error"].is_null());
  EXPECT_TRUE(j[1]["frames"].is_null() && j[1]["fps"].is_null() && j[1]["ranks"].is_null() && j[1]["output"].is_null());
  EXPECT_EQ(j[1]["error"], "broken.bvh:4: expected \"}\"");
  EXPECT_EQ(manifest_json({}), "[]\n");
}

TEST(Manifest, CsvQuotesAsRfc4180WithCrlf) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(manifest_csv(two_entries()),
            "clip,frames,fps,ranks,output,seconds,status,error\r\n"
            "\"walks/a, b.bvh\",344,120,\"[77, 210]\",\"walks/a, b.png\",1.5,rendered,\r\n"
            "broken.bvh,,,,,0.25,error,\"broken.bvh:4: expected \"\"}\"\"\"\r\n");
}

TEST(Manifest, WritesBothFilesWithTheShardSuffix) {
  const auto dir = testing::scratch_dir("manifest_write");
  write_manifest(dir, "-1-of-2", two_entries());
  EXPECT_EQ(testing::slurp(dir / "manifest-1-of-2.json"), manifest_json(two_entries()));
  EXPECT_EQ(testing::slurp(dir / "manifest-1-of-2.csv"), manifest_csv(two_entries()));
}

}  // namespace
}  // namespace synopsis
