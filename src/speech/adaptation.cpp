#include "speech/adaptation.h"

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/read_file.h"
#include "speech/mllr.h"
#include "speech/pronunciation.h"
#include "speech/speaker.h"
#include "speech/wav.h"

namespace cogil {
namespace {

namespace fs = std::filesystem;

// Debian's sphinxtrain keeps its programs out of PATH.
constexpr const char* kSphinxTrain = "/usr/lib/sphinxtrain";

std::string sphinxtrain(const std::string& program) {
  return (fs::path(kSphinxTrain) / program).string();
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

struct WorkDir {
  fs::path path;
  WorkDir() {
    std::string pattern = (fs::temp_directory_path() / "cogil-mllr-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make a folder in /tmp");
    path = pattern;
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  ~WorkDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

// Runs one step; on failure throws with the program's name and the last line of its log.
void step(const std::vector<std::string>& argv, const fs::path& log) {
  if (run_program(argv, "", log.string()) == 0) return;
  std::istringstream lines(file_contents(log).value_or(""));
  std::string last, line;
  while (std::getline(lines, line))
    if (!line.empty()) last = line;
  throw std::runtime_error(fs::path(argv[0]).filename().string() + " failed" +
                           (last.empty() ? "" : ": " + last));
}

// The model's feat.params as option -> value ("-feat" -> "1s_c_d_dd").
std::map<std::string, std::string> feature_parameters(const fs::path& file) {
  std::map<std::string, std::string> params;
  std::istringstream in(file_contents(file).value_or(""));
  for (std::string name, value; in >> name >> value;) params[name] = value;
  return params;
}

// The lines for `entries` ("the(2) DH IY") as the recogniser's dictionary has them: the full
// dictionary's and the accent variants after them (grammar_dictionary).
std::string dictionary_lines(const fs::path& dict, const std::vector<AdaptationSentence>& all) {
  std::map<std::string, std::string> wanted;
  std::vector<std::string> words;
  for (const AdaptationSentence& s : all)
    for (const std::string& e : s.entries) {
      wanted[e];
      words.emplace_back(dictionary_word(e));
    }
  std::istringstream in(grammar_dictionary(file_contents(dict).value_or(""), words, true));
  for (std::string line; std::getline(in, line);) {
    const auto it = wanted.find(line.substr(0, line.find_first_of(" \t")));
    if (it != wanted.end()) it->second = line;
  }
  std::string out;
  for (const auto& [entry, line] : wanted) {
    if (line.empty()) throw std::runtime_error("the dictionary has no entry " + entry);
    out += line + "\n";
  }
  return out;
}

std::uint32_t read_u32(std::istream& in, bool swap) {
  std::uint32_t v = 0;
  in.read(reinterpret_cast<char*>(&v), 4);
  return swap ? __builtin_bswap32(v) : v;
}

}  // namespace

std::string missing_adaptation_tool() {
  for (const char* p : {"bw", "mllr_solve", "mllr_transform"})
    if (access(sphinxtrain(p).c_str(), X_OK) != 0) return sphinxtrain(p) + " (sphinxtrain)";
  if (!on_path("sphinx_fe")) return "sphinx_fe (sphinxbase-utils)";
  if (!on_path("pocketsphinx_mdef_convert")) return "pocketsphinx_mdef_convert (pocketsphinx)";
  return "";
}

void write_mixture_weights(const std::string& sendump, const std::string& out) {
  std::ifstream in(sendump, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + sendump);
  const auto bad = [&](const std::string& why) { throw std::runtime_error(sendump + ": " + why); };
  // A title and header lines, each a length-prefixed string, until a zero length. The first
  // length tells the byte order: no header line is longer than 64 KB.
  bool swap = false;
  std::uint32_t first = read_u32(in, false);
  if (first > 65536) swap = true, first = __builtin_bswap32(first);
  std::map<std::string, long> header;
  for (std::uint32_t n = first; in && n > 0; n = read_u32(in, swap)) {
    if (n > 65536) bad("a header line longer than 64 KB");
    std::string text(n, '\0');
    in.read(text.data(), n);
    std::istringstream words(text.c_str());
    std::string key;
    long value = 0;
    if (words >> key >> value) header[key] = value;
  }
  if (!in) bad("ends inside its header");
  const long features = header.count("feature_count") ? header["feature_count"] : 0;
  const long shift = header.count("mixw_shift") ? header["mixw_shift"] : 10;
  if (header["cluster_count"] != 0 || (header.count("cluster_bits") && header["cluster_bits"] != 8))
    bad("clustered weights are not supported");
  const std::uint32_t codewords = read_u32(in, swap), senones = read_u32(in, swap);
  if (!in || features < 1 || features > 8 || codewords == 0 || codewords > 4096 || senones == 0 ||
      senones > (1u << 20))
    bad("an unexpected size (features, codewords, senones)");
  // Stored by feature, codeword, senone; written by senone, feature, codeword.
  std::vector<unsigned char> bytes(static_cast<std::size_t>(features) * codewords * senones);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!in) bad("ends before its weights");
  std::vector<float> weights(bytes.size());
  for (long f = 0; f < features; ++f)
    for (std::uint32_t c = 0; c < codewords; ++c)
      for (std::uint32_t s = 0; s < senones; ++s) {
        const std::size_t from = (static_cast<std::size_t>(f) * codewords + c) * senones + s;
        const std::size_t to = (static_cast<std::size_t>(s) * features + f) * codewords + c;
        weights[to] =
            static_cast<float>(std::pow(1.0001, -static_cast<double>(bytes[from] << shift)));
      }
  // SphinxTrain's s3 file: a text header padded so that the data start on 4 bytes, a byte-order
  // word, the three sizes and their product, then the floats.
  std::string head = "s3\nversion 1.0\n";
  const std::size_t misaligned = (head.size() + std::strlen("endhdr\n")) % 4;
  head += std::string(misaligned ? 4 - misaligned : 0, ' ') + "endhdr\n";
  std::ofstream o(out, std::ios::binary);
  o.write(head.data(), static_cast<std::streamsize>(head.size()));
  const std::uint32_t words[5] = {0x11223344u, senones, static_cast<std::uint32_t>(features),
                                  codewords, static_cast<std::uint32_t>(weights.size())};
  o.write(reinterpret_cast<const char*>(words), sizeof words);
  o.write(reinterpret_cast<const char*>(weights.data()),
          static_cast<std::streamsize>(weights.size() * sizeof(float)));
  if (!o) throw std::runtime_error("cannot write " + out);
}

std::string estimate_mllr(const std::string& model_dir,
                          const std::vector<AdaptationSentence>& sentences,
                          const MllrOptions& options) {
  if (const std::string tool = missing_adaptation_tool(); !tool.empty())
    throw std::runtime_error("speaker adaptation needs " + tool);
  if (sentences.empty()) throw std::runtime_error("no sentences to adapt to");
  const fs::path hmm = fs::path(model_dir) / "en-us";
  const WorkDir work;
  const fs::path& w = work.path;
  write_mixture_weights((hmm / "sendump").string(), (w / "mixture_weights").string());
  step({"pocketsphinx_mdef_convert", "-text", (hmm / "mdef").string(), (w / "mdef.txt").string()},
       w / "mdef.log");
  std::ofstream ids(w / "fileids"), transcription(w / "transcription");
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    const std::string id = "s" + std::to_string(i);
    write_wav((w / (id + ".wav")).string(), Audio{sentences[i].samples_16k, kRecognizerRate});
    ids << id << "\n";
    transcription << "<s>";
    for (const std::string& e : sentences[i].entries) transcription << " " << e;
    transcription << " </s> (" << id << ")\n";
  }
  ids.close();
  transcription.close();
  // The base is read before any work: a malformed one fails at once.
  const std::optional<MllrTransform> base =
      options.base.empty() ? std::nullopt : std::optional(parse_mllr(options.base));
  fs::path means = hmm / "means";
  if (base) {
    if (!(std::ofstream(w / "base_mllr") << options.base))
      throw std::runtime_error("cannot write " + (w / "base_mllr").string());
    means = w / "base_means";
    step({sphinxtrain("mllr_transform"), "-inmeanfn", (hmm / "means").string(), "-outmeanfn",
          means.string(), "-mllrmat", (w / "base_mllr").string()},
         w / "transform.log");
  }
  std::ofstream(w / "dict") << dictionary_lines(fs::path(model_dir) / "cmudict-en-us.dict",
                                                sentences);
  const fs::path params = hmm / "feat.params";
  step({"sphinx_fe", "-argfile", params.string(), "-samprate", std::to_string(kRecognizerRate),
        "-c", (w / "fileids").string(), "-di", w.string(), "-do", w.string(), "-ei", "wav", "-eo",
        "mfc", "-mswav", "yes"},
       w / "fe.log");
  // bw takes the front end's feature options; the tied-mixture kind names its codebook mapping.
  auto features = feature_parameters(params);
  std::vector<std::string> bw = {sphinxtrain("bw"),
                                 "-moddeffn",
                                 (w / "mdef.txt").string(),
                                 "-meanfn",
                                 means.string(),
                                 "-varfn",
                                 (hmm / "variances").string(),
                                 "-mixwfn",
                                 (w / "mixture_weights").string(),
                                 "-tmatfn",
                                 (hmm / "transition_matrices").string(),
                                 "-dictfn",
                                 (w / "dict").string(),
                                 "-fdictfn",
                                 (hmm / "noisedict").string(),
                                 "-ctlfn",
                                 (w / "fileids").string(),
                                 "-lsnfn",
                                 (w / "transcription").string(),
                                 "-cepdir",
                                 w.string(),
                                 "-accumdir",
                                 w.string(),
                                 "-ts2cbfn",
                                 features["-model"] == "ptm"    ? ".ptm."
                                 : features["-model"] == "semi" ? ".semi."
                                                                : ".cont.",
                                 "-timing",
                                 "no"};
  for (const char* option : {"-feat", "-svspec", "-agc", "-cmn", "-varnorm", "-cmninit"})
    if (features.count(option)) bw.insert(bw.end(), {option, features[option]});
  // Beams wider than bw's 1e-100: a slow voice unlike the model's lost its alignment ("final
  // state not reached"). At 1e-250 bw's backward pass can underflow and abort on the whole set
  // ("prior_beta[j] > 0": "drop the object to the left" in two calibration voices), so each
  // narrower beam is tried in turn.
  const std::vector<const char*> beams = {"1e-250", "1e-200", "1e-150", "1e-100"};
  std::string first_failure;
  for (const char* beam : beams) {
    std::vector<std::string> argv = bw;
    argv.insert(argv.end(), {"-abeam", beam, "-bbeam", beam});
    try {
      step(argv, w / "bw.log");
      first_failure.clear();
      break;
    } catch (const std::runtime_error& e) {
      if (first_failure.empty()) first_failure = e.what();
    }
  }
  if (!first_failure.empty()) throw std::runtime_error(first_failure + " (at every beam)");
  std::vector<std::string> solve = {
      sphinxtrain("mllr_solve"),    "-meanfn",   means.string(), "-varfn",
      (hmm / "variances").string(), "-accumdir", w.string(),     "-outmllrfn",
      (w / "mllr_matrix").string()};
  if (!options.full) solve.insert(solve.end(), {"-mllrmult", "no"});
  step(solve, w / "mllr.log");
  const std::string matrix = file_contents(w / "mllr_matrix").value_or("");
  if (matrix.empty()) throw std::runtime_error("mllr_solve wrote no transform");
  return base ? to_text(compose(parse_mllr(matrix), *base)) : matrix;
}

}  // namespace cogil
