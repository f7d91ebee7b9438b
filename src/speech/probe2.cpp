#include <cstdio>
#include <cstdlib>
#include <sstream>
#include "speech/listen.h"
using namespace cogil;
int main(int argc, char** argv) {
  RecognizerOptions o; if (const char* x = std::getenv("XARGS")) { std::istringstream in(x); for (std::string w; in >> w;) o.extra_args.push_back(w); }
  Recognizer r(o);
  for (int i = 1; i < argc; ++i) {
    Audio a = read_utterance(argv[i]);
    Decoding d = r.decode(a.samples);
    std::printf("%-30s %-50s fr=%d wf=%d g=%.2f p=%.2f gap=%.4f ms=%.1f\n", argv[i], d.hypothesis.c_str(), d.frames, d.word_frames(), d.grammar_score, d.phone_loop_score, d.gap_per_frame(), d.decode_ms); Decoding e = r.decode(a.samples); (void)e;
  }
}
