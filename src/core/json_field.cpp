#include "core/json_field.h"

#include <climits>
#include <cmath>
#include <cstdint>

#include "core/error.h"
#include "core/read_file.h"

namespace cogil {

Json read_json_file(const std::string& path) {
  const std::string text = read_file_contents(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw_input_error(path, "", "", "is empty");
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    std::string why = e.what();
    const auto colon = why.find("parse error");
    throw_input_error(
        path, "", "",
        "is not valid JSON (" + why.substr(colon == std::string::npos ? 0 : colon) + ")");
  } catch (const Json::out_of_range& e) {  // a number beyond double's range, such as 1e999
    const std::string why = e.what();
    const auto at = why.find("] ");
    throw_input_error(
        path, "", "",
        "holds a number out of range (" + why.substr(at == std::string::npos ? 0 : at + 2) + ")");
  }
}

namespace {
std::string shown(const Json& value) {
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}
}  // namespace

void JsonField::fail(std::string_view why) const {
  throw_input_error(file_, path_.empty() ? "(top level)" : path_, shown(*value_), why);
}

bool JsonField::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonField JsonField::at(const std::string& key) const {
  if (!value_->is_object()) fail("is not an object");
  const std::string child = path_.empty() ? key : path_ + "." + key;
  if (!value_->contains(key)) throw_input_error(file_, child, "", "is missing");
  return JsonField(value_->at(key), file_, child);
}

std::optional<JsonField> JsonField::find(const std::string& key) const {
  if (!has(key) || value_->at(key).is_null()) return std::nullopt;
  return at(key);
}

std::size_t JsonField::size() const {
  if (!value_->is_array()) fail("is not an array");
  return value_->size();
}

JsonField JsonField::at(std::size_t index) const {
  if (index >= size()) fail("has too few elements");
  return JsonField(value_->at(index), file_, path_ + "[" + std::to_string(index) + "]");
}

double JsonField::number() const {
  if (!value_->is_number()) fail("is not a number");
  const double x = value_->get<double>();
  if (!std::isfinite(x)) fail("is not finite");
  return x;
}

double JsonField::non_negative() const {
  const double x = number();
  if (x < 0) fail("is negative");
  return x;
}

int JsonField::integer() const {
  if (!value_->is_number_integer()) fail("is not an integer");
  if (value_->is_number_unsigned()
          ? value_->get<std::uint64_t>() > INT_MAX
          : value_->get<std::int64_t>() < INT_MIN || value_->get<std::int64_t>() > INT_MAX)
    fail("is not an integer in range");
  return value_->get<int>();
}

bool JsonField::boolean() const {
  if (!value_->is_boolean()) fail("is not true or false");
  return value_->get<bool>();
}

std::string JsonField::string() const {
  if (!value_->is_string()) fail("is not a string");
  return value_->get<std::string>();
}

Vec3 JsonField::vec3() const {
  if (!value_->is_array() || value_->size() != 3) fail("is not an array of 3 numbers");
  return Vec3(at(0).number(), at(1).number(), at(2).number());
}

}  // namespace cogil
