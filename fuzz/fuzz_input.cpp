#include "fuzz_input.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace cogil::fuzz {

const std::string& scratch_dir() {
  // Never destroyed: the exit handler that removes the folder runs after static destructors.
  static const std::string* dir = [] {
    const std::filesystem::path base =
        std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    const auto path = base / ("cogil-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(path);
    return new std::string(path.string());
  }();
  static const bool cleanup = std::atexit([] { std::filesystem::remove_all(*dir); }) == 0;
  (void)cleanup;
  return *dir;
}

std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  const std::string path = scratch_dir() + "/input" + extension;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

void copy_beside(const std::string& path) {
  const std::filesystem::path from(path);
  std::filesystem::copy_file(from, std::filesystem::path(scratch_dir()) / from.filename(),
                             std::filesystem::copy_options::overwrite_existing);
}

}  // namespace cogil::fuzz
