#include "teaching/teach.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "learning/csv.h"
#include "learning/cycles.h"
#include "learning/dtw.h"
#include "learning/segmentation.h"
#include "primitives/dmp.h"
#include "primitives/generation_method.h"
#include "primitives/reproduction.h"
#include "primitives/rhythmic_dmp.h"

namespace cogil {

using namespace teaching;

const char* to_string(LessonKind kind) {
  switch (kind) {
    case LessonKind::demonstrations:
      return "demonstrations";
    case LessonKind::segments:
      return "segments";
    case LessonKind::cycles:
      return "cycles";
  }
  return "?";
}

DemonstrationFile read_demonstration_file(const std::string& path) {
  const bool csv = path.size() > 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
  return {path, csv ? read_demonstration_csv(path) : read_demonstration(path)};
}

namespace {

// The segmentation's moving average over +-kSmoothing s (cut short at the ends, where the hand
// rests): the DMP is fitted to the motion, not to a depth camera's jitter, whose second
// derivative would swamp the forcing term.
Trajectory smoothed(const Trajectory& raw) {
  Trajectory t = raw;
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    while (raw.times[lo] < raw.times[i] - segmentation::kSmoothing) ++lo;
    while (hi + 1 < raw.size() && raw.times[hi + 1] <= raw.times[i] + segmentation::kSmoothing)
      ++hi;
    Vec3 sum = Vec3::Zero();
    for (std::size_t j = lo; j <= hi; ++j) sum += raw.points[j];
    t.points[i] = sum / double(hi - lo + 1);
  }
  return t;
}

[[noreturn]] void contradiction(const DemonstrationFile& f, const std::string& name,
                                const std::string& detail) {
  throw_input_error(f.path, "behavior", "'" + f.demonstration.behavior + "'",
                    "contradicts --behavior '" + name + "'" + detail);
}

std::vector<KnownBehavior> known_features(const std::vector<Behavior>& known,
                                          const std::string& name) {
  std::vector<KnownBehavior> out;
  for (const Behavior& b : known)
    if (!b.is_terminal() && b.name != name) out.push_back({b.name, b.features()});
  return out;
}

// A motion ending near where it started (Figs 95-96): the yo-yo player's hand back at the top.
bool looks_cyclic(const Demonstration& d) {
  const Eigen::Matrix3Xd p = hand_path(d);
  const double extent = (p.colwise() - p.col(0)).colwise().norm().maxCoeff();
  return (p.col(p.cols() - 1) - p.col(0)).norm() < generalization::kCyclicChord * extent;
}

std::string source_of(const std::vector<DemonstrationFile>& files) {
  std::set<std::string> sources;
  for (const auto& f : files) sources.insert(f.demonstration.source);
  return sources.size() == 1 ? *sources.begin() : "observation";
}

Json provenance(const std::vector<DemonstrationFile>& files) {
  Json j = {{"files", Json::array()}, {"teachers", Json::array()}, {"arms", Json::array()}};
  std::set<std::string> teachers, arms;
  for (const auto& f : files) {
    j["files"].push_back(f.path);
    if (!f.demonstration.teacher.empty()) teachers.insert(f.demonstration.teacher);
    arms.insert(to_string(f.demonstration.arm));
  }
  for (const auto& t : teachers) j["teachers"].push_back(t);
  for (const auto& a : arms) j["arms"].push_back(a);
  return j;
}

// A behavior with the hand at the object before and after (pre-condition and post-result 1)
// moves the object with the hand: a push.
bool pushes(const Behavior& b) {
  return b.pre == Condition::minimize_distance && b.post == Condition::minimize_distance;
}

// The way the demonstrations moved the object, as the nearest of the command's directions
// (eq 54's Parameter 2); zero when the object did not move.
Vec3 demonstrated_push(const std::vector<Demonstration>& examples) {
  Vec3 moved = Vec3::Zero();
  for (const Demonstration& e : examples) moved += e.target.end - e.target.start;
  Direction best = Direction::none;
  double along = 0;
  for (Direction d : {Direction::right, Direction::left, Direction::forward, Direction::backward})
    if (const double a = moved.dot(direction_vector(d)); a > along) along = a, best = d;
  return direction_vector(best);
}

// Experiment 1B: each coached push is an attempt at the point where the hand met the object
// (the start of the push), relative to the object's centre; it worked when the object moved
// kPushSuccess along the push direction.
std::optional<PushPointModel> fit_coaching(const Vec3& d,
                                           const std::vector<Demonstration>& examples) {
  if (d.isZero()) return std::nullopt;
  std::vector<PushAttempt> attempts;
  for (const Demonstration& e : examples) {
    const Vec3 moved = e.target.end - e.target.start;
    const Vec3& dir_e = d;
    const std::size_t k = std::max<std::size_t>(
        1, static_cast<std::size_t>(generalization::kEndFraction * e.samples.size()));
    Vec3 contact = Vec3::Zero();
    for (std::size_t i = 0; i < k; ++i) contact += e.samples[i].hand;
    const Box object{"", e.target.start, e.target.size, ""};
    attempts.push_back({contact / double(k) - object.centre(), moved.dot(dir_e) >= kPushSuccess});
  }
  const Box origin{"", Vec3(0, 0, -examples.front().target.size.z() / 2),
                   examples.front().target.size, ""};
  Expected<PushPointModel> fitted = fit_push_points(attempts, origin);
  if (!fitted) return std::nullopt;  // fewer than two successes: nothing to fit, nothing wrong
  return std::move(fitted).value();
}

Json coaching_json(const PushPointModel& m, const Vec3& d, const Vec3& size) {
  Json cov = Json::array();
  for (int r = 0; r < 3; ++r)
    cov.push_back({m.covariance(r, 0), m.covariance(r, 1), m.covariance(r, 2)});
  // Task::push_offset is relative to the centre of the pushed face (motion/task.h): the part on
  // the face; the part along the direction is where the hand joint sat before it (the Kinect's
  // hand joint is in the palm, behind the fingertips that touch).
  const Vec3 from_face = m.offset + d.cwiseProduct(size / 2);
  const double standoff = from_face.dot(d);
  return {{"mean_from_centre", to_json(m.offset)},
          {"covariance", cov},
          {"push_offset", to_json(from_face - standoff * d)},
          {"standoff", standoff},
          {"successes", m.successes},
          {"failures", m.failures}};
}

// RMS distance, cm, of the DMP's rollout from each fitted example's start to its end from the
// example as recorded.
double dmp_error(const Dmp& dmp, const std::vector<Trajectory>& fitted,
                 const std::vector<Trajectory>& recorded) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < fitted.size(); ++k) {
    const Trajectory& f = fitted[k];
    const Trajectory r =
        rollout(dmp, {f.points.front(), f.points.back(), f.duration(), 0.01, 0, 0});
    for (std::size_t i = 0; i < f.size(); ++i, ++n)
      sum += (position_at(r, f.times[i]) - recorded[k].points[i]).squaredNorm();
  }
  return std::sqrt(sum / double(std::max<std::size_t>(n, 1)));
}

// The latent space of the 3B record: PCA of the examples' displacements from their own means;
// the components keeping kLatentVariance of the variance, and a DMP over the coordinates
// x = C (y - y0) (padded to three with zeros).
std::pair<Json, Json> latent_models(const std::vector<Trajectory>& trajectories,
                                    const DmpOptions& options) {
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Trajectory& t : trajectories) {
    const Trajectory u = resample_uniform(t, generalization::kShapeSamples);
    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : u.points) mean += p;
    mean /= double(u.size());
    for (const Vec3& p : u.points) cov += (p - mean) * (p - mean).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const double total = std::max(eig.eigenvalues().sum(), 1e-12);
  Json components = Json::array(), explained = Json::array();
  int q = 0;
  double kept = 0;
  for (int k = 2; k >= 0 && (q == 0 || kept < kLatentVariance); --k, ++q) {
    const Vec3 c = eig.eigenvectors().col(k);
    components.push_back(to_json(c));
    explained.push_back(eig.eigenvalues()(k) / total);
    kept += eig.eigenvalues()(k) / total;
  }
  std::vector<Trajectory> latent;
  for (const Trajectory& t : trajectories) {
    Trajectory l;
    for (std::size_t i = 0; i < t.size(); ++i) {
      Vec3 x = Vec3::Zero();
      for (int k = 0; k < q; ++k)
        x[k] = eig.eigenvectors().col(2 - k).dot(t.points[i] - t.points[0]);
      l.push_back(t.times[i], x, t.gripper[i]);
    }
    latent.push_back(std::move(l));
  }
  const Json projection = {
      {"components", components}, {"explained", explained}, {"origin", "start"}};
  return {{{"dmp", to_json(learn_dmp(latent, options))}, {"dimensions", q}}, projection};
}

// Where the demonstrations ended relative to where they started, for a behavior that starts with
// the object in hand: it moves with the hand, so the start and not the object sets the goal (a
// lift goes as high as the teacher lifted). Post-result 1 means the hand ends at the object, so
// other behaviors' goals stay the object's. A fitted DMP's own start and goal give it, so that
// the DMP ends there (motion/generate.cpp).
std::optional<Vec3> demonstrated_displacement(const Behavior& b,
                                              const std::vector<Trajectory>& trajectories,
                                              const std::optional<Dmp>& dmp) {
  if (trajectories.empty() || b.pre != Condition::object_in_hand) return std::nullopt;
  if (dmp) return Vec3(dmp->goal - dmp->start);
  Vec3 moved = Vec3::Zero();
  for (const Trajectory& t : trajectories)
    moved += (t.points.back() - t.points.front()) / double(trajectories.size());
  return moved;
}

// The mean of the demonstrated cycles, each resampled uniformly in its own time and taken from its
// own start, closed by removing the drift from start to end: the one cycle eqs 19-22 are fitted
// to, with the cycles' mean period.
RhythmicDmp fit_rhythmic(const std::vector<Trajectory>& cycles) {
  constexpr std::size_t kSamples = 101;
  Trajectory mean;
  double period = 0;
  Vec3 start = Vec3::Zero();
  std::vector<Vec3> shape(kSamples, Vec3::Zero());
  for (const Trajectory& c : cycles) {
    const Trajectory u = resample_uniform(c, kSamples);
    for (std::size_t k = 0; k < kSamples; ++k)
      shape[k] += (u.points[k] - u.points.front()) / double(cycles.size());
    start += u.points.front() / double(cycles.size());
    period += c.duration() / double(cycles.size());
  }
  const Vec3 drift = shape.back() - shape.front();
  for (std::size_t k = 0; k < kSamples; ++k) {
    const double s = double(k) / double(kSamples - 1);
    mean.push_back(s * period, start + shape[k] - s * drift, 0);
  }
  return learn_rhythmic_dmp(mean);
}

void fit_models(Lesson& lesson, const std::vector<DemonstrationFile>& files) {
  Behavior& b = lesson.behavior;
  std::vector<Trajectory> raw, trajectories;
  double duration = 0;
  for (const Demonstration& e : lesson.examples) {
    raw.push_back(trajectory_of(e));
    trajectories.push_back(smoothed(raw.back()));
    duration += raw.back().duration();
  }
  Json original = {{"provenance", provenance(files)}};
  std::optional<Dmp> fitted;
  // Table 5: internal 0 is generated by an attractor or the gripper, which need no model; a
  // single demonstration keeps its DMP (it cannot show a shared shape, but may be reproduced).
  const bool shaped = b.internal == InternalConstraint::similar_dynamics ||
                      b.internal == InternalConstraint::same_trajectory || trajectories.size() == 1;
  const bool movable = std::all_of(trajectories.begin(), trajectories.end(),
                                   [](const Trajectory& t) { return t.size() >= 3; });
  if (shaped && movable) {
    DmpOptions options;
    options.basis_count = std::clamp(
        static_cast<int>(std::lround(kBasisPerSecond * duration / double(trajectories.size()))),
        kMinBasis, kMaxBasis);
    const Dmp& dmp = fitted.emplace(learn_dmp(trajectories, options));
    lesson.dmp_rms = dmp_error(dmp, trajectories, raw);
    original["dmp"] = to_json(dmp);
    original["rms_cm"] = lesson.dmp_rms;
    if (b.internal == InternalConstraint::same_trajectory)
      original["reproduction"] = to_json(learn_reproduction(trajectories));
    if (b.internal == InternalConstraint::similar_dynamics && lesson.kind == LessonKind::cycles) {
      original["rhythmic"] = to_json(fit_rhythmic(trajectories));
      original["cycles"] = trajectories.size();
    }
    if (b.internal == InternalConstraint::similar_dynamics ||
        b.internal == InternalConstraint::same_trajectory) {
      const auto [latent, projection] = latent_models(trajectories, options);
      b.latent_model = latent.dump();
      b.projection_matrix = projection.dump();
    }
  }
  if (const auto moved = demonstrated_displacement(b, trajectories, fitted))
    original["displacement"] = to_json(*moved);
  const Vec3 push = pushes(b) ? demonstrated_push(lesson.examples) : Vec3::Zero();
  if (b.source == "coaching") lesson.coaching = fit_coaching(push, lesson.examples);
  if (lesson.coaching)
    original["coaching"] =
        coaching_json(*lesson.coaching, push, lesson.examples.front().target.size);
  b.original_model = original.dump();
  b.models = parse_learned_models(b.original_model, "behavior '" + b.name + "'");
}

}  // namespace

Lesson learn_behavior(const std::string& name, const std::vector<DemonstrationFile>& files,
                      const std::vector<Behavior>& known) {
  if (name.empty()) throw_input_error("teach", "--behavior", "''", "is empty");
  if (files.empty()) throw_input_error("teach", "FILE", "", "is missing: no demonstrations given");
  Lesson lesson;
  lesson.files = files.size();
  std::vector<Demonstration> demos;
  const DemonstrationFile* mislabelled = nullptr;
  bool any_named = false;
  for (const DemonstrationFile& f : files) {
    demos.push_back(f.demonstration);
    if (f.demonstration.behavior == name) any_named = true;
    if (!f.demonstration.behavior.empty() && f.demonstration.behavior != name && !mislabelled)
      mislabelled = &f;
  }
  if (mislabelled && any_named) contradiction(*mislabelled, name, "");
  // A whole task's name is no stored behavior: a file labelled with one demonstrates that one.
  for (const Behavior& b : known)
    if (mislabelled && b.name == mislabelled->demonstration.behavior)
      contradiction(*mislabelled, name, " (a stored behavior of its own)");

  // No file names the behavior itself: they may demonstrate a whole sequence (Experiment 2).
  if (!any_named) {
    const Expected<std::vector<SegmentGroup>> recognized =
        recognize(demos, known_features(known, name));
    std::string why = recognized ? "" : " (the demonstrations do not split into the same segments)";
    const std::vector<SegmentGroup> groups = recognized ? *recognized : std::vector<SegmentGroup>{};
    const auto unknown = std::count_if(groups.begin(), groups.end(),
                                       [](const SegmentGroup& g) { return g.matches.empty(); });
    if (groups.size() >= 2 && unknown == 1) {
      lesson.kind = LessonKind::segments;
      for (const SegmentGroup& g : groups) {
        lesson.segments.push_back({g.features, g.matches});
        if (!g.matches.empty()) continue;
        for (const Segment& s : g.instances) lesson.examples.push_back(s.demonstration);
      }
    } else if (mislabelled) {
      if (why.empty())
        why = groups.size() < 2
                  ? " (it is one motion, not a sequence to segment)"
                  : " (not one new behavior among stored ones: " + std::to_string(unknown) +
                        " of " + std::to_string(groups.size()) + " segments are unknown)";
      contradiction(*mislabelled, name, why);
    }
  }
  if (lesson.kind == LessonKind::demonstrations) {
    lesson.examples = demos;
    if (demos.size() == 1 && looks_cyclic(demos.front())) {
      // Without a repeated motion it stays one demonstration of the behavior.
      if (const auto cycles = split_cycles(demos.front()); cycles && cycles->size() >= 2) {
        lesson.kind = LessonKind::cycles;
        lesson.examples.clear();
        for (const Cycle& c : *cycles) lesson.examples.push_back(c.demonstration);
      }
    }
  }
  lesson.scores = score(lesson.examples);
  lesson.features = generalize(lesson.scores);
  Behavior& b = lesson.behavior;
  b.name = name;
  b.pre = lesson.features.pre;
  b.internal = lesson.features.internal;
  b.post = lesson.features.post;
  b.demonstrations = static_cast<int>(files.size());
  b.source = source_of(files);
  fit_models(lesson, files);
  return lesson;
}

Lesson teach(BehaviorLibrary& library, const std::string& name,
             const std::vector<DemonstrationFile>& files) {
  Lesson lesson = learn_behavior(name, files, library.behaviors());
  if (const auto old = library.find(name); old && old->is_terminal())
    throw_input_error(library.path(), "--behavior", "'" + name + "'",
                      "is a built-in behavior and cannot be taught");
  lesson.behavior = library.store_all({lesson.behavior}).front();
  return lesson;
}

Json scores_json(const FeatureScores& s) {
  return {{"pre", s.pre}, {"internal", s.internal}, {"post", s.post}};
}

Json to_json(const Lesson& lesson, bool stored) {
  const Behavior& b = lesson.behavior;
  Json models = Json::array();
  const Json original = b.original_model.empty() ? Json::object() : Json::parse(b.original_model);
  for (const char* key : {"dmp", "reproduction", "rhythmic", "coaching"})
    if (original.contains(key)) models.push_back(key);
  if (!b.latent_model.empty()) models.push_back("latent");
  if (!b.projection_matrix.empty()) models.push_back("projection");
  Json j = {
      {"behavior", b.name},
      {"demonstrations", lesson.files},
      {"scores", scores_json(lesson.scores)},
      {"features", features_json(b.features())},
      {"stored", stored},
      {"kind", to_string(lesson.kind)},
      {"examples", lesson.examples.size()},
      {"source", b.source},
      {"method", to_string(method_for(b.internal, b.post, false, b.pre == Condition::object_in_hand,
                                      b.models.rhythmic.has_value()))},
      {"models", models},
      {"dmp_rms_cm", lesson.dmp_rms}};
  if (stored) j["id"] = b.id;
  if (lesson.kind == LessonKind::segments) {
    j["segments"] = Json::array();
    for (const SegmentSummary& s : lesson.segments)
      j["segments"].push_back({{"features", features_json(s.features)}, {"matches", s.matches}});
  }
  if (original.contains("coaching")) j["coaching"] = original["coaching"];
  return j;
}

}  // namespace cogil
