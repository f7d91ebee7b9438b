#include "server/figures.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "core/read_file.h"

namespace cogil {

namespace {

const char* figure_type(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  return nullptr;
}

}  // namespace

Reply figure_list(const std::string& folder) {
  std::vector<std::string> names;
  std::error_code error;
  if (!folder.empty())
    for (const auto& entry : std::filesystem::directory_iterator(folder, error))
      if (entry.is_regular_file() && figure_type(entry.path()))
        names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return {200, "application/json", Json{{"folder", folder}, {"figures", names}}.dump()};
}

Reply figure_file(const std::string& folder, const std::string& name) {
  const std::filesystem::path file(name);
  const char* type = figure_type(file);
  const Json missing = {{"error", "no such figure: " + name}};
  if (folder.empty() || !type || file.filename() != file || name.front() == '.')
    return {404, "application/json", missing.dump()};
  std::optional<std::string> bytes = file_contents(std::filesystem::path(folder) / file);
  if (!bytes) return {404, "application/json", missing.dump()};
  return {200, type, std::move(*bytes)};
}

}  // namespace cogil
