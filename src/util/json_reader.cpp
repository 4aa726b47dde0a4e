#include "util/json_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "util/error.h"
#include "util/text_scanner.h"

namespace synopsis {

namespace {

std::string shown(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// A key as a JSON Pointer token ('~' -> "~0", '/' -> "~1"), printable and short.
std::string pointer_token(const std::string& key) {
  std::string out;
  for (size_t i = 0; i < key.size(); ++i) {
    if (out.size() >= 40) return out + "...";
    const auto c = static_cast<unsigned char>(key[i]);
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c < 32 || c == 127 ? '?' : static_cast<char>(c);
  }
  return out;
}

// A whole number in [low, high]; an unsigned value beyond INT64_MAX must not wrap into range.
bool whole_in(const nlohmann::json& v, int low, int high) {
  if (v.is_number_unsigned()) {
    const std::uint64_t u = v.get<std::uint64_t>();
    return high >= 0 && u <= static_cast<std::uint64_t>(high) && static_cast<std::int64_t>(u) >= low;
  }
  return v.is_number_integer() && v.get<std::int64_t>() >= low && v.get<std::int64_t>() <= high;
}

// Line and column (1-based) of a byte offset.
std::pair<long, long> place(const std::string& text, size_t offset) {
  long line = 1, column = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return {line, column};
}

}  // namespace

JsonReader::JsonReader(const std::string& path) : JsonReader(path, read_text_file(path, Limit::kSettingsBytes)) {}

JsonReader::JsonReader(const std::string& file, const std::string& text) : file_(file) {
  const auto reason = [](const std::string& what) {
    const size_t colon = what.rfind(": ");
    return colon == std::string::npos ? what : what.substr(colon + 2);
  };
  try {
    doc_ = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const auto [line, column] = place(text, e.byte > 0 ? e.byte - 1 : 0);
    throw InputError(file, line, column, "not valid JSON: " + reason(e.what()));
  } catch (const nlohmann::json::exception& e) {
    // "number overflow parsing '1e400'": a number no double holds. The error has no offset; the
    // quoted literal's first place in the text is where it is.
    const std::string what = e.what();
    const size_t open = what.find('\''), close = what.rfind('\'');
    const size_t at = open < close ? text.find(what.substr(open + 1, close - open - 1)) : std::string::npos;
    const auto [line, column] = at == std::string::npos ? std::pair<long, long>{0, 0} : place(text, at);
    const size_t bracket = what.find("] ");
    throw InputError(file, line, column,
                     "not valid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)) +
                         " (a number no double holds)");
  }
  if (!doc_.is_object()) throw InputError(file, 0, 0, "expected a JSON object { ... } at the top");
}

JsonObject::JsonObject(const JsonReader* reader, const nlohmann::json* value, std::string pointer)
    : reader_(reader), value_(value), pointer_(std::move(pointer)) {}

std::string JsonObject::pointer(const std::string& key) const { return pointer_ + "/" + pointer_token(key); }

void JsonObject::fail(const std::string& key, const std::string& expected) const {
  throw InputError(reader_->file() + ": " + pointer(key) + ": expected " + expected);
}

const nlohmann::json* JsonObject::get(const std::string& key) const {
  seen_.insert(key);
  if (value_ == nullptr) return nullptr;
  const auto it = value_->find(key);
  return it == value_->end() || it->is_null() ? nullptr : &*it;
}

bool JsonObject::has(const std::string& key) const { return get(key) != nullptr; }

double JsonObject::number(const std::string& key, double fallback, double low, double high) const {
  const nlohmann::json* v = get(key);
  if (!v) return fallback;
  const std::string range = "a number in [" + shown(low) + ", " + shown(high) + "]";
  if (!v->is_number()) fail(key, range);
  const double d = v->get<double>();
  if (!std::isfinite(d) || d < low || d > high) fail(key, range);
  return d;
}

int JsonObject::integer(const std::string& key, int fallback, int low, int high) const {
  const nlohmann::json* v = get(key);
  if (!v) return fallback;
  const std::string range = "a whole number in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
  if (!whole_in(*v, low, high)) fail(key, range);
  return v->get<int>();
}

bool JsonObject::boolean(const std::string& key, bool fallback) const {
  const nlohmann::json* v = get(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "true or false");
  return v->get<bool>();
}

std::string JsonObject::string(const std::string& key, const std::string& fallback) const {
  const nlohmann::json* v = get(key);
  if (!v) return fallback;
  if (!v->is_string() || v->get<std::string>().empty()) fail(key, "a non-empty string");
  return v->get<std::string>();
}

std::string JsonObject::text(const std::string& key, const std::string& fallback) const {
  const nlohmann::json* v = get(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "a string");
  return v->get<std::string>();
}

std::string JsonObject::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& choices) const {
  const std::string s = string(key, fallback);
  for (const std::string& c : choices)
    if (s == c) return s;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : "|") + c;
  fail(key, "one of " + list + ", found \"" + pointer_token(s) + "\"");
}

std::optional<Eigen::Vector3d> JsonObject::vector3(const std::string& key) const {
  const nlohmann::json* v = get(key);
  if (!v) return std::nullopt;
  if (!v->is_array() || v->size() != 3) fail(key, "an array of 3 numbers");
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    if (!(*v)[static_cast<size_t>(i)].is_number()) fail(key, "an array of 3 numbers");
    out[i] = (*v)[static_cast<size_t>(i)].get<double>();
    if (!std::isfinite(out[i])) fail(key, "an array of 3 finite numbers");
  }
  return out;
}

std::vector<int> JsonObject::integers(const std::string& key, int low, int high) const {
  const nlohmann::json* v = get(key);
  if (!v) return {};
  const std::string what = "an array of whole numbers in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
  if (!v->is_array()) fail(key, what);
  std::vector<int> out;
  for (const nlohmann::json& e : *v) {
    if (!whole_in(e, low, high)) fail(key, what);
    out.push_back(e.get<int>());
  }
  return out;
}

std::vector<double> JsonObject::numbers(const std::string& key, double low, double high) const {
  const nlohmann::json* v = get(key);
  if (!v) return {};
  const std::string what = "an array of numbers in [" + shown(low) + ", " + shown(high) + "]";
  if (!v->is_array()) fail(key, what);
  std::vector<double> out;
  for (const nlohmann::json& e : *v) {
    if (!e.is_number()) fail(key, what);
    const double d = e.get<double>();
    if (!std::isfinite(d) || d < low || d > high) fail(key, what);
    out.push_back(d);
  }
  return out;
}

std::optional<Eigen::Vector3f> JsonObject::colour(const std::string& key) const {
  const nlohmann::json* v = get(key);
  if (!v) return std::nullopt;
  const char* what = "a colour \"#RRGGBB\" or [r, g, b] in [0, 1]";
  Eigen::Vector3f out;
  if (v->is_string()) {
    const std::string s = v->get<std::string>();
    if (s.size() != 7 || s[0] != '#' || s.find_first_not_of("0123456789abcdefABCDEF", 1) != std::string::npos)
      fail(key, what);
    for (int c = 0; c < 3; ++c)
      out[c] = static_cast<float>(std::stoi(s.substr(1 + 2 * static_cast<size_t>(c), 2), nullptr, 16)) / 255.0f;
    return out;
  }
  if (!v->is_array() || v->size() != 3) fail(key, what);
  for (int c = 0; c < 3; ++c) {
    const nlohmann::json& e = (*v)[static_cast<size_t>(c)];
    if (!e.is_number() || !(e.get<double>() >= 0.0 && e.get<double>() <= 1.0)) fail(key, what);
    out[c] = e.get<float>();
  }
  return out;
}

std::vector<std::string> JsonObject::strings(const std::string& key) const {
  const nlohmann::json* v = get(key);
  if (!v) return {};
  if (!v->is_array()) fail(key, "an array of non-empty strings");
  std::vector<std::string> out;
  for (const nlohmann::json& e : *v) {
    if (!e.is_string() || e.get<std::string>().empty()) fail(key, "an array of non-empty strings");
    out.push_back(e.get<std::string>());
  }
  return out;
}

std::map<std::string, std::string> JsonObject::string_map(const std::string& key) const {
  const nlohmann::json* v = get(key);
  if (!v) return {};
  if (!v->is_object()) fail(key, "an object of name -> name (strings)");
  std::map<std::string, std::string> out;
  for (auto it = v->begin(); it != v->end(); ++it) {
    if (!it->is_string() || it->get<std::string>().empty())
      throw InputError(reader_->file() + ": " + pointer(key) + "/" + pointer_token(it.key()) +
                       ": expected a non-empty string");
    out[it.key()] = it->get<std::string>();
  }
  return out;
}

bool JsonObject::is_object(const std::string& key) const {
  const nlohmann::json* v = get(key);
  return v != nullptr && v->is_object();
}

std::vector<std::string> JsonObject::keys() const {
  std::vector<std::string> out;
  if (value_ == nullptr) return out;
  for (auto it = value_->begin(); it != value_->end(); ++it) out.push_back(it.key());
  return out;
}

JsonObject JsonObject::object(const std::string& key) const {
  const nlohmann::json* v = get(key);
  if (v && !v->is_object()) fail(key, "an object { ... }");
  return JsonObject(reader_, v, pointer(key));
}

std::vector<JsonObject> JsonObject::objects(const std::string& key) const {
  const nlohmann::json* v = get(key);
  if (!v) return {};
  if (!v->is_array()) fail(key, "an array of objects");
  std::vector<JsonObject> out;
  for (size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_object())
      throw InputError(reader_->file() + ": " + pointer(key) + "/" + std::to_string(i) +
                       ": expected an object { ... }");
    out.emplace_back(reader_, &(*v)[i], pointer(key) + "/" + std::to_string(i));
  }
  return out;
}

void JsonObject::reject_unknown_keys() const {
  if (value_ == nullptr) return;
  for (auto it = value_->begin(); it != value_->end(); ++it)
    if (!seen_.count(it.key())) throw InputError(reader_->file() + ": " + pointer(it.key()) + ": unknown key");
}

}  // namespace synopsis
