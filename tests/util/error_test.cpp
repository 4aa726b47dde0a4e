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

namespace synopsis {
namespace {

TEST(Checks, CheckEqSaysBothValues) {
  const int joints = 3;
  const size_t positions = 4;
  try {
    SYNOPSIS_CHECK_EQ(static_cast<size_t>(joints), positions);
    FAIL() << "no throw";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("error_test.cpp:"), std::string::npos) << what;
    EXPECT_NE(what.find("static_cast<size_t>(joints) == positions (3 vs 4)"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(SYNOPSIS_CHECK_EQ(joints + 1, 4));
}

TEST(Checks, DebugChecksRunOnlyWithoutNdebug) {
#ifdef NDEBUG
  EXPECT_NO_THROW(SYNOPSIS_DCHECK(false));
#else
  EXPECT_THROW(SYNOPSIS_DCHECK(false), InternalError);
#endif
}

}  // namespace
}  // namespace synopsis
