#include "memory/behavior.h"

#include "core/error.h"

namespace cogil {

Behavior manual_behavior(std::string name, Features features) {
  Behavior b;
  b.name = std::move(name);
  b.pre = features.pre;
  b.internal = features.internal;
  b.post = features.post;
  return b;
}

Behavior manual_behavior(std::string name, int pre, int internal, int post) {
  const std::string where = "behavior '" + name + "'";
  return manual_behavior(std::move(name), {parse_condition(pre, where, "pre"),
                                           parse_internal(internal, where, "internal"),
                                           parse_condition(post, where, "post")});
}

LearnedModels parse_learned_models(const std::string& text, const std::string& where) {
  LearnedModels m;
  if (text.empty()) return m;
  const Json json = Json::parse(text, nullptr, false);
  if (json.is_discarded() || !json.is_object())
    throw_input_error(where, "original_model", "'" + text.substr(0, 40) + "'",
                      "is not a JSON object");
  const JsonField field(json, where + " original_model");
  if (field.has("dmp")) m.dmp = parse_dmp(field.at("dmp"));
  if (field.has("reproduction")) m.reproduction = parse_reproduction(field.at("reproduction"));
  if (field.has("rhythmic")) {
    m.rhythmic = parse_rhythmic_dmp(field.at("rhythmic"));
    m.cycles = field.has("cycles") ? field.at("cycles").integer() : 1;
  }
  if (field.has("displacement")) m.displacement = field.at("displacement").vec3();
  if (field.has("coaching") && field.at("coaching").has("push_offset"))
    m.push_offset = field.at("coaching").at("push_offset").vec3();
  return m;
}

}  // namespace cogil

namespace cogil {

Json to_json(const Behavior& b) {
  Json j = {{"id", b.id},
            {"name", b.name},
            {"pre", to_int(b.pre)},
            {"post", to_int(b.post)},
            {"internal", to_int(b.internal)},
            {"prerequisite", b.prerequisite ? Json(*b.prerequisite) : Json(nullptr)},
            {"demonstrations", b.demonstrations},
            {"source", b.source},
            {"created", b.created},
            {"cost", b.cost}};
  Json models = Json::object();
  auto add = [&](const char* key, const std::string& text) {
    if (text.empty()) return;
    const Json parsed = Json::parse(text, nullptr, false);
    models[key] = parsed.is_discarded() ? Json(text) : parsed;
  };
  add("original", b.original_model);
  add("latent", b.latent_model);
  add("projection", b.projection_matrix);
  if (!models.empty()) j["models"] = models;
  return j;
}

}  // namespace cogil
