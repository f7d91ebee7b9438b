// speech: the robot's answers spoken by espeak-ng into WAV files (no audio device needed).
#pragma once

#include <string>
#include <vector>

namespace cogil {

struct Voice {
  std::string name = "en-us";  // an espeak-ng voice, optionally with a variant: "en-us+f3"
  int words_per_minute = 160;
  int pitch = 50;  // 0-99
};

// Writes `text` spoken in `voice` to `wav_path` (mono 16-bit PCM at espeak-ng's 22050 Hz).
// Throws std::runtime_error when espeak-ng is missing or fails.
void speak(const std::string& text, const std::string& wav_path, const Voice& voice = {});

// Runs a program (looked up on PATH, no shell) with `input` on its stdin, and with its stdout
// and stderr written to `output` when one is given; returns its exit status, or -1 when it
// could not be started or was killed.
int run_program(const std::vector<std::string>& argv, const std::string& input = "",
                const std::string& output = "");

}  // namespace cogil
