#include "core/error.h"

namespace cogil {

std::string input_error_text(std::string_view where, std::string_view field, std::string_view value,
                             std::string_view why) {
  std::string message(where);
  if (!field.empty()) message += ": " + std::string(field);
  message += ": ";
  if (!value.empty()) message += std::string(value) + " ";
  message += why;
  return message;
}

void throw_input_error(std::string_view where, std::string_view field, std::string_view value,
                       std::string_view why) {
  throw InputError(input_error_text(where, field, value, why));
}

}  // namespace cogil
