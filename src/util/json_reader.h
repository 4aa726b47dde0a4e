// json_reader.h — reading user-edited JSON files with clear errors: scenes, layouts, rig maps,
// joint weights, annotations. Every JSON file synopsis reads goes through it.
//
// JsonReader parses a whole file and hands out typed fields. Every error is an InputError naming
// the file and where: "scene.json:12:5: ..." for a syntax error (line and column from the byte
// offset), "scene.json: /camera/fov: expected a number in [1, 170]" for a wrong value (the JSON
// Pointer of the field, since a parsed value no longer knows its line). A key the reader was
// never asked about is an error too ("unknown key"), so a typo is not silently ignored. Keys in
// messages are escaped as JSON Pointer tokens and cut at 40 characters, with control characters
// shown as '?', so a message is always one short line whatever the file holds.
#pragma once

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace synopsis {

class JsonReader;

// One object of the document; fields are looked up by name and their keys remembered.
class JsonObject {
 public:
  JsonObject(const JsonReader* reader, const nlohmann::json* value, std::string pointer);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback, double low, double high) const;
  int integer(const std::string& key, int fallback, int low, int high) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  // Like string(), but "" is a value too (e.g. a caption text, where "" means none).
  std::string text(const std::string& key, const std::string& fallback) const;
  // One of `choices`.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices) const;
  std::optional<Eigen::Vector3d> vector3(const std::string& key) const;
  std::vector<int> integers(const std::string& key, int low, int high) const;
  std::vector<double> numbers(const std::string& key, double low, double high) const;
  // "#RRGGBB" or [r, g, b] in [0, 1], sRGB; returned as written (sRGB).
  std::optional<Eigen::Vector3f> colour(const std::string& key) const;
  // An array of non-empty strings.
  std::vector<std::string> strings(const std::string& key) const;
  // An object of key -> non-empty string (e.g. joint name -> point name), in key order.
  std::map<std::string, std::string> string_map(const std::string& key) const;
  // A nested object (empty if absent) and an array of objects.
  JsonObject object(const std::string& key) const;
  std::vector<JsonObject> objects(const std::string& key) const;
  // Whether the value at key is an object (for formats where a key holds one of two kinds).
  bool is_object(const std::string& key) const;

  // Every key of this object, in order; for formats whose keys are names (joint weights).
  std::vector<std::string> keys() const;

  // Throws for any key not looked up so far (call once all fields are read).
  void reject_unknown_keys() const;
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  // "/camera/fov" for a key of this object, escaped and cut for a message.
  std::string pointer(const std::string& key) const;

 private:
  const nlohmann::json* get(const std::string& key) const;
  const JsonReader* reader_;
  const nlohmann::json* value_;  // an object, or null for an absent one
  std::string pointer_;
  mutable std::set<std::string> seen_;
};

class JsonReader {
 public:
  // Throws InputError if the file is missing, too large (limits.h kSettingsBytes), not JSON or not
  // an object.
  explicit JsonReader(const std::string& path);
  JsonReader(const std::string& file, const std::string& text);  // file: for messages

  JsonObject root() const { return JsonObject(this, &doc_, ""); }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  nlohmann::json doc_;
};

}  // namespace synopsis
