// `cogil listen FILE.wav | -`: a recorded utterance, or a live stream on stdin cut into
// utterances, to parsed commands (speech/listen.h, speech/live.h). What was not a sentence of the
// grammar is reported as not understood (exit status 0, "parsed": null); audio that cannot be
// read is bad input (exit status 2). `cogil listen --calibrate DIR` adapts the thresholds to one
// speaker and writes them to a profile file that --speaker reads.
#include <cstdio>
#include <filesystem>

#include "apps/cli/common.h"
#include "speech/live.h"
#include "speech/speaker_profile.h"

namespace cogil::cli {
namespace {

void print_text(const ListenResult& result) {
  if (!result.understood()) {
    std::cout << "I did not understand: " << result.reason << "\n";
    return;
  }
  std::cout << "heard: \"" << result.text << "\"";
  if (result.cue) std::cout << " (dialogue cue " << to_string(result.cue->kind) << ")";
  if (!result.runner_up.empty()) {
    char margin[32];
    std::snprintf(margin, sizeof margin, "%.1f", result.runner_up_margin);
    std::cout << (result.confirm ? "; did you say it, or " : "; runner-up ") << "\""
              << result.runner_up << "\" (" << margin << " nats behind)"
              << (result.confirm ? "?" : "");
  }
  std::cout << "\n";
  if (result.command) std::cout << "  parsed: " << to_json(*result.command).dump() << "\n";
}

}  // namespace

void add_listen_command(CLI::App& app) {
  struct Options {
    std::string wav, calibrate, out, speaker;
    int rate = kRecognizerRate;
    double end_ms = VadOptions{}.end_ms;
    bool json = false, no_runner_up = false, adapt = false, adapt_full = false, no_accents = false,
         no_shift = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "listen", "Recognise spoken commands in a WAV file or a stream on stdin (PocketSphinx)");
  cmd->add_option("wav", options->wav,
                  "16-bit PCM WAV (mono or stereo, any common rate), or - for a stream on stdin");
  cmd->add_option("--rate", options->rate,
                  "Sample rate of a raw stream on stdin (16-bit little-endian mono), Hz");
  cmd->add_option("--end-ms", options->end_ms, "Silence that ends an utterance in a stream, ms")
      ->check(CLI::Range(50.0, 5000.0));
  cmd->add_option("--speaker", options->speaker, "A speaker profile written by --calibrate");
  cmd->add_option("--calibrate", options->calibrate,
                  "Calibrate to the speaker of DIR's recordings (DIR/key.txt or file names)");
  cmd->add_option("--out", options->out, "Where --calibrate writes the profile (DIR/speaker.json)");
  cmd->add_flag("--adapt", options->adapt,
                "With --calibrate: also adapt the acoustic model to the speaker (MLLR, a shift of "
                "its means, by SphinxTrain's bw and mllr_solve)");
  cmd->add_flag("--adapt-full", options->adapt_full,
                "With --calibrate: adapt with a full MLLR matrix instead of the shift (more gain "
                "and more loss on unfamiliar voices)");
  cmd->add_flag("--json", options->json, "Print JSON (one document; one line per utterance for -)");
  cmd->add_flag("--no-runner-up", options->no_runner_up,
                "Do not look for a confusable runner-up (no \"did you say\"): about a quarter of "
                "the time to understand");
  cmd->add_flag("--no-accents", options->no_accents,
                "Only the dictionary's own (General American) pronunciations, without the "
                "variants of other accents of English");
  cmd->add_flag("--no-shift", options->no_shift,
                "The acoustic model's means as they are, without the shift estimated on the "
                "calibration voices (a profile's own transform still applies)");
  cmd->callback([options] {
    if (options->wav.empty() == options->calibrate.empty())
      throw CLI::ValidationError("listen", "give a WAV file, - or --calibrate DIR");
    if ((options->adapt || options->adapt_full) && options->calibrate.empty())
      throw CLI::ValidationError(options->adapt ? "--adapt" : "--adapt-full",
                                 "goes with --calibrate DIR");
    Speaker speaker = options->speaker.empty() ? Speaker{} : read_speaker(options->speaker);
    if (options->no_accents) speaker.recognizer.accents = false;
    if (options->no_shift && speaker.recognizer.mllr == calibration_voices_mllr())
      speaker.recognizer.mllr.clear();
    ListenOptions listen_options = speaker.listen;
    listen_options.runner_up = !options->no_runner_up;
    if (!options->calibrate.empty()) {
      const auto recordings = read_calibration_set(options->calibrate);
      const std::string out =
          options->out.empty()
              ? (std::filesystem::path(options->calibrate) / "speaker.json").string()
              : options->out;
      RecognizerOptions unadapted;  // calibration starts from the model and the default shift
      unadapted.accents = speaker.recognizer.accents;
      if (options->no_shift) unadapted.mllr.clear();
      Recognizer recognizer(unadapted);
      std::optional<MllrOptions> adapt;
      if (options->adapt || options->adapt_full) adapt.emplace().full = options->adapt_full;
      const SpeakerProfile profile =
          calibrate_speaker(recognizer, recordings, listen_options, adapt);
      write_speaker_profile(out, profile);
      if (options->json) return print_json(to_json(profile));
      std::cout << "calibrated on " << recordings.size() << " recordings: max_normalized_gap "
                << profile.options.max_normalized_gap << " (was "
                << listen_options.max_normalized_gap << ")"
                << (profile.mllr.empty() ? "" : ", acoustic model adapted (MLLR)")
                << ", written to " << out << "\n";
      return;
    }
    if (options->wav != "-") {
      ListenResult result;
      if (speaker.default_recognizer()) {
        result = listen(options->wav, listen_options);
      } else {
        const Audio audio = read_utterance(options->wav);  // bad input before the model loads
        Recognizer adapted(speaker.recognizer);
        result = understand(adapted, audio, listen_options);
      }
      if (options->json) return print_json(to_json(result));
      return print_text(result);
    }
    AudioStream stream(std::cin, "stdin", options->rate);
    Recognizer recognizer(speaker.recognizer);
    VadOptions vad;
    vad.end_ms = options->end_ms;
    listen_live(stream, recognizer, listen_options, vad, [&](const LiveResult& live) {
      if (options->json) {
        std::cout << to_json(live).dump() << std::endl;
        return;
      }
      char when[64];
      std::snprintf(when, sizeof when, "[%.2f-%.2f s] ", live.start_s, live.end_s);
      std::cout << when;
      print_text(live.result);
      std::cout << std::flush;
    });
  });
}

}  // namespace cogil::cli
