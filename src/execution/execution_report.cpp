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

// Why a plan moves nothing, for the execution guard's refusal.
std::string not_approved(const Plan& plan) {
  if (plan.decision == Decision::learn) return plan.message;
  std::string verdicts;
  for (const Attempt& a : plan.attempts)
    verdicts += std::string(verdicts.empty() ? "" : ", ") + to_string(a.arm) + " " +
                (a.skipped.empty() ? to_string(a.rehearsal.verdict) : "not rehearsed");
  return "the rehearsal approved no motion (" + verdicts +
         "); --arm right|left forces an arm and records the run as forced";
}

}  // namespace

ExecutionReport execute_report(const RobotModel& robot, const Scene& scene, const Plan& plan,
                               const std::string& forced_arm, const ExecutionOptions& options,
                               const ExecutionSources& sources) {
  ExecutionReport report;
  report.document = plan_json(plan);
  const Box* target = scene.find_object(plan.command.object);
  if (!target) target = &scene.objects.front();
  Json guard = {{"forced", false}, {"approved", true}, {"rehearsal_verdict", "ok"}};
  if (forced_arm.empty()) {
    // The execution guard (issue 17): nothing runs that the rehearsal has not approved.
    if (plan.decision == Decision::learn || plan.decision == Decision::refuse)
      throw_input_error(sources.scene, "command", "\"" + plan.command.text + "\"",
                        "is not executed: " + not_approved(plan));
    report.result = execute_plan(robot, scene, *target, plan, options);
  } else {
    const Attempt& forced = forced_attempt(plan, forced_arm, sources);
    report.result = execute(robot, scene, *target, *arm_from_string(forced_arm), forced.motion,
                            forced.rehearsal.joint_path, options);
    guard = {{"forced", true},
             {"approved", forced.rehearsal.ok()},
             {"rehearsal_verdict", to_string(forced.rehearsal.verdict)}};
  }
  report.executed = true;
  report.document["execution"] = to_json(report.result, false);
  report.document["execution"].update(guard);
  return report;
}

}  // namespace cogil
