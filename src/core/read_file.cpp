#include "core/read_file.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "core/error.h"

namespace cogil {

std::optional<std::string> file_contents(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return std::move(bytes).str();
}

std::string read_file_contents(const std::string& path) {
  std::optional<std::string> bytes = file_contents(path);
  if (!bytes) throw_input_error(path, "", "", "cannot be opened");
  return std::move(*bytes);
}

}  // namespace cogil
