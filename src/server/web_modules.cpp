#include "server/web_modules.h"

#include <cstdlib>

#include "core/read_file.h"

namespace cogil {

std::string default_web_modules() {
  if (const char* dir = std::getenv("COGIL_WEB_MODULES")) return dir;
  return COGIL_WEB_MODULES;
}

namespace {

bool plain_path(const std::string& file) {
  if (file.empty() || file.find("..") != std::string::npos || file.front() == '/') return false;
  for (char c : file)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '/' && c != '.' && c != '_' &&
        c != '-')
      return false;
  return file.size() > 3 && file.substr(file.size() - 3) == ".js";
}

}  // namespace

Reply web_module(const std::string& root, const std::string& file) {
  const Json missing = {{"error", "no such module: " + file}};
  if (!plain_path(file)) return {404, "application/json", missing.dump()};
  std::optional<std::string> text = file_contents(root + "/" + file);
  if (!text) return {404, "application/json", missing.dump()};
  return {200, "text/javascript; charset=utf-8", std::move(*text)};
}

}  // namespace cogil
