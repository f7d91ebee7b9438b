#include "tools/demos/generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cogil {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPalm = 2.5;  // cm from the hand joint to the palm's surface touching an object

// Rounds to 1 / scale (the files then print 31.47, not 31.470000000000002).
double round_to(double x, double scale) {
  return std::round(x * scale) / scale;
}

// Minimum-jerk position profile (Flash and Hogan 1985): human point-to-point reaching.
double minimum_jerk(double u) {
  return u * u * u * (10 - 15 * u + 6 * u * u);
}

struct Timed {
  MotionPart part;
  double begin = 0, end = 0;
  Vec3 from = Vec3::Zero();
};

Vec3 position(const Timed& p, double t, const TeacherStyle& teacher) {
  const double u = std::clamp((t - p.begin) / (p.end - p.begin), 0.0, 1.0);
  switch (p.part.kind) {
    case MotionPart::Kind::hold:
      return p.from;
    case MotionPart::Kind::move: {
      const Vec3 delta = p.part.to - p.from;
      Vec3 at = p.from + minimum_jerk(u) * delta;
      if (p.part.arc && teacher.arc_height > 0 && delta.norm() > 1e-9) {
        // Bulge perpendicular to the path, growing with the path's length up to 30 cm.
        Vec3 side = teacher.arc_direction -
                    teacher.arc_direction.dot(delta.normalized()) * delta.normalized();
        if (side.norm() > 1e-9) {
          const double scale = std::min(1.0, delta.norm() / 30.0);
          at += teacher.arc_height * scale * std::sin(kPi * minimum_jerk(u)) * side.normalized();
        }
      }
      return at;
    }
    case MotionPart::Kind::stroke: {
      // A yo-yo throw: the hand drops by the amplitude and rises again, moving forward a little
      // as it throws; `drift` moves the stroke's end.
      const double a = p.part.amplitude;
      const double phase = 2 * kPi * u;
      return p.from + u * p.part.drift +
             Vec3(0.15 * a * std::sin(phase), 0, -a * (1 - std::cos(phase)) / 2);
    }
  }
  return p.from;
}

}  // namespace

Vec3 grasp_point(const Box& object) {
  return object.centre();
}

DemoGenerator::DemoGenerator(std::uint64_t seed, SensorModel sensor)
    : rng_(seed), sensor_(std::move(sensor)) {}

// From the engine's raw bits, not std::uniform_real_distribution, whose algorithm the standard
// leaves to each library: the bundled sets come out the same with any compiler.
double DemoGenerator::uniform(double lo, double hi) {
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

double DemoGenerator::normal(double sigma) {  // Box-Muller
  const double u1 = 1.0 - uniform(0, 1), u2 = uniform(0, 1);
  return sigma * std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
}

Demonstration DemoGenerator::render(const TeacherStyle& teacher, Arm arm, const Vec3& start,
                                    const std::vector<MotionPart>& script, const Box& object) {
  std::vector<Timed> timed;
  double clock = 0;
  Vec3 at = start;
  for (const MotionPart& part : script) {
    Timed p{part, clock, clock + part.duration * teacher.pace, at};
    timed.push_back(p);
    clock = p.end;
    at = position(p, p.end, teacher);
  }
  const double total = clock;

  // Slow sway: two sinusoids per axis with random frequencies (0.3-1.5 Hz) and phases.
  Eigen::Matrix<double, 3, 2> freq, phase;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 2; ++j) freq(k, j) = uniform(0.3, 1.5), phase(k, j) = uniform(0, 2 * kPi);
  const auto sway = [&](double t) {
    Vec3 s;
    for (int k = 0; k < 3; ++k)
      s[k] = teacher.tremor * (0.7 * std::sin(2 * kPi * freq(k, 0) * t + phase(k, 0)) +
                               0.5 * std::sin(2 * kPi * freq(k, 1) * t + phase(k, 1)));
    return s;
  };

  Demonstration demo;
  demo.teacher = teacher.name;
  demo.arm = arm;
  demo.source = sensor_.source;
  demo.target = {object.name, object.position, object.position, object.size};
  Vec3 object_at = object.position;
  Vec3 held_offset = Vec3::Zero();
  bool held = false;
  std::size_t part = 0;
  const double dt = 1.0 / sensor_.rate;
  const auto frames = static_cast<long>(std::ceil(total / dt));
  for (long f = 0; f <= frames; ++f) {
    double t = std::min(f * dt, total);
    const bool edge = f == 0 || f == frames;
    if (!edge) {
      if (uniform(0, 1) < sensor_.drop_rate) continue;
      t += normal(sensor_.time_jitter);
    }
    while (part + 1 < timed.size() && t >= timed[part].end) ++part;
    const Vec3 hand = position(timed[part], t, teacher);
    const int grip = timed[part].part.grip;
    if (grip && !held) held_offset = object_at - hand;
    held = grip == 1;
    if (held) object_at = hand + held_offset;
    Sample s;
    s.t = round_to(t, 1000);
    if (!demo.samples.empty() && s.t <= demo.samples.back().t) continue;
    const Vec3 seen = hand + sway(t) +
                      Vec3(normal(sensor_.depth_jitter), normal(sensor_.lateral_jitter),
                           normal(sensor_.lateral_jitter));
    s.hand = Vec3(round_to(seen.x(), 100), round_to(seen.y(), 100), round_to(seen.z(), 100));
    s.grip = grip;
    demo.samples.push_back(s);
  }
  for (int k = 0; k < 3; ++k) demo.target.end[k] = round_to(object_at[k], 100);
  return demo;
}

Demonstration DemoGenerator::reaching(const TeacherStyle& t, Arm arm, const Vec3& start,
                                      const Box& object) {
  // A straight teacher comes to the near face, an arcing one over the top (two styles, Exp 1A).
  const Vec3 goal =
      t.arc_height > 0 ? object.position + Vec3(uniform(-2, 2), uniform(-2, 2), object.size.z() + 3)
                       : object.position + Vec3(-object.size.x() / 2 - 3, uniform(-3, 3),
                                                object.size.z() / 2 + uniform(-2, 2));
  const double duration = 0.9 + (goal - start).norm() / 35.0 + uniform(-0.15, 0.15);
  MotionPart rest{MotionPart::Kind::hold, uniform(0.2, 0.35)};
  MotionPart reach{MotionPart::Kind::move, duration};
  reach.to = goal;
  reach.arc = true;
  MotionPart stay{MotionPart::Kind::hold, uniform(0.25, 0.4)};
  Demonstration d = render(t, arm, start, {rest, reach, stay}, object);
  d.behavior = "reaching";
  return d;
}

Demonstration DemoGenerator::pushing(const TeacherStyle& t, Arm arm, const Box& object,
                                     const Vec3& direction, double distance) {
  const Vec3 dir = direction.normalized();
  const double half =
      std::abs(dir.x()) * object.size.x() / 2 + std::abs(dir.y()) * object.size.y() / 2;
  const Vec3 lateral(-dir.y(), dir.x(), 0);
  const Vec3 contact = object.position - (half + kPalm) * dir +
                       Vec3(0, 0, std::min(object.size.z() / 2, 8.0) + uniform(-2, 2)) +
                       uniform(-3, 3) * lateral;
  const double gap = uniform(0.5, 2.5);
  MotionPart rest{MotionPart::Kind::hold, uniform(0.25, 0.4)};
  MotionPart push{MotionPart::Kind::move, 1.0 + distance / 25.0 + uniform(-0.1, 0.2)};
  push.to = contact + distance * dir + Vec3(0, 0, uniform(-1, 1));
  MotionPart stay{MotionPart::Kind::hold, uniform(0.25, 0.4)};
  Demonstration d = render(t, arm, contact - gap * dir, {rest, push, stay}, object);
  d.behavior = dir.y() > 0.5 ? "pushing left" : dir.y() < -0.5 ? "pushing right" : "pushing";
  for (int k = 0; k < 3; ++k)
    d.target.end[k] = round_to(object.position[k] + distance * dir[k], 100);
  return d;
}

Demonstration DemoGenerator::grasping(const TeacherStyle& t, Arm arm, const Box& object) {
  const Vec3 g = grasp_point(object);
  const Vec3 start = g + Vec3(uniform(-2, 2), uniform(-2, 2), uniform(3, 6));
  MotionPart rest{MotionPart::Kind::hold, uniform(0.2, 0.3)};
  MotionPart approach{MotionPart::Kind::move, uniform(0.5, 0.7)};
  approach.to = g + Vec3(uniform(-0.5, 0.5), uniform(-0.5, 0.5), uniform(-0.5, 0.5));
  MotionPart settle{MotionPart::Kind::hold, uniform(0.2, 0.35)};
  MotionPart close{MotionPart::Kind::hold, uniform(0.4, 0.6), 1};
  Demonstration d = render(t, arm, start, {rest, approach, settle, close}, object);
  d.behavior = "grasping";
  return d;
}

Demonstration DemoGenerator::releasing(const TeacherStyle& t, Arm arm, const Box& object) {
  const Vec3 g = grasp_point(object);
  MotionPart hold{MotionPart::Kind::hold, uniform(0.35, 0.5), 1};
  MotionPart open{MotionPart::Kind::hold, uniform(0.25, 0.35), 0};
  MotionPart away{MotionPart::Kind::move, uniform(0.6, 0.8), 0};
  away.to = g + Vec3(uniform(-3, 0), uniform(-2, 2), uniform(10, 14));
  MotionPart stay{MotionPart::Kind::hold, uniform(0.2, 0.3), 0};
  Demonstration d = render(t, arm, g, {hold, open, away, stay}, object);
  d.behavior = "releasing";
  return d;
}

Demonstration DemoGenerator::lifting(const TeacherStyle& t, Arm arm, const Box& object,
                                     double height) {
  const Vec3 g = grasp_point(object);
  MotionPart hold{MotionPart::Kind::hold, uniform(0.25, 0.4), 1};
  MotionPart lift{MotionPart::Kind::move, 0.8 + height / 40.0 + uniform(-0.1, 0.1), 1};
  lift.to = g + Vec3(uniform(-1.5, 1.5), uniform(-1.5, 1.5), height);
  MotionPart stay{MotionPart::Kind::hold, uniform(0.25, 0.4), 1};
  Demonstration d = render(t, arm, g, {hold, lift, stay}, object);
  d.behavior = "lifting";
  return d;
}

std::vector<MotionPart> DemoGenerator::yoyo_throws(int count, double amplitude, double period) {
  std::vector<MotionPart> parts;
  for (int c = 0; c < count; ++c) {
    MotionPart s{MotionPart::Kind::stroke, period * uniform(0.9, 1.1), 1};
    s.amplitude = amplitude * uniform(0.88, 1.12);
    s.drift = Vec3(uniform(-1.5, 1.5), uniform(-1.5, 1.5), uniform(-1, 1));
    parts.push_back(s);
  }
  return parts;
}

Demonstration DemoGenerator::yoyo_playing(const TeacherStyle& t, Arm arm, const Vec3& start,
                                          const Box& yoyo) {
  const Vec3 g = grasp_point(yoyo);
  MotionPart rest{MotionPart::Kind::hold, uniform(0.15, 0.25)};
  MotionPart reach{MotionPart::Kind::move, 1.0 + (g - start).norm() / 40.0 + uniform(-0.1, 0.1)};
  reach.to = g + Vec3(uniform(-0.5, 0.5), uniform(-0.5, 0.5), uniform(-0.5, 0.5));
  reach.arc = true;
  MotionPart settle{MotionPart::Kind::hold, uniform(0.4, 0.5)};
  MotionPart close{MotionPart::Kind::hold, uniform(0.35, 0.45), 1};
  MotionPart lift{MotionPart::Kind::move, uniform(0.6, 0.75), 1};
  lift.to = g + Vec3(uniform(-2, 2), uniform(-2, 2), uniform(22, 26));
  std::vector<MotionPart> script = {rest, reach, settle, close, lift};
  for (const MotionPart& p : yoyo_throws(2, uniform(18, 22), uniform(0.85, 1.0)))
    script.push_back(p);
  Demonstration d = render(t, arm, start, script, yoyo);
  d.behavior = "yo-yo playing";
  return d;
}

Demonstration DemoGenerator::cyclic_yoyo(const TeacherStyle& t, Arm arm, const Box& yoyo,
                                         int cycles) {
  const Vec3 start = grasp_point(yoyo);
  std::vector<MotionPart> script = {MotionPart{MotionPart::Kind::hold, uniform(0.25, 0.35), 1}};
  for (const MotionPart& p : yoyo_throws(cycles, uniform(18, 22), uniform(0.85, 0.95))) {
    script.push_back(p);
    script.push_back(MotionPart{MotionPart::Kind::hold, uniform(0.0, 0.12), 1});
  }
  script.push_back(MotionPart{MotionPart::Kind::hold, uniform(0.2, 0.3), 1});
  Demonstration d = render(t, arm, start, script, yoyo);
  d.behavior = "yo-yo motion";
  return d;
}

}  // namespace cogil
