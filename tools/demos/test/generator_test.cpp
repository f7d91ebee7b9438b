#include "tools/demos/generator.h"

#include <gtest/gtest.h>

#include "core/files.h"
#include "learning/features.h"

namespace cogil {
namespace {

const Box kBox{"box", Vec3(42, -12, -46), Vec3(18, 18, 12), "yellow"};
const TeacherStyle kStraight{"t1", 1.0, 0, Vec3(0, 0, 1), 0.3};
const TeacherStyle kArc{"t2", 1.2, 12, Vec3(0, 0, 1), 0.3};

TEST(Generator, SeededAndReproducible) {
  DemoGenerator a(7), b(7), c(8);
  const Demonstration x = a.reaching(kStraight, Arm::right, Vec3(10, -40, -10), kBox);
  const Demonstration y = b.reaching(kStraight, Arm::right, Vec3(10, -40, -10), kBox);
  const Demonstration z = c.reaching(kStraight, Arm::right, Vec3(10, -40, -10), kBox);
  EXPECT_EQ(to_json(x), to_json(y));
  EXPECT_NE(to_json(x), to_json(z));
}

TEST(Generator, DemonstrationsAreValidFiles) {
  DemoGenerator g(1);
  for (const Demonstration& d :
       {g.reaching(kArc, Arm::left, Vec3(10, 40, -10), kBox),
        g.pushing(kStraight, Arm::right, kBox, Vec3(0, 1, 0), 20),
        g.grasping(kArc, Arm::right, kBox), g.releasing(kStraight, Arm::right, kBox),
        g.lifting(kStraight, Arm::right, kBox, 15),
        g.yoyo_playing(kArc, Arm::right, Vec3(10, -40, -10), kBox),
        g.cyclic_yoyo(kStraight, Arm::right, kBox, 5)}) {
    const Demonstration back = parse_demonstration(to_json(d), d.behavior);
    EXPECT_EQ(to_json(back), to_json(d)) << d.behavior;
    EXPECT_GE(d.samples.size(), 30u) << d.behavior;
    EXPECT_LE(d.samples.size(), 250u) << d.behavior;
  }
}

TEST(Generator, DifferentStylesReachTheSameGoal) {
  // Fig 42: different starts and paths, the same end (the box).
  DemoGenerator g(3);
  const Demonstration straight = g.reaching(kStraight, Arm::right, Vec3(10, -40, -10), kBox);
  const Demonstration arc = g.reaching(kArc, Arm::right, Vec3(25, -55, 0), kBox);
  for (const Demonstration* d : {&straight, &arc})
    EXPECT_LT(distance_to_box(d->samples.back().hand, kBox.position, kBox.size), 6);
  // The arcing teacher bulges well away from the straight line from start to goal.
  const auto bulge = [](const Demonstration& d) {
    const Vec3 a = d.samples.front().hand, u = (d.samples.back().hand - a).normalized();
    double most = 0;
    for (const Sample& s : d.samples) {
      const Vec3 r = s.hand - a;
      most = std::max(most, (r - r.dot(u) * u).norm());
    }
    return most;
  };
  EXPECT_GT(bulge(arc), 6);
  EXPECT_LT(bulge(straight), 3);
}

TEST(Generator, PushMovesTheObjectAndGraspCarriesIt) {
  DemoGenerator g(5);
  const Demonstration push = g.pushing(kStraight, Arm::right, kBox, Vec3(0, -1, 0), 20);
  EXPECT_TRUE(push.target.end.isApprox(kBox.position + Vec3(0, -20, 0)));
  EXPECT_EQ(push.behavior, "pushing right");
  const Demonstration lift = g.lifting(kStraight, Arm::right, kBox, 15);
  EXPECT_NEAR(lift.target.end.z() - lift.target.start.z(), 15, 1.0);
}

}  // namespace
}  // namespace cogil
