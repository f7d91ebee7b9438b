// `cogil listen FILE.wav`: a recorded utterance to a parsed command (speech/listen.h). What was
// not a sentence of the grammar is reported as not understood (exit status 0, "parsed": null);
// a file that is not a readable WAV is bad input (exit status 2).
#include "apps/cli/common.h"
#include "speech/listen.h"

namespace cogil::cli {

void add_listen_command(CLI::App& app) {
  struct Options {
    std::string wav;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "listen", "Recognise a spoken command in a WAV file (PocketSphinx, the command grammar)");
  cmd->add_option("wav", options->wav, "16-bit PCM WAV, mono or stereo, any common rate")
      ->required();
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    const ListenResult result = listen(options->wav);
    if (options->json) return print_json(to_json(result));
    if (!result.understood()) {
      std::cout << "I did not understand: " << result.reason << "\n";
    } else if (result.cue) {
      std::cout << "heard: \"" << result.text << "\" (dialogue cue " << to_string(result.cue->kind)
                << ")\n";
    } else {
      std::cout << "heard: \"" << result.text << "\"\n  parsed: " << to_json(*result.command).dump()
                << "\n";
    }
  });
}

}  // namespace cogil::cli
