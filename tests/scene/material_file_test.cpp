#include "scene/material_file.h"

#include <cmath>
#include <gtest/gtest.h>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_material_file("m.txt", text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(MaterialFile, TheShippedFileIsTheBuiltInDefault) {
  const MaterialLibrary file = read_material_file(testing::source_path("materials/default.txt"));
  const MaterialLibrary& built_in = default_materials();
  ASSERT_EQ(file.blocks().size(), built_in.blocks().size());
  for (int rank = 1; rank <= 12; ++rank) {
    const RankLook a = file.look(rank), b = built_in.look(rank);
    EXPECT_EQ(a.material, b.material);
    EXPECT_EQ(a.colour, b.colour);
    EXPECT_EQ(a.opacity, b.opacity);
  }
}

TEST(MaterialFile, RanksPickTheirBlockAndFadeProgressively) {
  const MaterialLibrary& m = default_materials();
  EXPECT_EQ(m.look(1).material, "hero");
  EXPECT_EQ(m.look(1).opacity, 1.0f);
  EXPECT_EQ(m.look(2).material, "second");
  EXPECT_EQ(m.look(3).material, "second");
  EXPECT_EQ(m.look(4).material, "ghost");
  EXPECT_EQ(m.look(40).material, "ghost");
  float previous = 2.0f;
  for (int rank = 1; rank <= 30; ++rank) {
    const float o = m.look(rank).opacity;
    EXPECT_LE(o, previous) << rank;  // later ranks never more opaque
    EXPECT_GE(o, 0.1f) << rank;
    previous = o;
  }
  EXPECT_FLOAT_EQ(m.look(3).opacity, 0.85f * 0.9f);
  EXPECT_FLOAT_EQ(m.look(5).opacity, 0.6f * 0.85f);
}

TEST(MaterialFile, ColoursAreReadAsSrgbAndStoredLinear) {
  const MaterialLibrary m = parse_material_file("m.txt",
                                                "material a  # comment\n ranks 1\n colour #ff8000 # orange\n"
                                                "material b\n ranks 2-\n colour 0.5 0.5 0.5\n");
  EXPECT_FLOAT_EQ(m.look(1).colour.x(), 1.0f);
  EXPECT_NEAR(m.look(1).colour.y(), 0.2158605f, 1e-6);  // sRGB 128/255
  EXPECT_FLOAT_EQ(m.look(1).colour.z(), 0.0f);
  EXPECT_NEAR(m.look(2).colour.x(), 0.2140411f, 1e-6);  // sRGB 0.5
}

TEST(MaterialFile, ABoundedLastBlockCoversTheRanksAfterIt) {
  const MaterialLibrary m = parse_material_file("m.txt", "material a\nranks 1-2\nopacity 0.5\nfade 0.5\n");
  EXPECT_EQ(m.look(9).material, "a");
  EXPECT_FLOAT_EQ(m.look(2).opacity, 0.25f);
  EXPECT_FLOAT_EQ(m.look(9).opacity, 0.25f);  // past the block, the look of its last rank
}

TEST(MaterialFile, BadFilesNameTheLineAndWhatWasExpected) {
  EXPECT_EQ(error_of(""), "m.txt: expected at least one 'material NAME' block");
  EXPECT_EQ(error_of("ranks 1\n"), "m.txt:1:1: expected 'material NAME' before 'ranks'");
  EXPECT_EQ(error_of("material a\n ranks 1\n shine 3\n"),
            "m.txt:3:2: expected one of material, ranks, colour, roughness, rim, outline, opacity, fade, desaturation; "
            "found 'shine'");
  EXPECT_EQ(error_of("material a\n ranks 1\n opacity 1.5\n"),
            "m.txt:3:10: expected an opacity in [0.00, 1.00], found '1.5'");
  EXPECT_EQ(error_of("material a\n ranks 1\n colour #12345\n"), "m.txt:3:9: expected a colour #RRGGBB, found '#12345'");
  EXPECT_EQ(error_of("material a\n ranks 1\n colour #12345g\n"),
            "m.txt:3:9: expected a colour #RRGGBB, found '#12345g'");
  EXPECT_EQ(error_of("material a\n ranks 0\n"),
            "m.txt:2:8: expected a rank range (N, N-M or N-) with ranks >= 1, found '0'");
  EXPECT_EQ(error_of("material a\n ranks 3-2\n"),
            "m.txt:2:8: expected a rank range (N, N-M or N-) with ranks >= 1, found '3-2'");
  EXPECT_EQ(error_of("material a\n ranks x\n"),
            "m.txt:2:8: expected a rank range (N, N-M or N-) with ranks >= 1, found 'x'");
  EXPECT_EQ(error_of("material a\n roughness 0.2\n"), "m.txt:1: material 'a' has no 'ranks' line");
  EXPECT_EQ(error_of("material a\n ranks 2-\n"), "m.txt:1: material 'a' starts at rank 2; expected rank 1");
  EXPECT_EQ(error_of("material a\n ranks 1-3\nmaterial b\n ranks 3-\n"),
            "m.txt:3: material 'b' starts at rank 3, which an earlier block already covers; expected rank 4");
  EXPECT_EQ(error_of("material a\n ranks 1-\nmaterial b\n ranks 5-\n"),
            "m.txt:3: material 'b': ranks already covered by 'a' (1-)");
  EXPECT_EQ(error_of("material a\n ranks 1\nmaterial a\n"), "m.txt:3:10: material 'a' is defined twice");
  EXPECT_EQ(error_of("material a\n ranks 1 2\n"), "m.txt:2:10: expected the end of the line, found '2'");
}

TEST(MaterialFile, AMissingFileIsAnInputError) {
  EXPECT_THROW(read_material_file("/nonexistent/materials.txt"), InputError);
}

}  // namespace
}  // namespace synopsis
