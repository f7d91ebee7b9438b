#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <iostream>
#include "speech/listen.h"
#include "test/test_set.h"
using namespace cogil;
using namespace cogil::speech_test;
struct Item { std::string text, voice, path; bool noisy; bool in_grammar; Command expected; };
int main() {
  std::vector<Item> items;
  for (const Sentence& s : covering_sentences())
    for (const Voice& v : test_voices())
      for (bool noisy : {false, true}) items.push_back({s.text, v.name, "", noisy, true, s.parts});
  for (const std::string& t : off_task_sentences())
    for (const Voice& v : test_voices())
      for (bool noisy : {false, true}) items.push_back({t, v.name, "", noisy, false, {}});
  std::fprintf(stderr, "%zu items\n", items.size());
  parallel_for(items.size(), 2, [&](std::size_t i, int) {
    for (const Voice& v : test_voices()) if (v.name == items[i].voice) items[i].path = spoken_wav(items[i].text, v, items[i].noisy);
  });
  for (const std::string& p : silence_wavs()) items.push_back({"<silence>", "-", p, false, false, {}});
  std::vector<ListenResult> results(items.size());
  RecognizerOptions o; if (const char* x = std::getenv("XARGS")) { std::istringstream in(x); for (std::string w; in >> w;) o.extra_args.push_back(w); }
  std::vector<Recognizer> recs; recs.emplace_back(o); recs.emplace_back(o);
  parallel_for(items.size(), 2, [&](std::size_t i, int t) {
    results[i] = understand(recs[t], read_utterance(items[i].path), {-50, 10, 1e9});
  });
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto& it = items[i]; const auto& r = results[i];
    bool ok = it.in_grammar && r.command && r.command->goal == it.expected.goal && r.command->object == it.expected.object && r.command->direction == it.expected.direction;
    std::string worst; double wg = -1; for (auto& w : r.decoding.words) if (w.gap_per_frame() > wg) { wg = w.gap_per_frame(); worst = w.word + ":" + std::to_string(w.frames()); }
    std::printf("%d %d %-14s %d gap=%8.4f wf=%4d fr=%4d worst=%8.4f %-14s ms=%6.1f rej=%-12s | %s | %s\n", it.in_grammar, ok, it.voice.c_str(), it.noisy,
      r.decoding.gap_per_frame(), r.decoding.word_frames(), r.decoding.frames, r.decoding.worst_word_gap(), worst.c_str(), r.decoding.decode_ms, to_string(r.rejection), it.text.c_str(), r.text.c_str());
  }
}
