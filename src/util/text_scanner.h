// text_scanner.h — the shared reading layer of the text formats (mocap, materials, settings).
//
// Mocap formats are line-oriented text with whitespace-separated tokens. TextScanner walks a whole
// file one token at a time, remembering line and column, so every parser error can say exactly where
// it happened. It accepts LF and CRLF, tabs and runs of blanks, and refuses binary data up front.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "util/limits.h"

namespace synopsis {

// Reads a whole file for a parser. Throws InputError when the file is missing, unreadable, larger
// than the size limit (limits.h: kFileBytes for clips and meshes, kSettingsBytes for settings),
// empty, or not text (a NUL byte, or mostly non-printable bytes).
std::string read_text_file(const std::string& path, Limit size_limit = Limit::kFileBytes);
// The same with an explicit byte limit.
std::string read_text_file(const std::string& path, std::int64_t max_bytes, const std::string& limit_note);

struct Token {
  std::string_view text;  // empty at the end of the input
  long line = 0;          // 1-based
  long column = 0;        // 1-based
  bool at_end() const { return text.empty(); }
};

class TextScanner {
 public:
  // `file` is only used in messages; `text` must outlive the scanner.
  TextScanner(std::string file, std::string_view text);

  // The next token (empty at the end of input). A token never spans lines.
  Token next();
  // The next token without consuming it.
  Token peek();
  // The rest of the current line after the last token read, trimmed (for names with spaces).
  std::string_view rest_of_line();
  // Whether the next token starts a new line (or the input ends).
  bool at_line_start();

  // Typed reads: each throws InputError "file:line:col: expected <what>, found '<token>'".
  Token expect(std::string_view keyword);       // case-sensitive keyword
  Token expect_word(std::string_view what);     // any token
  double expect_number(std::string_view what);  // finite double (no NaN/Inf)
  long expect_integer(std::string_view what, long min, long max);

  [[noreturn]] void fail(const Token& where, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message);
  const std::string& file() const { return file_; }
  long line() const { return line_; }

 private:
  void skip_blanks();
  std::string file_;
  std::string_view text_;
  size_t pos_ = 0;
  long line_ = 1;
  size_t line_begin_ = 0;
  bool newline_pending_ = true;
};

// Parses a finite double from the whole of `s` (locale-independent). nullopt on anything else,
// including "nan", "inf" and out-of-range values.
std::optional<double> parse_finite_double(std::string_view s);

}  // namespace synopsis
