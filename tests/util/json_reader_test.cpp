#include "util/json_reader.h"

#include <functional>
#include <gtest/gtest.h>
#include <map>

#include "util/error.h"

namespace synopsis {
namespace {

std::string json_error(const std::string& text, const std::function<void(const JsonObject&)>& read) {
  try {
    const JsonReader reader("f.json", text);
    const JsonObject root = reader.root();
    read(root);
    root.reject_unknown_keys();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(JsonReader, KeysInMessagesAreEscapedPointerTokens) {
  const auto nothing = [](const JsonObject&) {};
  EXPECT_EQ(json_error(R"({"a/b~c": 1})", nothing), "f.json: /a~1b~0c: unknown key");
  EXPECT_EQ(json_error("{\"line\\nbreak\": 1}", nothing), "f.json: /line?break: unknown key");
  EXPECT_EQ(json_error("{\"" + std::string(100, 'k') + "\": 1}", nothing),
            "f.json: /" + std::string(40, 'k') + "...: unknown key");
}

// Found by fuzzing: nlohmann reports a number overflow as out_of_range, not parse_error.
TEST(JsonReader, ANumberNoDoubleHoldsIsAnInputErrorWithItsPlace) {
  const auto nothing = [](const JsonObject&) {};
  EXPECT_EQ(json_error("{\n  \"a\": 1e400}", nothing),
            "f.json:2:8: not valid JSON: number overflow parsing '1e400' (a number no double holds)");
}

TEST(JsonReader, WholeNumbersNeverWrapIntoRange) {
  const auto read = [](const JsonObject& o) { o.integer("n", 0, -5, 5); };
  EXPECT_EQ(json_error(R"({"n": 18446744073709551615})", read), "f.json: /n: expected a whole number in [-5, 5]");
  EXPECT_EQ(json_error(R"({"n": -6})", read), "f.json: /n: expected a whole number in [-5, 5]");
  EXPECT_EQ(json_error(R"({"n": 2.5})", read), "f.json: /n: expected a whole number in [-5, 5]");
  EXPECT_EQ(json_error(R"({"n": -5})", read), "<no error>");
}

TEST(JsonReader, StringMapsAndLists) {
  std::map<std::string, std::string> map;
  std::vector<std::string> list;
  const auto read = [&](const JsonObject& o) {
    map = o.string_map("m");
    list = o.strings("l");
  };
  EXPECT_EQ(json_error(R"({"m": {"a": "x", "b": "y"}, "l": ["p", "q"]})", read), "<no error>");
  EXPECT_EQ(map, (std::map<std::string, std::string>{{"a", "x"}, {"b", "y"}}));
  EXPECT_EQ(list, (std::vector<std::string>{"p", "q"}));
  EXPECT_EQ(json_error(R"({"m": {"a": 3}})", read), "f.json: /m/a: expected a non-empty string");
  EXPECT_EQ(json_error(R"({"m": [1]})", read), "f.json: /m: expected an object of name -> name (strings)");
  EXPECT_EQ(json_error(R"({"l": ["p", ""]})", read), "f.json: /l: expected an array of non-empty strings");
}

}  // namespace
}  // namespace synopsis
