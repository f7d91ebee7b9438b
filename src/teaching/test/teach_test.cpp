// Teaching in process: what a behavior learned under a name nobody knows does when generated.
#include "teaching/teach.h"

#include <gtest/gtest.h>

#include "core/files.h"
#include "learning/cycles.h"
#include "learning/demo_sets.h"
#include "motion/task.h"

namespace cogil {
namespace {

// A bundled set, labelled with the name it is taught under here.
std::vector<DemonstrationFile> bundled(const std::string& set, const std::string& name) {
  for (const DemoSet& s : read_demo_sets(data_path("demos")))
    if (s.name == set) {
      std::vector<DemonstrationFile> files;
      for (Demonstration d : s.demonstrations) {
        d.behavior = name;
        files.push_back({set, d});
      }
      return files;
    }
  throw std::logic_error("no bundled set " + set);
}

TEST(Teaching, APeriodicDemonstrationMovesWithItsPeriodUnderAnyName) {
  const auto files = bundled("yoyo_cyclic", "bouncing");
  const Lesson lesson = learn_behavior("bouncing", files, {});
  ASSERT_EQ(lesson.kind, LessonKind::cycles);
  ASSERT_TRUE(lesson.behavior.models.rhythmic);
  EXPECT_EQ(to_json(lesson, false)["method"], "rhythmic_dmp");
  double demonstrated = 0;
  const auto cycles = split_cycles(files.front().demonstration).value();
  for (const Cycle& c : cycles)
    demonstrated += (c.demonstration.samples.back().t - c.demonstration.samples.front().t) /
                    double(cycles.size());
  Task task;
  task.target = {"yo-yo", Vec3(45, -30, -46), Vec3(6, 4, 6), "yellow"};
  const auto motion = generate_motion({lesson.behavior}, task, Vec3(45, -30, -20));
  ASSERT_EQ(motion.size(), 1u);
  EXPECT_EQ(motion[0].method, GenerationMethod::rhythmic_dmp);
  EXPECT_NEAR(oscillation_period(motion[0].trajectory), demonstrated, 0.05 * demonstrated);
  EXPECT_NEAR(motion[0].trajectory.duration(), double(cycles.size()) * demonstrated,
              0.1 * demonstrated + task.dt);
}

TEST(Teaching, ALiftGoesAsHighAsTheTeacherLiftedUnderAnyName) {
  const auto files = bundled("lifting", "hoisting");
  const Lesson lesson = learn_behavior("hoisting", files, {});
  ASSERT_EQ(lesson.behavior.pre, Condition::object_in_hand);
  ASSERT_TRUE(lesson.behavior.models.displacement);
  Vec3 taught = Vec3::Zero();
  for (const DemonstrationFile& f : files)
    taught += (f.demonstration.samples.back().hand - f.demonstration.samples.front().hand) /
              double(files.size());
  Task task;
  task.target = {"box", Vec3(45, -30, -46), Vec3(8, 8, 8), "yellow"};
  const Vec3 start(45, -30, -38);
  const auto motion = generate_motion({lesson.behavior}, task, start);
  ASSERT_EQ(motion.size(), 1u);
  const Vec3 moved = motion[0].trajectory.points.back() - start;
  EXPECT_GT(taught.z(), 5.0);
  EXPECT_LT((moved - taught).norm(), 1.0) << moved.transpose() << " vs " << taught.transpose();
}

}  // namespace
}  // namespace cogil
