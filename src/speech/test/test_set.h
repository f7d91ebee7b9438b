// speech test helpers: a spoken test set synthesized with espeak-ng (and sox for room noise),
// cached as WAV files in the build folder so that later runs only decode.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "language/command.h"
#include "speech/speaker.h"

namespace cogil::speech_test {

// Four voices at different speeds: American male and female, British, Caribbean.
const std::vector<Voice>& test_voices();

// For every sentence form (eqs 54-59), sentences that together use every word of its slots.
std::vector<Sentence> covering_sentences();

// Twenty things a user might say that are not commands of the grammar.
const std::vector<std::string>& off_task_sentences();

// The WAV of `text` in `voice`, clean or with room noise (reverb and pink noise at about 15 dB
// SNR), synthesized on first use.
std::string spoken_wav(const std::string& text, const Voice& voice, bool noisy);

// A voice of either synthesizer: espeak-ng (name, words per minute, pitch) or flite (name,
// duration stretch in percent: 130 is slower, pitch unused).
struct SynthVoice {
  enum class Synthesizer { espeak, flite } synthesizer = Synthesizer::espeak;
  std::string name;
  int speed = 160;  // espeak-ng: words per minute; flite: duration stretch in percent
  int pitch = 50;
  std::string label() const;  // "espeak:en-us@175" or "flite:slt@130"
};

// The voices the acceptance thresholds are calibrated on, and voices and speeds they never see.
const std::vector<SynthVoice>& calibration_voices();
const std::vector<SynthVoice>& held_out_voices();
// A third set, used by nothing that chose a threshold or a rule: espeak-ng's accents of England,
// Scotland, the Caribbean and New York and two more American voices (README "Speech", accent
// variants).
const std::vector<SynthVoice>& accent_voices();

// The WAV of `text` in `voice` at 22050 Hz, clean or with a small room's echo and pink noise at
// 15 dB SNR (measured over the speech's loud frames), synthesized on first use.
std::string spoken_wav(const std::string& text, const SynthVoice& voice, bool noisy);

// Recordings with no speech: digital silence, faint and loud noise, a hum, a fan, knocks.
std::vector<std::string> silence_wavs();

// Calls `work(i, thread)` for i in [0, n) on threads numbered 0 .. threads - 1; the first
// exception stops the work and is rethrown.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t, int)>& work);

// A folder for files the tests write, inside the build folder.
std::string scratch_dir();

}  // namespace cogil::speech_test
