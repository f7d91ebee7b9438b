#include "executive/plan_report.h"

namespace cogil {

Json sequence_json(const Command& command, const SequenceResult& result) {
  Json j = {{"command", command.text},
            {"parsed", to_json(command)},
            {"sequence", result.sequence},
            {"missing", result.missing}};
  if (!result.reason.empty()) j["reason"] = result.reason;
  if (!result.sequence.empty()) j["cost"] = result.cost;
  return j;
}

Json attempt_json(const Attempt& a) {
  Json j = {{"arm", to_string(a.arm)}, {"verdict", to_string(a.rehearsal.verdict)}};
  if (!a.rehearsal.ok()) {
    j["via_point"] = a.rehearsal.via_point;
    if (!a.rehearsal.behavior.empty()) j["behavior"] = a.rehearsal.behavior;
    if (!a.rehearsal.link.empty()) j["link"] = a.rehearsal.link;
    if (!a.rehearsal.obstacle.empty()) j["with"] = a.rehearsal.obstacle;
    if (!a.skipped.empty()) j["reason"] = a.skipped;
  }
  return j;
}

Json plan_json(const Plan& plan) {
  Json j = sequence_json(plan.command, plan.sequence);
  j["attempts"] = Json::array();
  for (const Attempt& a : plan.attempts) j["attempts"].push_back(attempt_json(a));
  j["decision"] = to_string(plan.decision);
  j["missing"] = plan.missing;
  j["message"] = plan.message;
  j["trajectory"] = Json::array();
  for (std::size_t i = 0; i < plan.motion.size(); ++i) {
    const BehaviorMotion& m = plan.motion[i];
    Json points = Json::array();
    for (std::size_t k = 0; k < m.trajectory.size(); ++k) {
      const Vec3& p = m.trajectory.points[k];
      points.push_back({p.x(), p.y(), p.z(), m.trajectory.gripper[k]});
    }
    j["trajectory"].push_back({{"behavior", m.behavior},
                               {"method", to_string(m.method)},
                               {"arm", to_string(plan.motion_arms[i])},
                               {"points", points}});
  }
  return j;
}

}  // namespace cogil
