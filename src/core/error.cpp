#include "core/error.h"

namespace cogil {

void throw_input_error(std::string_view where, std::string_view field, std::string_view value,
                       std::string_view why) {
  std::string message(where);
  if (!field.empty()) message += ": " + std::string(field);
  message += ": ";
  if (!value.empty()) message += std::string(value) + " ";
  message += why;
  throw InputError(message);
}

}  // namespace cogil
