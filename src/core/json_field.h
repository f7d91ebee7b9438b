// core: a JSON value with its file and path, so every validation error names both.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/types.h"

namespace cogil {

using Json = nlohmann::json;

// Reads a whole JSON file; a missing file or a parse error is an InputError naming the file.
Json read_json_file(const std::string& path);

class JsonField {
 public:
  JsonField(const Json& value, std::string file, std::string path = "")
      : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

  const Json& json() const { return *value_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  bool has(const std::string& key) const;
  JsonField at(const std::string& key) const;  // required key of an object
  std::optional<JsonField> find(const std::string& key) const;
  JsonField at(std::size_t index) const;
  std::size_t size() const;  // of an array; InputError if not an array

  double number() const;  // finite number
  double non_negative() const;
  int integer() const;
  bool boolean() const;
  std::string string() const;
  Vec3 vec3() const;  // [x, y, z] of finite numbers

  [[noreturn]] void fail(std::string_view why) const;

 private:
  const Json* value_;
  std::string file_;
  std::string path_;
};

}  // namespace cogil
