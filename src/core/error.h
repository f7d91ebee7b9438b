// core: value types, input validation and errors shared by every module.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace cogil {

// Bad input from a user: a file, field or value that cannot be used. Apps map it to exit status 2
// and print what() as one line.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "<where>: <field>: <value> <why>", e.g. "scene.json: objects[0].size[2]: -3 is negative".
std::string input_error_text(std::string_view where, std::string_view field, std::string_view value,
                             std::string_view why);
// Throws InputError(input_error_text(...)).
[[noreturn]] void throw_input_error(std::string_view where, std::string_view field,
                                    std::string_view value, std::string_view why);

}  // namespace cogil
