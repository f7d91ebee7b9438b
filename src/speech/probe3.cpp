// voice screening: in-grammar accuracy per voice, clean.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <map>
#include "speech/listen.h"
#include "test/test_set.h"
using namespace cogil;
using namespace cogil::speech_test;
int main() {
  std::vector<Voice> voices;
  std::istringstream in(std::getenv("VOICES"));
  for (std::string spec; std::getline(in, spec, ',');) { std::istringstream s(spec); std::string n, w, p; std::getline(s, n, ':'); std::getline(s, w, ':'); std::getline(s, p, ':'); voices.push_back({n, std::stoi(w), std::stoi(p)}); }
  bool noisy = std::getenv("NOISY") != nullptr;
  auto sentences = covering_sentences();
  struct Item { Sentence s; Voice v; std::string path; bool ok = false; std::string hyp; };
  std::vector<Item> items;
  for (auto& v : voices) for (auto& s : sentences) items.push_back({s, v, "", false, ""});
  parallel_for(items.size(), 2, [&](std::size_t i, int) { items[i].path = spoken_wav(items[i].s.text, items[i].v, noisy); });
  std::vector<Recognizer> recs(2);
  parallel_for(items.size(), 2, [&](std::size_t i, int t) {
    auto r = understand(recs[t], read_utterance(items[i].path), {-50, 10, 1e9});
    auto& e = items[i].s.parts;
    items[i].ok = r.command && r.command->goal == e.goal && r.command->object == e.object && r.command->direction == e.direction;
    items[i].hyp = r.text;
  });
  std::map<std::string, std::pair<int,int>> acc;
  for (auto& it : items) { auto key = it.v.name + ":" + std::to_string(it.v.words_per_minute); acc[key].first += it.ok; acc[key].second++; if (!it.ok && std::getenv("SHOW")) std::printf("  %s | %s | %s\n", key.c_str(), it.s.text.c_str(), it.hyp.c_str()); }
  for (auto& [k, v] : acc) std::printf("%-24s %d/%d\n", k.c_str(), v.first, v.second);
  std::fflush(stdout);
}
