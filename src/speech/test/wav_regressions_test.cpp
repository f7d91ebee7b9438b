// WAV files fuzz/fuzz_wav turned up, each once mishandled by read_wav: now an InputError naming
// the file, as every bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "speech/wav.h"

namespace cogil {
namespace {

std::string chunk_size(std::uint32_t size) {
  std::string b;
  for (int i = 0; i < 4; ++i) b += static_cast<char>((size >> (8 * i)) & 0xFF);
  return b;
}

std::string input_error(const std::string& bytes) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("cogil_wav_regression_" + std::to_string(::getpid()) + ".wav");
  std::ofstream(path, std::ios::binary) << bytes;
  std::string message;
  try {
    read_wav(path.string());
  } catch (const InputError& e) {
    message = e.what();
  }
  std::filesystem::remove(path);
  return message;
}

// A chunk of 2^32 - 8 bytes: 8 + size wrapped to 0 in 32 bits, and the reader read the same chunk
// header for ever (a hang). Sizes near 2^32, odd ones too, now step past the end of the file.
TEST(WavRegressions, AChunkSizeNearTwoToThe32DoesNotHang) {
  for (std::uint32_t size : {0xFFFFFFF8u, 0xFFFFFFF7u, 0xFFFFFFFFu, 0xFFFFFFF0u}) {
    const std::string bytes =
        "RIFF" + chunk_size(100) + "WAVE" + "junk" + chunk_size(size) + std::string(64, '\0');
    const std::string e = input_error(bytes);
    EXPECT_NE(e.find("fmt chunk: is missing"), std::string::npos) << size << ": " << e;
  }
}

}  // namespace
}  // namespace cogil
