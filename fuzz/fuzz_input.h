// fuzz: the bytes of one libFuzzer input as a file, for the readers that take a path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace cogil::fuzz {

// Writes the input to this process's scratch file ending in `extension` (in /dev/shm when it
// exists) and returns its path. The file is rewritten by every call.
std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& extension);

// This process's scratch folder (created once, removed at exit).
const std::string& scratch_dir();

// Copies a file into the scratch folder (for a file that the input names beside it).
void copy_beside(const std::string& path);

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace cogil::fuzz
