#include "test_set.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include "core/test/paths.h"

#include "speech/wav.h"

namespace cogil::speech_test {
namespace {

namespace fs = std::filesystem;

std::string fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  std::ostringstream out;
  out << std::hex << h;
  return out.str();
}

std::set<std::string> words_of(const std::string& text) {
  std::istringstream in(text);
  std::set<std::string> words;
  for (std::string w; in >> w;) words.insert(w);
  return words;
}

void run(const std::vector<std::string>& argv) {
  if (run_program(argv) != 0)
    throw std::runtime_error("failed: " + argv[0] + " ... " + argv.back());
}

// Threads may make the same file at once: each writes its own and renames it into place.
std::string unique_name(const std::string& path) {
  std::ostringstream name;
  name << path << "." << std::this_thread::get_id() << ".tmp.wav";
  return name.str();
}

// `path`, made by `make` (given the name to write) unless it exists.
std::string made_once(const std::string& path,
                      const std::function<void(const std::string&)>& make) {
  if (!fs::exists(path)) {
    const std::string tmp = unique_name(path);
    make(tmp);
    fs::rename(tmp, path);
  }
  return path;
}

const std::string& room_noise() {  // 30 s of pink noise, made once
  static const std::string path = made_once(scratch_dir() + "/pink_noise.wav", [](const std::string&
                                                                                      tmp) {
    run({"sox", "-R", "-n", "-r", "22050", "-c", "1", "-b", "16", tmp, "synth", "30", "pinknoise"});
  });
  return path;
}

// Mean power of the frames within 30 dB of the loudest ones: the active speech level.
double speech_power(const std::vector<std::int16_t>& samples, std::size_t frame) {
  std::vector<double> power;
  for (std::size_t at = 0; at + frame <= samples.size(); at += frame) {
    double e = 0;
    for (std::size_t i = at; i < at + frame; ++i) e += double(samples[i]) * samples[i];
    power.push_back(e / static_cast<double>(frame));
  }
  if (power.empty()) return 0;
  std::vector<double> sorted = power;
  std::sort(sorted.begin(), sorted.end());
  const double loud = sorted[sorted.size() * 98 / 100];
  double sum = 0;
  int n = 0;
  for (double p : power)
    if (p >= loud * 1e-3) sum += p, ++n;
  return n ? sum / n : 0;
}

// `speech` plus pink noise scaled to `snr_db` below the speech's active level.
void add_noise(const std::string& speech_wav, double snr_db, const std::string& out) {
  Audio speech = read_wav(speech_wav);
  const Audio noise = read_wav(room_noise());
  const double ps = speech_power(speech.samples, 220);
  double pn = 0;
  for (std::int16_t v : noise.samples) pn += double(v) * v;
  pn /= static_cast<double>(noise.samples.size());
  const double gain = std::sqrt(ps / pn / std::pow(10.0, snr_db / 10));
  for (std::size_t i = 0; i < speech.samples.size(); ++i) {
    const double v = speech.samples[i] + gain * noise.samples[i % noise.samples.size()];
    speech.samples[i] = static_cast<std::int16_t>(std::clamp(std::lround(v), -32768L, 32767L));
  }
  write_wav(out, speech);
}

void synthesize(const std::string& text, const SynthVoice& voice, const std::string& out) {
  if (voice.synthesizer == SynthVoice::Synthesizer::espeak)
    return speak(text, out, {voice.name, voice.speed, voice.pitch});
  const std::string raw = out + ".flite.wav";
  char stretch[16];
  std::snprintf(stretch, sizeof stretch, "%.2f", voice.speed / 100.0);
  run({"flite", "-voice", voice.name, "--setf", std::string("duration_stretch=") + stretch, "-t",
       text, "-o", raw});
  run({"sox", "-R", "-V1", raw, "-r", "22050", "-b", "16", out});
  fs::remove(raw);
}

}  // namespace

std::string SynthVoice::label() const {
  return std::string(synthesizer == Synthesizer::espeak ? "espeak:" : "flite:") + name + "@" +
         std::to_string(speed);
}

// Calibration: the four Klatt voices of the first test set and flite's kal16. Held out: other
// espeak-ng voices (formant variants, British, faster and slower) and flite's other voices,
// slowed and sped up, and its 8 kHz kal (telephone band).
const std::vector<SynthVoice>& calibration_voices() {
  using S = SynthVoice::Synthesizer;
  static const std::vector<SynthVoice> voices = {{S::espeak, "en-us+klatt", 150, 35},
                                                 {S::espeak, "en-us+klatt3", 135, 80},
                                                 {S::espeak, "en-us+klatt4", 170, 55},
                                                 {S::espeak, "en-us+klatt5", 190, 70},
                                                 {S::flite, "kal16", 100, 50}};
  return voices;
}

const std::vector<SynthVoice>& held_out_voices() {
  using S = SynthVoice::Synthesizer;
  static const std::vector<SynthVoice> voices = {{S::espeak, "en-us", 175, 50},
                                                 {S::espeak, "en-gb", 130, 50},
                                                 {S::espeak, "en-us+f3", 150, 60},
                                                 {S::espeak, "en-us+m3", 200, 45},
                                                 {S::espeak, "en-us+klatt2", 115, 40},
                                                 {S::flite, "slt", 100, 50},
                                                 {S::flite, "awb", 130, 50},
                                                 {S::flite, "rms", 85, 50},
                                                 {S::flite, "kal", 120, 50}};
  return voices;
}

const std::vector<SynthVoice>& accent_voices() {
  using S = SynthVoice::Synthesizer;
  static const std::vector<SynthVoice> voices = {
      {S::espeak, "en-us+m1", 160, 50},       {S::espeak, "en-us+f2", 145, 65},
      {S::espeak, "en-us-nyc", 165, 50},      {S::espeak, "en-gb-scotland", 140, 45},
      {S::espeak, "en-gb-x-rp", 155, 50},     {S::espeak, "en-gb-x-gbclan", 150, 55},
      {S::espeak, "en-gb-x-gbcwmd", 145, 40}, {S::espeak, "en-029", 150, 50}};
  return voices;
}

std::string spoken_wav(const std::string& text, const SynthVoice& voice, bool noisy) {
  const std::string key = voice.label() + "|" + std::to_string(voice.pitch) + "|" + text;
  const std::string clean =
      made_once(scratch_dir() + "/" + fnv1a(key) + ".wav",
                [&](const std::string& tmp) { synthesize(text, voice, tmp); });
  if (!noisy) return clean;
  return made_once(scratch_dir() + "/" + fnv1a(key) + "-snr15.wav", [&](const std::string& tmp) {
    const std::string echo = tmp + ".echo.wav";
    run({"sox", "-R", "-V1", "-v", "0.8", clean, "-b", "16", echo, "reverb", "40", "50", "60"});
    add_noise(echo, 15, tmp);
    fs::remove(echo);
  });
}

std::string scratch_dir() {
  const std::string dir = test::binary_dir() + "/speech_test_audio";
  fs::create_directories(dir);
  return dir;
}

// espeak-ng's Klatt synthesiser variants: its default formant voices are too far from the
// speech the en-us acoustic model was trained on (about 90 % sentence accuracy, against 100 %).
const std::vector<Voice>& test_voices() {
  static const std::vector<Voice> voices = {{"en-us+klatt", 150, 35},
                                            {"en-us+klatt3", 135, 80},
                                            {"en-us+klatt4", 170, 55},
                                            {"en-us+klatt5", 190, 70}};
  return voices;
}

std::vector<Sentence> covering_sentences() {
  std::map<std::string, std::vector<Sentence>> by_form;
  for (Sentence& s : generate_sentences()) by_form[s.parts.form].push_back(std::move(s));
  std::vector<Sentence> chosen;
  for (auto& [form, sentences] : by_form) {
    std::set<std::string> uncovered;
    for (const Sentence& s : sentences)
      for (const std::string& w : words_of(s.text)) uncovered.insert(w);
    while (!uncovered.empty()) {  // greedy set cover
      std::size_t best = 0, best_gain = 0;
      for (std::size_t i = 0; i < sentences.size(); ++i) {
        std::size_t gain = 0;
        for (const std::string& w : words_of(sentences[i].text)) gain += uncovered.count(w);
        if (gain > best_gain) best = i, best_gain = gain;
      }
      for (const std::string& w : words_of(sentences[best].text)) uncovered.erase(w);
      chosen.push_back(sentences[best]);
    }
    chosen.push_back(sentences.front());  // the form's shortest way, optional parts left out
  }
  // Appendix E's teaching sentence, with the article the parser skips.
  const std::string appendix_e = "I will show you how to use the reaching the object behavior";
  chosen.push_back({appendix_e, parse_command(appendix_e)});
  return chosen;
}

const std::vector<std::string>& off_task_sentences() {
  static const std::vector<std::string> sentences = {"what time is it",
                                                     "turn on the lights in the kitchen",
                                                     "the weather is nice today",
                                                     "bring me a cup of coffee",
                                                     "how are you doing",
                                                     "open the door",
                                                     "my name is peter",
                                                     "set an alarm for seven",
                                                     "I would like a sandwich",
                                                     "tell me a joke",
                                                     "where did you put my keys",
                                                     "call my mother tonight",
                                                     "the train leaves at noon",
                                                     "please close the window",
                                                     "can you hear me",
                                                     "sing a song for the children",
                                                     "good morning everybody",
                                                     "what is the capital of france",
                                                     "clean the table after dinner",
                                                     "walk the dog to the park"};
  return sentences;
}

std::string spoken_wav(const std::string& text, const Voice& voice, bool noisy) {
  const std::string key = voice.name + "|" + std::to_string(voice.words_per_minute) + "|" +
                          std::to_string(voice.pitch) + "|" + text;
  const std::string clean = made_once(scratch_dir() + "/" + fnv1a(key) + ".wav",
                                      [&](const std::string& tmp) { speak(text, tmp, voice); });
  if (!noisy) return clean;
  return made_once(scratch_dir() + "/" + fnv1a(key) + "-noisy.wav", [&](const std::string& tmp) {
    // A small room's echo, then pink noise at -40 dBFS (speech is near -24), cut to length.
    const std::string echo = tmp + ".echo.wav";
    run({"sox", "-R", "-V1", "-v", "0.8", clean, "-b", "16", echo, "reverb", "40", "50", "60"});
    run({"sox", "-R", "-V1", "-m", "-v", "1", echo, "-v", "0.05", room_noise(), "-b", "16", tmp,
         "trim", "0", std::to_string(static_cast<double>(fs::file_size(echo) - 44) / 2 / 22050)});
    fs::remove(echo);
  });
}

std::vector<std::string> silence_wavs() {
  const std::vector<std::pair<std::string, std::vector<std::string>>> recipes = {
      {"silence", {"trim", "0", "2"}},
      {"faint_noise", {"synth", "2", "pinknoise", "vol", "0.01"}},
      {"room_noise", {"synth", "3", "pinknoise", "vol", "0.05"}},
      {"loud_noise", {"synth", "2", "brownnoise", "vol", "0.2"}},
      {"hum", {"synth", "2", "sine", "50", "vol", "0.1"}},
      {"fan", {"synth", "2.5", "whitenoise", "vol", "0.03", "lowpass", "400"}},
      // Not steady: four knocks on a table in faint noise, to reach the recogniser itself.
      {"knocks",
       {"synth", "0.04", "brownnoise", "vol", "0.6", "pad", "0.4", "0.2", "repeat", "3"}}};
  std::vector<std::string> paths;
  for (const auto& [name, effects] : recipes) {
    paths.push_back(made_once(scratch_dir() + "/" + name + ".wav", [&](const std::string& tmp) {
      std::vector<std::string> argv = {"sox", "-R", "-n", "-r", "16000",
                                       "-c",  "1",  "-b", "16", tmp};
      argv.insert(argv.end(), effects.begin(), effects.end());
      run(argv);
    }));
  }
  return paths;
}

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t, int)>& work) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      try {
        for (std::size_t i; (i = next++) < n;) work(i, t);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = n;
      }
    });
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace cogil::speech_test
