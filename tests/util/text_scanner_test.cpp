#include "util/text_scanner.h"

#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

using ::testing::HasSubstr;

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TextScanner, TokensCarryLineAndColumnAcrossTabsAndCrlf) {
  TextScanner in("t.txt", "a  bb\r\n\tccc\r\n\r\n  d");
  const Token a = in.next(), bb = in.next(), ccc = in.next(), d = in.next();
  EXPECT_EQ(a.text, "a");
  EXPECT_EQ(a.line, 1);
  EXPECT_EQ(a.column, 1);
  EXPECT_EQ(bb.text, "bb");
  EXPECT_EQ(bb.column, 4);
  EXPECT_EQ(ccc.text, "ccc");  // no '\r' left on the token
  EXPECT_EQ(ccc.line, 2);
  EXPECT_EQ(ccc.column, 2);
  EXPECT_EQ(d.text, "d");
  EXPECT_EQ(d.line, 4);
  EXPECT_EQ(d.column, 3);
  EXPECT_TRUE(in.next().at_end());
  EXPECT_TRUE(in.next().at_end());
}

TEST(TextScanner, PeekDoesNotConsume) {
  TextScanner in("t.txt", "x\ny");
  EXPECT_EQ(in.peek().text, "x");
  EXPECT_EQ(in.next().text, "x");
  EXPECT_EQ(in.line(), 1);
  const Token y = in.peek();
  EXPECT_EQ(y.text, "y");
  EXPECT_EQ(y.line, 2);
  EXPECT_EQ(in.line(), 1);
  EXPECT_EQ(in.next().text, "y");
}

TEST(TextScanner, AtLineStartTellsWhetherTheNextTokenIsOnANewLine) {
  TextScanner in("t.txt", "a b\n  c");
  EXPECT_TRUE(in.at_line_start());
  in.next();
  EXPECT_FALSE(in.at_line_start());
  in.next();
  EXPECT_TRUE(in.at_line_start());
  in.next();
  EXPECT_TRUE(in.at_line_start());  // at the end of the input
}

TEST(TextScanner, RestOfLineIsTrimmed) {
  TextScanner in("t.txt", "name  left upper arm \t\r\nnext");
  in.next();
  EXPECT_EQ(in.rest_of_line(), "left upper arm");
  EXPECT_EQ(in.next().text, "next");
}

TEST(TextScanner, ExpectNamesFileLineColumnAndWhatWasExpected) {
  TextScanner in("walk.bvh", "HIERARCHY\n  ROOOT Hips");
  in.expect("HIERARCHY");
  EXPECT_EQ(error_of([&] { in.expect("ROOT"); }), "walk.bvh:2:3: expected 'ROOT', found 'ROOOT'");
  TextScanner at_end("walk.bvh", "HIERARCHY");
  at_end.next();
  EXPECT_THAT(error_of([&] { at_end.expect_word("a joint name"); }),
              HasSubstr("expected a joint name, found the end of the file"));
}

TEST(TextScanner, LongTokensAreShortenedInMessages) {
  const std::string text(100, 'x');
  TextScanner in("t.txt", text);
  const std::string message = error_of([&] { in.expect("y"); });
  EXPECT_THAT(message, HasSubstr("found '" + std::string(40, 'x') + "...'"));
  EXPECT_LT(message.size(), 80u);
}

TEST(ParseFiniteDouble, AcceptsTheNumberFormsFoundInMocapFiles) {
  EXPECT_EQ(parse_finite_double("1.5"), 1.5);
  EXPECT_EQ(parse_finite_double("+1.5"), 1.5);
  EXPECT_EQ(parse_finite_double("-0.25"), -0.25);
  EXPECT_EQ(parse_finite_double(".0083333"), 0.0083333);
  EXPECT_EQ(parse_finite_double("-.5"), -0.5);
  EXPECT_EQ(parse_finite_double("1e3"), 1000.0);
  EXPECT_EQ(parse_finite_double("2.5E-1"), 0.25);
  EXPECT_EQ(parse_finite_double("7"), 7.0);
}

TEST(ParseFiniteDouble, RefusesEverythingElse) {
  for (const char* bad : {"",     "nan", "NaN", "-nan", "inf", "-inf", "+inf", "infinity", "1e999", "-1e999", "abc",
                          "1.5x", "1,5", " 1",  "1 ",   "+",   "-",    "+-1",  "++1",      "0x10",  "1e"})
    EXPECT_EQ(parse_finite_double(bad), std::nullopt) << "'" << bad << "'";
}

TEST(TextScanner, ExpectNumberRefusesNonFiniteValues) {
  TextScanner in("t.txt", "1.25 nan");
  EXPECT_EQ(in.expect_number("x"), 1.25);
  EXPECT_EQ(error_of([&] { in.expect_number("the x of OFFSET"); }),
            "t.txt:1:6: expected the x of OFFSET (a finite number), found 'nan'");
}

TEST(TextScanner, ExpectIntegerChecksFormAndRange) {
  TextScanner in("t.txt", "5 6 1.5 -1 99999999999999999999 x");
  EXPECT_EQ(in.expect_integer("a count", 0, 10), 5);
  EXPECT_EQ(error_of([&] { in.expect_integer("a count", 0, 5); }),
            "t.txt:1:3: expected a count between 0 and 5, found '6'");
  EXPECT_EQ(error_of([&] { in.expect_integer("a count", 0, 5); }),
            "t.txt:1:5: expected a count (an integer), found '1.5'");
  EXPECT_THAT(error_of([&] { in.expect_integer("a count", 0, 5); }), HasSubstr("between 0 and 5, found '-1'"));
  EXPECT_THAT(error_of([&] { in.expect_integer("a count", 0, 5); }), HasSubstr("between 0 and 5, found '9999"));
  EXPECT_THAT(error_of([&] { in.expect_integer("a count", 0, 5); }), HasSubstr("(an integer), found 'x'"));
  EXPECT_THAT(error_of([&] { in.expect_integer("a count", 0, 5); }), HasSubstr("found the end of the file"));
}

class ReadTextFile : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::filesystem::path dir_ = testing::scratch_dir("read_text_file");
};

TEST_F(ReadTextFile, ReturnsTheWholeFile) {
  const std::string text = "HIERARCHY\r\nROOT a\n";
  EXPECT_EQ(read_text_file(write("ok.txt", text)), text);
}

TEST_F(ReadTextFile, RefusesMissingEmptyBinaryAndOversizedFiles) {
  const std::string missing = (dir_ / "missing.bvh").string();
  EXPECT_EQ(error_of([&] { read_text_file(missing); }), missing + ": no such file");
  EXPECT_THAT(error_of([&] { read_text_file(dir_.string()); }), HasSubstr("is a directory"));
  const std::string empty = write("empty.bvh", "");
  EXPECT_EQ(error_of([&] { read_text_file(empty); }), empty + ": file is empty");
  EXPECT_THAT(error_of([&] { read_text_file(write("blank.bvh", " \r\n\t\n")); }), HasSubstr("file is empty"));
  EXPECT_THAT(error_of([&] { read_text_file(write("nul.bvh", std::string("HIER\0ARCHY", 10))); }),
              HasSubstr("binary data (a NUL byte at offset 4)"));
  EXPECT_THAT(error_of([&] { read_text_file(write("ctrl.bvh", "ab\x01\x02\x03\x04")); }), HasSubstr("binary data"));
  EXPECT_THAT(error_of([&] { read_text_file(write("big.bvh", std::string(100, 'a')), 99, "the limit is 99"); }),
              HasSubstr("file is 100 bytes: the limit is 99"));
}

}  // namespace
}  // namespace synopsis
