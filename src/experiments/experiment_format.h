// experiments: formatting shared by the experiments' tables (experiments.cpp, learning_experiments.cpp,
// experiment_2.cpp). Internal to the apps module.
#pragma once

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "experiments/experiments.h"
#include "core/json_field.h"
#include "learning/features.h"

namespace cogil::experiment_format {

inline std::string num(double v, int digits = 4) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

inline std::string str(const Features& f) {
  return "{" + std::to_string(f.pre) + ", " + std::to_string(f.internal) + ", " +
         std::to_string(f.post) + "}";
}

inline std::string vec(const Vec3& v, int digits = 2) {
  return "{" + num(v.x(), digits) + ", " + num(v.y(), digits) + ", " + num(v.z(), digits) + "}";
}

inline Json features_json(const Features& f) {
  return {{"pre", f.pre}, {"internal", f.internal}, {"post", f.post}};
}

template <std::size_t N>
inline std::string list(const std::array<double, N>& a, std::size_t n = N, const char* sep = " ") {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += (i ? sep : "") + num(a[i]);
  return s;
}

inline Json attempts_json(const Plan& plan) {
  Json out = Json::array();
  for (const Attempt& a : plan.attempts) {
    Json j = {{"arm", a.arm}, {"verdict", to_string(a.rehearsal.verdict)}};
    if (!a.rehearsal.ok()) j["via_point"] = a.rehearsal.via_point;
    out.push_back(j);
  }
  return out;
}

inline std::string verdicts(const Plan& plan) {
  std::string s;
  for (const Attempt& a : plan.attempts)
    s += (s.empty() ? "" : "; ") + a.arm + ": " + to_string(a.rehearsal.verdict);
  return s;
}

inline Scene scene_with(const Box& object) {
  Scene scene;
  scene.objects.push_back(object);
  return scene;
}

inline std::vector<Behavior> with_terminals(std::vector<Behavior> learned) {
  const std::vector<Behavior> table4 = experiment_behaviors();
  std::vector<Behavior> all(table4.begin(), table4.begin() + 2);  // "starting", "ending"
  for (Behavior& b : learned) all.push_back(std::move(b));
  return all;
}

inline Trajectory trajectory_of(const Demonstration& d) {
  Trajectory t;
  for (const Sample& s : d.samples) t.push_back(s.t - d.samples.front().t, s.hand, s.grip);
  return t;
}

}  // namespace cogil::experiment_format
