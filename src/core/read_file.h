// core: a whole file's bytes, for the readers of every module.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace cogil {

// Everything in the file, or nothing when it cannot be opened (missing, unreadable, a folder).
std::optional<std::string> file_contents(const std::filesystem::path& path);

// The same; an InputError naming the file ("cannot be opened") when there is nothing to read.
std::string read_file_contents(const std::string& path);

}  // namespace cogil
