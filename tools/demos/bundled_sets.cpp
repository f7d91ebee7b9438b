#include "tools/demos/bundled_sets.h"

#include "core/types.h"
#include "tools/demos/generator.h"

namespace cogil {
namespace {

Box box(const std::string& name, double x, double y, double z, const Vec3& size) {
  return Box{name, Vec3(x, y, z), size, "yellow"};
}

const Vec3 kBoxSize(18, 18, 12);  // Experiment 1's yellow box
const Vec3 kYoyoSize(6, 4, 6);    // a yo-yo: 6 cm across, 4 cm thick
const Vec3 kCubeSize(8, 8, 8);
constexpr double kTable = -46;

// Teachers: a quick straight reacher, a slower one who arcs over the top, and one who swings
// out to the side (Fig 42).
const TeacherStyle kT1{"t1", 1.0, 0, Vec3(0, 0, 1), 0.3};
const TeacherStyle kT2{"t2", 1.25, 12, Vec3(0, 0, 1), 0.35};
const TeacherStyle kT3{"t3", 0.85, 9, Vec3(0, 1, 0.4), 0.25};

Vec3 mirrored(const Vec3& p, Arm arm) {
  return arm == Arm::left ? Vec3(p.x(), -p.y(), p.z()) : p;
}

// A start on the arm's side of the body about `distance` cm from the object's surface (rejection
// sampling). Sets spread their distances, like Fig 42's scattered circles.
Vec3 start_near(DemoGenerator& g, Arm arm, const Box& object, double distance) {
  for (;;) {
    const Vec3 p = mirrored(Vec3(g.uniform(0, 35), g.uniform(-60, -15), g.uniform(-35, 5)), arm);
    if (std::abs(distance_to_box(p, object.position, object.size) - distance) < 2) return p;
  }
}

// `count` start distances spread evenly over 20-50 cm, in a shuffled order.
std::vector<double> spread(DemoGenerator& g, int count) {
  std::vector<double> d;
  for (int i = 0; i < count; ++i) d.push_back(20 + 30.0 * i / std::max(1, count - 1));
  for (int i = count - 1; i > 0; --i)
    std::swap(d[static_cast<std::size_t>(i)],
              d[static_cast<std::size_t>(g.uniform(0, i + 1 - 1e-9))]);
  return d;
}

DemoSet reaching_set(DemoGenerator& g) {
  DemoSet set{"reaching",
              "reaching",
              "Experiment 1A, Figs 53-54: two locations, both arms, two styles",
              table1(0, 0, 1),
              {}};
  for (Arm arm : kArms)
    for (const Vec3& at : {Vec3(42, -12, kTable), Vec3(48, 10, kTable)}) {
      const Box object = box("box", at.x(), at.y(), at.z(), kBoxSize);
      const std::vector<double> distances = spread(g, 4);
      for (int k = 0; k < 4; ++k)
        set.demonstrations.push_back(
            g.reaching(k % 2 ? kT2 : kT1, arm,
                       start_near(g, arm, object, distances[static_cast<std::size_t>(k)]), object));
    }
  return set;
}

const Vec3 kPushLocations[] = {
    {45, -20, kTable}, {40, 0, kTable}, {50, 12, kTable}, {38, -35, kTable}};

DemoSet pushing_set(DemoGenerator& g, double sign, int count, const std::string& suffix) {
  const std::string name = sign > 0 ? "pushing left" : "pushing right";
  DemoSet set{(sign > 0 ? "pushing_left" : "pushing_right") + suffix,
              name,
              suffix.empty() ? "Experiment 1A, Figs 55-56" : "Experiment 1B coaching, Table 26",
              table1(1, 0, 1),
              {}};
  for (int i = 0; i < count; ++i) {
    const Vec3& at = kPushLocations[i % 4];
    const Arm arm = suffix.empty() ? (i % 2 ? Arm::left : Arm::right) : Arm::right;
    const TeacherStyle& t = i / 4 ? kT2 : kT1;
    set.demonstrations.push_back(g.pushing(t, arm, box("box", at.x(), at.y(), at.z(), kBoxSize),
                                           Vec3(0, sign, 0), g.uniform(15, 25)));
  }
  return set;
}

const Vec3 kYoyoLocations[] = {
    {35, -30, kTable}, {42, -22, kTable}, {48, -35, kTable}, {38, -15, kTable}, {45, -28, kTable}};

template <typename Make>
DemoSet five(const std::string& name, const std::string& behavior, const std::string& note,
             Features expected, Make make) {
  DemoSet set{name, behavior, note, expected, {}};
  for (int i = 0; i < 5; ++i) set.demonstrations.push_back(make(i, kYoyoLocations[i]));
  return set;
}

}  // namespace

std::vector<DemoSet> bundled_demo_sets(std::uint64_t seed) {
  DemoGenerator g(seed);
  SensorModel encoders;  // physical coaching: the robot's own joint encoders, no camera
  encoders.source = "coaching";
  encoders.lateral_jitter = encoders.depth_jitter = 0.05;
  encoders.drop_rate = 0;
  encoders.time_jitter = 0;
  DemoGenerator coached(seed + 1, encoders);
  TeacherStyle steady = kT1;  // a robot arm moved by hand does not sway like a free hand
  steady.tremor = 0.1;

  std::vector<DemoSet> sets;
  sets.push_back(reaching_set(g));
  DemoSet reach_coached{
      "reaching_coaching", "reaching", "Table 25 physical coaching", table1(0, 0, 1), {}};
  const std::vector<double> coached_distances = spread(coached, 4);
  for (int i = 0; i < 4; ++i) {
    const Box object = box("box", 42 + 4 * (i / 2), -12 + 6 * (i % 2), kTable, kBoxSize);
    reach_coached.demonstrations.push_back(coached.reaching(
        i % 2 ? kT2 : steady, Arm::right,
        start_near(coached, Arm::right, object, coached_distances[static_cast<std::size_t>(i)]),
        object));
  }
  sets.push_back(reach_coached);
  sets.push_back(pushing_set(g, +1, 8, ""));
  sets.push_back(pushing_set(g, -1, 8, ""));
  sets.push_back(pushing_set(coached, +1, 4, "_coaching"));
  sets.push_back(pushing_set(coached, -1, 4, "_coaching"));
  sets.push_back(five("grasping", "grasping", "Experiment 2's grasping of the yo-yo",
                      table1(1, 0, 3), [&](int i, const Vec3& at) {
                        return g.grasping(i % 2 ? kT2 : kT1, Arm::right,
                                          box("yo-yo", at.x(), at.y(), at.z(), kYoyoSize));
                      }));
  sets.push_back(five("releasing", "releasing", "Table 4's releasing", table1(3, 0, 4),
                      [&](int i, const Vec3& at) {
                        return g.releasing(i % 2 ? kT2 : kT1, Arm::right,
                                           box("cube", at.x(), at.y(), at.z(), kCubeSize));
                      }));
  // Table 4 stores lifting as {0, 0, 1} by hand; generalized from demonstrations that hold the
  // object from start to end, Table 2's criteria give "object in hand" at both ends.
  sets.push_back(five("lifting", "lifting", "Table 4's lifting (the object stays in hand)",
                      table1(3, 0, 3), [&](int i, const Vec3& at) {
                        return g.lifting(i % 2 ? kT2 : kT1, Arm::right,
                                         box("cube", at.x(), at.y(), at.z(), kCubeSize),
                                         g.uniform(15, 20));
                      }));
  // The yo-yo motion: Experiment 2's text ("the pre-condition ... minimize the distance between
  // the hand and the Yo-Yo and close the hand, the internal constraint is to keep similar
  // dynamics, and the Post-Result is to close the hand") and Fig 97, not Table 4's {3, 2, 0}.
  const std::vector<double> yoyo_distances = spread(g, 5);
  sets.push_back(five("yoyo_playing", "yo-yo playing",
                      "Experiment 2, Fig 69: reaching, grasping, yo-yo motion at five locations; "
                      "expected = the yo-yo motion segment",
                      table1(3, 1, 3), [&](int i, const Vec3& at) {
                        const Box yoyo = box("yo-yo", at.x(), at.y(), at.z(), kYoyoSize);
                        const double d = yoyo_distances[static_cast<std::size_t>(i)];
                        return g.yoyo_playing(i % 3 == 2 ? kT3 : kT1, Arm::right,
                                              start_near(g, Arm::right, yoyo, d), yoyo);
                      }));
  DemoSet cyclic{"yoyo_cyclic",
                 "yo-yo motion",
                 "Chapter V, Figs 95-97: five yo-yo motions in one demonstration",
                 table1(3, 1, 3),
                 {}};
  cyclic.demonstrations.push_back(
      g.cyclic_yoyo(kT1, Arm::right, box("yo-yo", 40, -25, -20, kYoyoSize), 5));
  sets.push_back(cyclic);
  return sets;
}

}  // namespace cogil
