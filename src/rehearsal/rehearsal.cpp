#include "rehearsal/rehearsal.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <thread>

#include "core/beside.h"

#include "rehearsal/arms.h"
#include "rehearsal/collision.h"

namespace cogil {

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::ok:
      return "ok";
    case Verdict::out_of_workspace:
      return "out_of_workspace";
    case Verdict::unreachable:
      return "unreachable";
    case Verdict::collision_object:
      return "collision_object";
    case Verdict::collision_obstacle:
      return "collision_obstacle";
    case Verdict::collision_arm:
      return "collision_arm";
  }
  return "?";
}

std::string describe(Verdict verdict) {
  switch (verdict) {
    case Verdict::ok:
      return "can carry out the task";
    case Verdict::out_of_workspace:
      return "the target is out of its working space";
    case Verdict::unreachable:
      return "cannot reach the box";
    case Verdict::collision_object:
      return "would collide with the object";
    case Verdict::collision_obstacle:
      return "would collide with the obstacle";
    case Verdict::collision_arm:
      return "would collide with the other arm";
  }
  return "?";
}

bool in_workspace(const WorkspaceParameters& w, const Vec3& p) {
  return p.squaredNorm() < w.length_shoulder * w.length_shoulder + w.length_arm * w.length_arm &&
         p.x() * p.x() + p.y() * p.y() > w.length_shoulder * w.length_shoulder;
}

bool in_arm_workspace(const WorkspaceParameters& w, const Vec3& shoulder, const Vec3& p) {
  return (p - shoulder).norm() < w.length_arm &&
         p.x() * p.x() + p.y() * p.y() > w.length_shoulder * w.length_shoulder;
}

namespace {

// Eq 74 for a hand that hangs straight down (the push orientation): the wrist, a hand length above
// the manipulation point, must lie within the upper arm + forearm of this arm's shoulder. As
// printed, about the base origin and with the whole arm, the test is the same for both arms.
struct ArmReach {
  Vec3 shoulder;
  double hand = 0, arm = 0;
};

// The arm's length is its links' up to the end-effector (for six joints P2-P3-P4-P6).
ArmReach arm_reach(const RobotModel& model, Arm arm) {
  KinematicsWorkspace ws;
  const ArmModel& a = model.arm(arm);
  forward_kinematics(model, arm, a.home, ws);
  const auto& p = ws.joint_positions;
  ArmReach reach{p[1], (ws.tool_position - p[a.dof - 1]).norm(), 0};
  for (const ArmLink& l : a.links)
    if (l.to < a.dof) reach.arm += (p[l.to] - p[l.from]).norm();
  return reach;
}

bool reachable_region(const ArmReach& r, const WorkspaceParameters& w, const Vec3& p) {
  const Vec3 wrist = p - kToolDown * r.hand;
  return (wrist - r.shoulder).norm() < r.arm &&
         p.x() * p.x() + p.y() * p.y() > w.length_shoulder * w.length_shoulder;  // eq 75
}

// Whether no link can fail a check at fraction t of the joint-space motion between two via points:
// each link's points move at most t * reach from the first and (1 - t) * reach from the second,
// and it has room for that from either (kSlack covers the rounding of the samples).
bool clear_sample(const LinkDistances& before, const LinkDistances& after,
                  const LinkDistances& reach, std::size_t links, double t) {
  constexpr double kSlack = 1e-9;
  for (std::size_t l = 0; l < links; ++l)
    if (!(before[l] - t * reach[l] > kSlack || after[l] - (1 - t) * reach[l] > kSlack))
      return false;
  return true;
}

// Which samples of the motion between two via points are left out (RehearsalOptions::
// skip_clear_samples): conservative advancement, the same outcome with fewer checks. Where the box
// that holds the links at both ends, grown by how far they can bend off their chords, clears
// everything, every sample, the via point's own too (CollisionChecker::swept_clear); else the
// samples that no link can reach a failing check from either end (clear_sample). A push moves the
// target at every sample, so its samples are all checked.
struct SampleSkip {
  bool any = false, all = false;
  LinkDistances room_before{}, room_after{}, reach{};

  bool skips(int s, int steps, std::size_t links) const {
    return any && (all || (s < steps && clear_sample(room_before, room_after, reach, links,
                                                     static_cast<double>(s) / steps)));
  }
};

SampleSkip sample_skip(const CollisionChecker& checker, const ArmCapsules& before,
                       const ArmCapsules& after, const JointVector& dq, int steps,
                       const BehaviorMotion& m, const RehearsalOptions& options) {
  SampleSkip skip;
  skip.any = options.skip_clear_samples && !m.pushes_target;
  if (!skip.any) return skip;
  const bool moves = steps > 1;  // else the via point alone is checked
  skip.all = checker.swept_clear(moves ? before : after, after,
                                 moves ? checker.sweep_bend(dq) : LinkDistances{}, m.touches_target,
                                 m.holds_target);
  if (!skip.all && moves) {
    skip.room_before = checker.clearance(before, m.touches_target, m.holds_target);
    skip.room_after = checker.clearance(after, m.touches_target, m.holds_target);
    skip.reach = checker.sweep_reach(dq);
  }
  return skip;
}

// How long the checks wait for the helper to begin the walk before they walk it themselves: a warm
// helper begins within about 2 us, a sleeping one takes 20-60 us to wake.
constexpr std::chrono::microseconds kWalkPatience{5};

// Cache-line aligned, as the walk, the checks and the hand-off's flags: no line holds what one
// thread writes and the other uses (it made no measurable difference here; it costs nothing).
struct alignas(64) Pose {
  JointVector q;        // eq 76's answer (the closest pose on a miss)
  ArmPoints points;     // its joints' and tool point's positions
  double largest_miss;  // the worst miss so far, this via point's included
};

// Eqs 74-76 along the path: each via point's working-space test and eq 76's answer, warm-started
// from the previous via point's. It needs nothing of the checks, so it may run ahead of them on
// another thread (rehearse()).
class alignas(64) PathWalk {
 public:
  PathWalk(const RobotModel& model, Arm arm, bool pushes, const RehearsalOptions& options)
      : model_(model),
        arm_(arm),
        a_(model.arm(arm)),
        workspace_(model.workspace(arm)),
        reach_(arm_reach(model, arm)),
        pushes_(pushes),
        options_(options),
        ik_(options.ik),
        q_(a_.home) {}

  // Via point k (point j of m): false where the rehearsal ends (verdict(), via_point()).
  bool next(const BehaviorMotion& m, std::size_t j, int k, Pose& pose) {
    const Vec3& p = m.trajectory.points[j];
    if (!reachable_region(reach_, workspace_, p))  // eqs 74-75, about this arm's shoulder
      return end(Verdict::out_of_workspace, k);
    // The workspace holds the forward kinematics of q_ once eq 76 has run (it leaves it there).
    ik_.seed_in_workspace = !first_;
    ik_.damping = first_ ? IkOptions{}.damping : options_.ik.damping;
    // The first via point's seed is home. Within a run of misses the seed is the last miss's
    // closest pose, and the run's first miss had its attempt from home: a six-joint arm's
    // closest pose is isolated, and home finds it again (3B: within 2.5e-4 rad for 811 of 827
    // misses); a redundant arm's lies on a self-motion.
    ik_.from_home = options_.ik.from_home && !first_ && (!missed_before_ || a_.redundant());
    const IkResult ik =
        inverse_kinematics(model_, arm_, ToolTarget{p, kToolDown, true}, q_, ws_, ik_);  // eq 76
    missed_before_ = !ik.success;
    if (!ik.success && ik.position_error > largest_miss_) {
      largest_miss_ = ik.position_error;
      worst_ = k;
    }
    q_ = ik.q;
    first_ = false;
    pose.q = ik.q;
    pose.points = arm_points(ws_, a_.dof);
    pose.largest_miss = largest_miss_;
    if (!pushes_ && largest_miss_ > options_.reach_tolerance) return end(Verdict::unreachable, k);
    return true;
  }
  // Where next() ended the rehearsal, after the poses before it (and this one's, if unreachable).
  Verdict verdict() const { return verdict_; }
  int via_point() const { return via_point_; }
  double largest_miss() const { return largest_miss_; }
  int worst() const { return worst_; }

 private:
  bool end(Verdict v, int k) {
    verdict_ = v;
    via_point_ = k;
    return false;
  }

  const RobotModel& model_;
  Arm arm_;
  const ArmModel& a_;
  const WorkspaceParameters workspace_;
  const ArmReach reach_;
  bool pushes_;
  const RehearsalOptions& options_;
  IkOptions ik_;
  KinematicsWorkspace ws_;
  JointVector q_;
  bool first_ = true, missed_before_ = false;
  double largest_miss_ = 0;
  int worst_ = -1;
  Verdict verdict_ = Verdict::ok;
  int via_point_ = -1;
};

// Eqs 77-80 at each via point's pose and along the joint-space motion from the previous one.
class alignas(64) PathChecks {
 public:
  PathChecks(const RobotModel& model, Arm arm, const Scene& scene, const Box& target,
             const RehearsalOptions& options)
      : checker_(model, arm, scene, target, options), a_(model.arm(arm)), options_(options) {}

  // The checks up to via point k of m at `pose`: false where one fails (verdict(), report()).
  bool next(const BehaviorMotion& m, int k, const Pose& pose) {
    const JointVector from = first_ ? pose.q : q_;
    const int steps =
        first_ ? 1
               : std::max(
                     1, static_cast<int>(std::ceil(largest_motion(previous_, pose.points, a_.dof) /
                                                   options_.swept_step)));
    const ArmCapsules after = link_capsules(a_, pose.points);
    const SampleSkip skip =
        sample_skip(checker_, previous_links_, after, pose.q - from, steps, m, options_);
    previous_ = pose.points;
    previous_links_ = after;
    for (int s = 1; s <= steps; ++s) {
      if (skip.skips(s, steps, a_.links.size())) continue;
      const double t = static_cast<double>(s) / steps;
      const JointVector qs = from + (pose.q - from) * t;
      ++checks_;
      // At the pose itself its links are known, and forward kinematics gives the same bits.
      const Verdict v = qs == pose.q ? checker_.check_at(after, pose.points[a_.dof],
                                                         m.pushes_target, m.push_direction, report_,
                                                         m.touches_target, m.holds_target)
                                     : checker_.check(qs, m.pushes_target, m.push_direction,
                                                      report_, m.touches_target, m.holds_target);
      if (v != Verdict::ok) {
        verdict_ = v;
        via_point_ = k;
        return false;
      }
      if (idle_via_point_ < 0 && checker_.idle_arm_contact().link[0]) idle_via_point_ = k;
    }
    q_ = pose.q;
    first_ = false;
    return true;
  }
  Verdict verdict() const { return verdict_; }
  int via_point() const { return via_point_; }
  const CollisionReport& report() const { return report_; }
  int checks() const { return checks_; }
  // Where the arm first met the idle arm, -1 if never: judged once all else passes.
  int idle_via_point() const { return idle_via_point_; }
  const CollisionChecker& checker() const { return checker_; }

 private:
  CollisionChecker checker_;
  const ArmModel& a_;
  const RehearsalOptions& options_;
  JointVector q_;
  ArmPoints previous_{};        // of q_, once a via point is passed
  ArmCapsules previous_links_;  // the links there
  bool first_ = true;
  CollisionReport report_;
  int checks_ = 0, idle_via_point_ = -1;
  Verdict verdict_ = Verdict::ok;
  int via_point_ = -1;
};

// f(m, j, k) for point j of motion m, via point k of the whole motion, in order while f returns
// true; the via point where f stopped, or the count of via points.
template <typename F>
int for_each_via_point(const std::vector<BehaviorMotion>& motion, F&& f) {
  int k = 0;
  for (const BehaviorMotion& m : motion)
    for (std::size_t j = 0; j < m.trajectory.size(); ++j, ++k)
      if (!f(m, j, k)) return k;
  return k;
}

const std::string& behavior_at(const std::vector<BehaviorMotion>& motion, int k) {
  for (const BehaviorMotion& m : motion) {
    if (k < static_cast<int>(m.trajectory.size())) return m.behavior;
    k -= static_cast<int>(m.trajectory.size());
  }
  return motion.back().behavior;
}

// The poses that a rehearsal's walk hands to its checks, kept for the thread's next rehearsal:
// fresh memory's misses cost about 5 %.
std::vector<Pose>& pose_buffer() {
  thread_local std::vector<Pose> poses;
  return poses;
}

// The rehearsal from the walk and the checks that ran on its poses: the first via point where
// either ended it (the walk's tests come first at a via point), else the end of the motion.
// `passed` holds the poses the checks passed; `checked` is the one they failed at, if they did.

Rehearsal outcome(const std::vector<BehaviorMotion>& motion, const BehaviorMotion* push,
                  const PathWalk& walk, const PathChecks& checks, std::vector<JointVector>&& passed,
                  const Pose& checked, int k_end, const RehearsalOptions& options) {
  Rehearsal out;
  out.joint_path = std::move(passed);
  out.checks = checks.checks();
  const CollisionChecker& checker = checks.checker();
  out.target_displacement = checker.displacement();
  const auto failed = [&](Verdict v, int via_point, const std::string* behavior = nullptr) {
    out.verdict = v;
    out.via_point = via_point;
    out.behavior = behavior ? *behavior : behavior_at(motion, via_point);
    return out;
  };
  if (checks.verdict() != Verdict::ok) {
    out.largest_miss = checked.largest_miss;
    out.link = checks.report().link;
    out.obstacle = checks.report().box;
    return failed(checks.verdict(), checks.via_point());
  }
  out.largest_miss = walk.largest_miss();
  if (walk.verdict() != Verdict::ok) return failed(walk.verdict(), walk.via_point());
  if (push && checker.displacement().dot(push->push_direction) < options.push_success)
    return walk.worst() >= 0 ? failed(Verdict::unreachable, walk.worst())
                             : failed(Verdict::unreachable, k_end - 1, &push->behavior);
  if (checks.idle_via_point() >= 0) {
    out.link = checker.idle_arm_contact().link;
    out.obstacle = checker.idle_arm_contact().box;
    return failed(Verdict::collision_arm, checks.idle_via_point());
  }
  return out;
}

}  // namespace

Rehearsal rehearse(const RobotModel& model, Arm arm, const std::vector<BehaviorMotion>& motion,
                   const Scene& scene, const Box& target, const RehearsalOptions& options) {
  const BehaviorMotion* push = nullptr;
  std::size_t via_points = 0;
  for (const BehaviorMotion& m : motion) {
    if (m.pushes_target && !push) push = &m;
    via_points += m.trajectory.size();
  }
  PathWalk walk(model, arm, push != nullptr, options);
  std::vector<JointVector> passed;
  passed.reserve(via_points);
  // One after the other, via point by via point.
  const auto in_turn = [&](PathChecks& checks) {
    Pose pose;
    const int k = for_each_via_point(motion, [&](const BehaviorMotion& m, std::size_t j, int k) {
      if (!walk.next(m, j, k, pose) || !checks.next(m, k, pose)) return false;
      passed.push_back(pose.q);
      return true;
    });
    return outcome(motion, push, walk, checks, std::move(passed), pose, k, options);
  };
  using Beside = RehearsalOptions::Beside;
  if (options.beside == Beside::never || via_points < 2 ||
      (options.beside == Beside::where_close && !close_beside_pays())) {
    PathChecks checks(model, arm, scene, target, options);
    return in_turn(checks);
  }
  // The walk beside the checks (issue 18): eq 76 along the path on the helper thread, the checks
  // here as each pose arrives. The same rehearsal as in_turn's: the checks take the poses in
  // order and stop the walk where they fail; the walk's own end stops the checks there.
  std::vector<Pose>& poses = pose_buffer();  // this thread's: the walk on the helper fills it
  if (poses.size() < via_points) poses.resize(via_points);
  alignas(64) std::atomic<int> posed{0};                            // written by the walk
  alignas(64) std::atomic<int> stop{static_cast<int>(via_points)};  // by the checks
  alignas(64) std::atomic<bool> walked{false};                      // by the walk, at its end
  alignas(64) std::exception_ptr walk_error;  // eq 76's input errors, thrown where in_turn would
  const auto walk_all = [&] {
    for_each_via_point(motion, [&](const BehaviorMotion& m, std::size_t j, int k) {
      if (k > stop.load(std::memory_order_relaxed) || !walk.next(m, j, k, poses[k])) return false;
      posed.store(k + 1, std::memory_order_release);
      return true;
    });
  };
  Offer offer([&] {
    try {
      walk_all();
    } catch (...) {
      walk_error = std::current_exception();
    }
    walked.store(true, std::memory_order_release);
  });
  PathChecks checks(model, arm, scene, target, options);
  if (!offer.begun_within(kWalkPatience)) return in_turn(checks);
  // Whether pose k has come; false once the walk has ended before it.
  const auto posed_yet = [&](int k) {
    const auto until = std::chrono::steady_clock::now() + kBesideWatch;
    while (posed.load(std::memory_order_acquire) <= k) {
      if (walked.load(std::memory_order_acquire)) return posed.load(std::memory_order_acquire) > k;
      spin_pause();
      if (std::chrono::steady_clock::now() > until) std::this_thread::yield();  // a preempted walk
    }
    return true;
  };
  const auto check_all = [&] {
    for_each_via_point(motion, [&](const BehaviorMotion& m, std::size_t, int k) {
      if (!posed_yet(k)) return false;
      if (!checks.next(m, k, poses[k])) {
        stop.store(k, std::memory_order_relaxed);
        return false;
      }
      passed.push_back(poses[k].q);
      return true;
    });
  };
  try {
    check_all();
  } catch (...) {
    stop.store(-1, std::memory_order_relaxed);  // the walk ends at its next via point
    throw;
  }
  offer.wait();
  if (walk_error && checks.verdict() == Verdict::ok) std::rethrow_exception(walk_error);
  const int checked = checks.verdict() == Verdict::ok ? 0 : checks.via_point();
  Rehearsal out = outcome(motion, push, walk, checks, std::move(passed), poses[checked],
                          static_cast<int>(via_points), options);
  out.beside = true;
  return out;
}

}  // namespace cogil
