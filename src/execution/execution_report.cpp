#include "execution/execution_report.h"

#include "core/error.h"
#include "executive/plan_report.h"

namespace cogil {

namespace {

const Attempt& forced_attempt(const Plan& plan, const std::string& arm,
                              const ExecutionSources& sources) {
  if (plan.decision == Decision::learn)
    throw_input_error(sources.scene, "--arm", arm, "cannot be forced: " + plan.message);
  if (!plan.command.also.empty())
    throw_input_error("command \"" + plan.command.text + "\"", "--arm", arm,
                      "cannot be forced on a command with two goals (each has its own arm)");
  const Attempt* forced = nullptr;
  for (const Attempt& a : plan.attempts)
    if (to_string(a.arm) == arm) forced = &a;
  if (!forced) throw_input_error(sources.library, "--arm", arm, "was not rehearsed");
  if (!forced->skipped.empty())
    throw_input_error(sources.library, "--arm", arm, "cannot be forced: it " + forced->skipped);
  return *forced;
}

}  // namespace

ExecutionReport execute_report(const RobotModel& robot, const Scene& scene, const Plan& plan,
                               const std::string& forced_arm, const ExecutionOptions& options,
                               const ExecutionSources& sources) {
  ExecutionReport report;
  report.document = plan_json(plan);
  const Box* target = scene.find_object(plan.command.object);
  if (!target) target = &scene.objects.front();
  if (forced_arm.empty()) {
    if (plan.decision == Decision::learn || plan.decision == Decision::refuse) {
      report.document["execution"] = nullptr;
      return report;
    }
    report.result = execute_plan(robot, scene, *target, plan, options);
  } else {
    const Attempt& forced = forced_attempt(plan, forced_arm, sources);
    report.result = execute(robot, scene, *target, *arm_from_string(forced_arm), forced.motion,
                            forced.rehearsal.joint_path, options);
  }
  report.executed = true;
  report.document["execution"] = to_json(report.result, false);
  return report;
}

}  // namespace cogil
