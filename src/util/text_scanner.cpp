#include "util/text_scanner.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "util/error.h"

namespace synopsis {

std::string read_text_file(const std::string& path, Limit size_limit) {
  return read_text_file(path, limit(size_limit), over_limit(size_limit));
}

std::string read_text_file(const std::string& path, std::int64_t max_bytes, const std::string& limit_note) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(path, 0, 0, "no such file");
  if (std::filesystem::is_directory(status)) throw InputError(path, 0, 0, "is a directory, expected a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path, 0, 0, "cannot read the file size");
  if (size > static_cast<std::uintmax_t>(max_bytes))
    throw InputError(path, 0, 0, "file is " + std::to_string(size) + " bytes: " + limit_note);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot open the file for reading");
  std::string text(size, '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<size_t>(in.gcount()) != size) throw InputError(path, 0, 0, "could not read the whole file");
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path, 0, 0, "file is empty");
  size_t odd = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == 0)
      throw InputError(path, 0, 0, "binary data (a NUL byte at offset " + std::to_string(i) + "), expected text");
    if (c < 32 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') ++odd;
  }
  if (odd * 20 > text.size()) throw InputError(path, 0, 0, "binary data, expected text");
  return text;
}

std::optional<double> parse_finite_double(std::string_view s) {
  if (s.empty()) return std::nullopt;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (*begin == '+') {  // from_chars rejects a leading '+', files sometimes have one
    ++begin;
    if (begin != end && *begin == '-') return std::nullopt;
  }
  double value = 0.0;
  const auto result = std::from_chars(begin, end, value, std::chars_format::general);
  if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

TextScanner::TextScanner(std::string file, std::string_view text) : file_(std::move(file)), text_(text) {}

void TextScanner::skip_blanks() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++pos_;
      ++line_;
      line_begin_ = pos_;
      newline_pending_ = true;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else {
      break;
    }
  }
}

Token TextScanner::next() {
  skip_blanks();
  Token t;
  t.line = line_;
  t.column = static_cast<long>(pos_ - line_begin_) + 1;
  const size_t start = pos_;
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') break;
    ++pos_;
  }
  t.text = text_.substr(start, pos_ - start);
  newline_pending_ = false;
  return t;
}

Token TextScanner::peek() {
  const size_t pos = pos_, begin = line_begin_;
  const long line = line_;
  const bool pending = newline_pending_;
  Token t = next();
  pos_ = pos;
  line_begin_ = begin;
  line_ = line;
  newline_pending_ = pending;
  return t;
}

bool TextScanner::at_line_start() {
  const size_t pos = pos_, begin = line_begin_;
  const long line = line_;
  const bool pending = newline_pending_;
  skip_blanks();
  const bool result = newline_pending_ || pos_ >= text_.size();
  pos_ = pos;
  line_begin_ = begin;
  line_ = line;
  newline_pending_ = pending;
  return result;
}

std::string_view TextScanner::rest_of_line() {
  size_t end = text_.find('\n', pos_);
  if (end == std::string_view::npos) end = text_.size();
  std::string_view rest = text_.substr(pos_, end - pos_);
  pos_ = end;
  const size_t first = rest.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const size_t last = rest.find_last_not_of(" \t\r");
  return rest.substr(first, last - first + 1);
}

void TextScanner::fail(const Token& where, const std::string& message) const {
  throw InputError(file_, where.line, where.column, message);
}

void TextScanner::fail_here(const std::string& message) { fail(peek(), message); }

static std::string shown(const Token& t) {
  if (t.at_end()) return "the end of the file";
  std::string s(t.text.substr(0, 40));
  return "'" + s + (t.text.size() > 40 ? "...'" : "'");
}

Token TextScanner::expect(std::string_view keyword) {
  Token t = next();
  if (t.text != keyword) fail(t, "expected '" + std::string(keyword) + "', found " + shown(t));
  return t;
}

Token TextScanner::expect_word(std::string_view what) {
  Token t = next();
  if (t.at_end()) fail(t, "expected " + std::string(what) + ", found the end of the file");
  return t;
}

double TextScanner::expect_number(std::string_view what) {
  Token t = next();
  const auto value = parse_finite_double(t.text);
  if (!value) fail(t, "expected " + std::string(what) + " (a finite number), found " + shown(t));
  return *value;
}

long TextScanner::expect_integer(std::string_view what, long min, long max) {
  Token t = next();
  long value = 0;
  const char* end = t.text.data() + t.text.size();
  const auto result = std::from_chars(t.text.data(), end, value);
  if (t.at_end() || result.ptr != end || result.ec == std::errc::invalid_argument)
    fail(t, "expected " + std::string(what) + " (an integer), found " + shown(t));
  if (result.ec == std::errc::result_out_of_range || value < min || value > max)
    fail(t, "expected " + std::string(what) + " between " + std::to_string(min) + " and " + std::to_string(max) +
                ", found " + shown(t));
  return value;
}

}  // namespace synopsis
