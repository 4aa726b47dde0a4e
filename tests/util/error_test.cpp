#include "util/error.h"

#include <gtest/gtest.h>

#include <string>

namespace synopsis {
namespace {

TEST(InputErrorMessage, IsAlwaysOneShortLine) {
  const InputError e("walk.bvh", 3, 7, "joint 'Hip\ns' \x01 is odd");
  EXPECT_STREQ(e.what(), "walk.bvh:3:7: joint 'Hip?s' ? is odd");
  const InputError long_one(std::string(5000, 'x'));
  EXPECT_EQ(std::string(long_one.what()).size(), InputError::kMaxMessage);
  EXPECT_EQ(std::string(long_one.what()).substr(InputError::kMaxMessage - 3), "...");
  // A cut never splits a UTF-8 character.
  const InputError accents(std::string(InputError::kMaxMessage - 4, 'x') + "\u00e9\u00e9\u00e9");
  const std::string text = accents.what();
  EXPECT_EQ(text, std::string(InputError::kMaxMessage - 4, 'x') + "...");
}

}  // namespace
}  // namespace synopsis
