#include "learning/demo_sets.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/files.h"
#include "core/json_field.h"
#include "learning/features.h"

namespace cogil {

namespace {

// The demonstration's JSON with one sample a line: small diffs when the sets are regenerated.
std::string one_sample_a_line(const Demonstration& demo) {
  Json j = to_json(demo);
  const Json samples = j["samples"];
  j.erase("samples");
  std::string text = j.dump();
  text.pop_back();  // the closing brace
  text += ",\n\"samples\": [\n";
  for (std::size_t i = 0; i < samples.size(); ++i)
    text += "  " + samples[i].dump() + (i + 1 < samples.size() ? ",\n" : "\n");
  return text + "]}\n";
}
}  // namespace

void write_demo_sets(const std::vector<DemoSet>& sets, const std::string& directory) {
  namespace fs = std::filesystem;
  Json index = {{"generator", "cogil learning_make_demos"}, {"sets", Json::array()}};
  for (const DemoSet& set : sets) {
    fs::create_directories(fs::path(directory) / set.name);
    Json entry = {{"name", set.name},
                  {"behavior", set.behavior},
                  {"note", set.note},
                  {"expected", features_json(set.expected)},
                  {"files", Json::array()}};
    for (std::size_t i = 0; i < set.demonstrations.size(); ++i) {
      char file[32];
      std::snprintf(file, sizeof file, "%02zu.json", i + 1);
      const fs::path path = fs::path(directory) / set.name / file;
      std::ofstream out(path);
      if (!out) throw_input_error(path.string(), "", "", "cannot be written");
      out << one_sample_a_line(set.demonstrations[i]);
      entry["files"].push_back(set.name + "/" + file);
    }
    index["sets"].push_back(entry);
  }
  std::ofstream out(fs::path(directory) / "index.json");
  out << index.dump(2) << "\n";
}

std::vector<DemoSet> read_demo_sets(const std::string& directory) {
  const std::string index_path = directory + "/index.json";
  const Json index = read_json_file(index_path);
  const JsonField sets_field = JsonField(index, index_path).at("sets");
  std::vector<DemoSet> sets;
  for (std::size_t i = 0; i < sets_field.size(); ++i) {
    const JsonField s = sets_field.at(i);
    DemoSet set;
    set.name = s.at("name").string();
    set.behavior = s.at("behavior").string();
    set.note = s.has("note") ? s.at("note").string() : "";
    const JsonField e = s.at("expected");
    set.expected = {parse_condition(e.at("pre").integer(), index_path, "expected.pre"),
                    parse_internal(e.at("internal").integer(), index_path, "expected.internal"),
                    parse_condition(e.at("post").integer(), index_path, "expected.post")};
    const JsonField files = s.at("files");
    for (std::size_t k = 0; k < files.size(); ++k)
      set.demonstrations.push_back(read_demonstration(directory + "/" + files.at(k).string()));
    sets.push_back(std::move(set));
  }
  return sets;
}

}  // namespace cogil
