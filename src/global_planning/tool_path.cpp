#include "global_planning/tool_path.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <algorithm>
#include <cmath>
#include <mutex>

#include "core/error.h"
#include "rehearsal/collision.h"

namespace cogil {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Vec3 point_of(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1], v->values[2]};
}

// Is the tool point reachable with the hand down, every link clear by the margin?
class ToolPointValidity : public ob::StateValidityChecker {
 public:
  ToolPointValidity(const ob::SpaceInformationPtr& si, const RobotModel& robot, Arm arm,
                    const Scene& scene, const Box& target, double margin)
      : ob::StateValidityChecker(si),
        robot_(robot),
        arm_(arm),
        options_([margin] {
          RehearsalOptions o;
          o.obstacle_margin = margin;
          return o;
        }()),
        checker_(robot, arm, scene, target, options_),
        seed_(robot.arm(arm).home) {}

  bool isValid(const ob::State* state) const override {
    IkOptions ik;
    ik.restarts = 4;
    ik.position_tolerance = 0.05;
    const IkResult r = inverse_kinematics(
        robot_, arm_, ToolTarget{point_of(state), kToolDown, true}, seed_, ws_, ik);
    if (!r.success) return false;
    CollisionReport report;
    return checker_.check(r.q, false, Vec3::Zero(), report) == Verdict::ok;
  }

 private:
  const RobotModel& robot_;
  Arm arm_;
  RehearsalOptions options_;
  mutable CollisionChecker checker_;
  mutable KinematicsWorkspace ws_;
  JointVector seed_;
};

}  // namespace

void GlobalPlanOptions::validate() const {
  if (!(time_budget > 0))
    throw_input_error("global planner", "time budget", std::to_string(time_budget),
                      "s is not positive");
}

Expected<std::vector<Vec3>> plan_tool_path(const RobotModel& robot, Arm arm, const Vec3& from,
                                           const Vec3& to, const Scene& scene, const Box& target,
                                           const GlobalPlanOptions& options) {
  options.validate();
  // OMPL seeds every sampler from one process-wide generator, which setSeed resets: a search on
  // another thread between the reset and this search's samplers would take this search's seeds.
  // One search at a time, so that each repeats (a two-goal command's arms, a sweep's cases).
  static std::mutex one_search;
  const std::lock_guard lock(one_search);
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(options.seed);
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);  // the table in front of the robot, up to above the shoulders
  const Vec3 lo = from.cwiseMin(to) - Vec3(40, 40, 10), hi = from.cwiseMax(to) + Vec3(40, 40, 40);
  for (int i = 0; i < 3; ++i) bounds.setLow(i, lo[i]), bounds.setHigh(i, hi[i]);
  bounds.setLow(2, std::max(lo.z(), scene.table_z + 1.0));
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr si = setup.getSpaceInformation();
  const auto validity =
      std::make_shared<ToolPointValidity>(si, robot, arm, scene, target, options.margin);
  setup.setStateValidityChecker(validity);
  si->setStateValidityCheckingResolution(options.resolution / space->getMaximumExtent());
  setup.setPlanner(std::make_shared<og::RRTConnect>(si));
  ob::ScopedState<> start(space), goal(space);
  for (int i = 0; i < 3; ++i) start[i] = from[i], goal[i] = to[i];
  setup.setStartAndGoalStates(start, goal);
  const std::string arm_name = "the " + std::string(to_string(arm)) + " arm";
  if (!validity->isValid(start.get())) return Unexpected{arm_name + " does not start clear"};
  if (!validity->isValid(goal.get())) return Unexpected{arm_name + "'s goal is not clear"};
  const ob::PlannerStatus status = setup.solve(options.time_budget);
  if (status != ob::PlannerStatus::EXACT_SOLUTION)
    return Unexpected{"no collision-free way for the " + std::string(to_string(arm)) +
                      " arm within " + std::to_string(options.time_budget) + " s"};
  og::PathGeometric& path = setup.getSolutionPath();
  og::PathSimplifier simplifier(si);
  simplifier.shortcutPath(path);
  simplifier.smoothBSpline(path, 3);
  if (!path.check()) simplifier.reduceVertices(path);  // smoothing may cut a corner too close
  if (!path.check())
    return Unexpected{"the " + std::string(to_string(arm)) + " arm's smoothed way is not clear"};
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    points.push_back(point_of(path.getState(i)));
  return points;
}

Trajectory timed_path(const std::vector<Vec3>& path, const GlobalPlanOptions& options,
                      double gripper) {
  std::vector<double> along{0};
  for (std::size_t i = 1; i < path.size(); ++i)
    along.push_back(along.back() + (path[i] - path[i - 1]).norm());
  const double length = along.back();
  const double duration = std::max(0.5, length / options.speed);
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / options.dt)));
  Trajectory t;
  std::size_t seg = 0;
  for (int k = 0; k <= steps; ++k) {
    const double s = double(k) / steps;
    const double progress = s * s * s * (10 - 15 * s + 6 * s * s);  // minimum jerk
    const double at = progress * length;
    while (seg + 2 < path.size() && along[seg + 1] < at) ++seg;
    const double span = std::max(along[seg + 1] - along[seg], 1e-12);
    const double u = std::clamp((at - along[seg]) / span, 0.0, 1.0);
    t.push_back(s * duration, path[seg] + u * (path[seg + 1] - path[seg]), gripper);
  }
  t.points.back() = path.back();
  return t;
}

}  // namespace cogil
