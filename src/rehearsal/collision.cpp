#include "rehearsal/collision.h"

#include "rehearsal/arms.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cogil {
namespace {

bool boxes_overlap(const BoxObstacle& a, const BoxObstacle& b) {
  return ((a.centre - b.centre).cwiseAbs() - (a.size + b.size) / 2).maxCoeff() < 0;
}

double box_distance(const BoxObstacle& box, const Vec3& p) {
  return ((p - box.centre).cwiseAbs() - box.size / 2).cwiseMax(0.0).norm();
}

// A capsule (segment a-b of `radius`) against a box, exactly: the box grown by the radius with
// rounded edges and corners, as physics sees it (segment_hits grows it square, which rejected
// links passing a corner with room to spare). The distance along the segment is convex, so a
// golden-section search finds its minimum.
bool capsule_hits(const BoxObstacle& box, double radius, const Vec3& a, const Vec3& b) {
  // The segment's bounding box beyond the grown box along some axis: no hit, without the slab
  // test's divisions.
  const Eigen::Array3d reach = box.size.array() / 2 + radius;
  if (((a.cwiseMin(b) - box.centre).array() > reach).any() ||
      ((box.centre - a.cwiseMax(b)).array() > reach).any())
    return false;
  if (!segment_hits(box, radius, a, b)) return false;
  double lo = 0, hi = 1;
  constexpr double kGolden = 0.6180339887498949;
  double t1 = hi - kGolden * (hi - lo), t2 = lo + kGolden * (hi - lo);
  double f1 = box_distance(box, a + (b - a) * t1), f2 = box_distance(box, a + (b - a) * t2);
  for (int i = 0; i < 40 && std::min(f1, f2) > radius; ++i) {
    if (f1 < f2) {
      hi = t2, t2 = t1, f2 = f1;
      t1 = hi - kGolden * (hi - lo);
      f1 = box_distance(box, a + (b - a) * t1);
    } else {
      lo = t1, t1 = t2, f1 = f2;
      t2 = lo + kGolden * (hi - lo);
      f2 = box_distance(box, a + (b - a) * t2);
    }
  }
  return std::min({f1, f2, box_distance(box, a), box_distance(box, b)}) <= radius;
}

}  // namespace

// A capsule's axis-aligned bounding box, grown by its radius.
Bounds::Bounds(const LinkCapsule& c)
    : lo(c.a.cwiseMin(c.b).array() - c.radius), hi(c.a.cwiseMax(c.b).array() + c.radius) {}

void Bounds::extend(const Bounds& other) {
  lo = lo.cwiseMin(other.lo);
  hi = hi.cwiseMax(other.hi);
}

namespace {

// How far apart the bounding boxes are along the axis where they are farthest apart (<= 0: they
// overlap): a lower bound of the gap between the capsules they hold (the broad phase before
// capsule_gap).
double separation(const Bounds& x, const Bounds& y) {
  return (x.lo - y.hi).cwiseMax(y.lo - x.hi).maxCoeff();
}

// A box's own extent as Bounds.
Bounds bounds_of(const BoxObstacle& box) {
  Bounds b;
  b.lo = box.centre - box.size / 2;
  b.hi = box.centre + box.size / 2;
  return b;
}

// How far capsule `s`'s ends have moved from `a` and `b` (the farther of the two).
double ends_moved(const LinkCapsule& s, const Vec3& a, const Vec3& b) {
  return std::sqrt(std::max((s.a - a).squaredNorm(), (s.b - b).squaredNorm()));
}

// Rounding in the gaps and the ends' motion: a link is left out only when it clears arm_margin by
// more than its motion and this.
constexpr double kClearanceSlack = 1e-9;

}  // namespace

CollisionChecker::CollisionChecker(const RobotModel& model, Arm arm, const Scene& scene,
                                   const Box& target, const RehearsalOptions& options)
    : model_(model), arm_(arm), scene_(scene), target_(target), options_(options) {
  move_target(Vec3::Zero());
  for (const Box& o : scene.obstacles) {
    obstacles_.push_back(box_obstacle(o));
    obstacle_bounds_.push_back(bounds_of(obstacles_.back()));
  }
  const ArmModel& a = model.arm(arm);
  // The distance between joint positions i < k is at most the lengths of the origins between.
  std::array<double, kMaxArmDof + 1> along{};  // along[k]: from joint 0 to joint k (k = dof: tool)
  for (int k = 1; k <= a.dof; ++k)
    along[k] = along[k - 1] +
               (k < a.dof ? a.joints[k].origin.translation().norm() : a.tool.translation().norm());
  for (std::size_t l = 0; l < a.links.size(); ++l) {
    const ArmLink& link = a.links[l];
    const bool rigid_hand = link.to < a.dof || link.from == a.dof - 1;
    for (int i = 0; i < a.dof; ++i) {
      double& r = reach_[l][i];
      if (i < link.from) r = along[link.from] - along[i];
      if (i < link.to) r = std::max(r, along[link.to] - along[i]);
      if (!rigid_hand) r = std::numeric_limits<double>::infinity();
      bend_reach_[l] = std::max(bend_reach_[l], r);
    }
  }
  if (!options.check_idle_arm) return;
  const Arm idle = arm == Arm::right ? Arm::left : Arm::right;
  idle_arm_ = idle;
  forward_kinematics(model, idle, model.arm(idle).home, ws_);
  idle_ = link_capsules(model.arm(idle), ws_);
  if (idle_.size() > 0) idle_all_ = Bounds(idle_[0]);
  for (std::size_t i = 0; i < idle_.size(); ++i) {
    idle_bounds_[i] = Bounds(idle_[i]);
    idle_all_.extend(idle_bounds_[i]);
  }
  check_idle_ = true;
}

// The pushed face stays just ahead of the hand: the target moves as far as the hand presses, where
// the hand is in front of the middle of the face (RehearsalOptions::push_face_fraction across the
// push, below the target's top). Elsewhere it moves nothing: false.
bool CollisionChecker::advance_target(const Vec3& tool, const Vec3& d, double hand_radius) {
  const BoxObstacle box = box_obstacle(target_);
  const Vec3 offset = tool - box.centre;
  const Vec3 across = offset - d * offset.dot(d);
  for (int i = 0; i < 3; ++i) {
    const double reach = box.size[i] / 2 * (i < 2 ? options_.push_face_fraction : 1.0);
    if (std::abs(d[i]) < 0.5 && std::abs(across[i]) > reach) return false;
  }
  const double face = box.centre.dot(d) - box.size.cwiseProduct(d).cwiseAbs().sum() / 2;
  const double press = tool.dot(d) + hand_radius - face;
  if (press > displacement_.dot(d)) move_target(d * press);
  return true;
}

void CollisionChecker::note_idle_contact(std::size_t i, const LinkCapsule& s) {
  IdleClearance& known = idle_clearance_[i];
  const double margin = options_.arm_margin;
  if (known.gap - ends_moved(s, known.a, known.b) - kClearanceSlack >= margin) return;
  const Bounds bounds(s);
  double gap = separation(bounds, idle_all_);
  if (gap <= margin) {
    gap = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < idle_.size(); ++j) {
      const double apart = separation(bounds, idle_bounds_[j]);
      const double g = apart > margin ? apart : capsule_gap(s, idle_[j]);
      if (g < margin) {
        idle_name_ = std::string("the ") + to_string(idle_arm_) + " arm's " + idle_[j].link;
        idle_hit_ = {s.link, idle_name_.c_str()};
        return;
      }
      gap = std::min(gap, g);
    }
  }
  known = {s.a, s.b, gap};
}

void CollisionChecker::move_target(const Vec3& displacement) {
  displacement_ = displacement;
  moved_target_ = box_obstacle(target_);
  moved_target_.centre += displacement;
  target_bounds_ = bounds_of(moved_target_);
}

double CollisionChecker::room(const Bounds& bounds, const Bounds* target) const {
  double c = bounds.lo.z() - scene_.table_z;
  for (const Bounds& o : obstacle_bounds_)
    c = std::min(c, separation(bounds, o) - options_.obstacle_margin);
  if (target) c = std::min(c, separation(bounds, *target));
  return c;
}

LinkDistances CollisionChecker::clearance(const ArmCapsules& links, bool hand_touches,
                                          bool in_hand) const {
  const Bounds& target = target_bounds_;
  const bool idle = check_idle_ && !idle_hit_.link[0];
  LinkDistances out{};
  for (std::size_t l = 0; l < links.size(); ++l) {
    const LinkCapsule& s = links[l];
    const Bounds bounds(s);
    const bool touches = in_hand || (l + 1 == links.size() && hand_touches);
    double c = room(bounds, touches ? nullptr : &target);
    if (idle) {  // note_idle_contact's bound, taken where the link was, less how far it is now
      const IdleClearance& known = idle_clearance_[l];
      c = std::min(
          c, std::max(known.gap - ends_moved(s, known.a, known.b), separation(bounds, idle_all_)) -
                 options_.arm_margin);
    }
    out[l] = c;
  }
  return out;
}

LinkDistances CollisionChecker::sweep_bend(const JointVector& dq) const {
  const int dof = model_.arm(arm_).dof;
  double turned = 0;
  for (int i = 0; i < dof; ++i) turned += std::abs(dq[i]);
  LinkDistances out{};
  for (std::size_t l = 0; l < model_.arm(arm_).links.size(); ++l)
    out[l] = std::isinf(bend_reach_[l]) ? bend_reach_[l] : turned * turned * bend_reach_[l] / 4;
  return out;
}

bool CollisionChecker::swept_clear(const ArmCapsules& before, const ArmCapsules& after,
                                   const LinkDistances& bends, bool hand_touches,
                                   bool in_hand) const {
  const bool idle = check_idle_ && !idle_hit_.link[0];
  for (std::size_t l = before.size(); l-- > 0;) {  // the hand first: it fails most often
    if (std::isinf(bends[l])) return false;
    const LinkCapsule &x = before[l], &y = after[l];
    const double bend = bends[l] + kClearanceSlack;
    Bounds swept;  // Bounds(x) extended by Bounds(y), grown by bend: 2 % of a plan more
    swept.lo = x.a.cwiseMin(x.b).cwiseMin(y.a.cwiseMin(y.b)).array() - (x.radius + bend);
    swept.hi = x.a.cwiseMax(x.b).cwiseMax(y.a.cwiseMax(y.b)).array() + (x.radius + bend);
    // room()'s tests, each ending the test where it fails (room() takes every minimum).
    if (!(swept.lo.z() - scene_.table_z > kClearanceSlack)) return false;
    for (const Bounds& o : obstacle_bounds_)
      if (!(separation(swept, o) - options_.obstacle_margin > kClearanceSlack)) return false;
    const bool touches = in_hand || (l + 1 == before.size() && hand_touches);
    if (!touches && !(separation(swept, target_bounds_) > kClearanceSlack)) return false;
    if (idle && !idle_clear(l, x, y, swept, bend)) return false;
  }
  return true;
}

bool CollisionChecker::idle_clear(std::size_t l, const LinkCapsule& before,
                                  const LinkCapsule& after, const Bounds& swept,
                                  double bend) const {
  // note_idle_contact's bound: a point of the link anywhere along the motion is within bend of
  // its chord, so no farther than bend plus the farther end from where the bound was taken.
  const IdleClearance& known = idle_clearance_[l];
  const double spare = known.gap - bend - options_.arm_margin - kClearanceSlack;
  if (spare > 0 && std::max({(before.a - known.a).squaredNorm(), (before.b - known.b).squaredNorm(),
                             (after.a - known.a).squaredNorm(),
                             (after.b - known.b).squaredNorm()}) < spare * spare)
    return true;
  if (separation(swept, idle_all_) - options_.arm_margin > kClearanceSlack) return true;
  for (std::size_t j = 0; j < idle_.size(); ++j)
    if (!(separation(swept, idle_bounds_[j]) - options_.arm_margin > kClearanceSlack)) return false;
  return true;
}

LinkDistances CollisionChecker::sweep_reach(const JointVector& dq) const {
  const ArmModel& a = model_.arm(arm_);
  LinkDistances out{};
  for (std::size_t l = 0; l < a.links.size(); ++l)
    for (int i = 0; i < a.dof && !std::isinf(out[l]); ++i)
      out[l] = std::isinf(reach_[l][i]) ? reach_[l][i] : out[l] + std::abs(dq[i]) * reach_[l][i];
  return out;
}

Verdict CollisionChecker::check(const JointVector& q, bool pushing, const Vec3& d,
                                CollisionReport& report, bool hand_touches, bool in_hand) {
  forward_kinematics(model_, arm_, q, ws_);  // eq 77
  return check_current(pushing, d, report, hand_touches, in_hand);
}

Verdict CollisionChecker::check_current(bool pushing, const Vec3& d, CollisionReport& report,
                                        bool hand_touches, bool in_hand) {
  return check_at(link_capsules(model_.arm(arm_), ws_), ws_.tool_position, pushing, d, report,
                  hand_touches, in_hand);
}

Verdict CollisionChecker::check_at(const ArmCapsules& segments, const Vec3& tool, bool pushing,
                                   const Vec3& d, CollisionReport& report, bool hand_touches,
                                   bool in_hand) {
  const ArmModel& a = model_.arm(arm_);
  // A pushing hand off the middle of the face glances along the target: a contact, not a press.
  const bool glancing = pushing && !advance_target(tool, d, a.hand_radius);
  const BoxObstacle& moved = moved_target_;
  auto hit = [&](Verdict v, const char* link, const char* box) {
    report.link = link;
    report.box = box;
    return v;
  };
  for (const LinkCapsule& s : segments) {
    const bool is_hand = &s == &segments.back();
    // Eqs 78-80 with the links' widths and the boxes' real extents.
    for (std::size_t i = 0; i < obstacles_.size(); ++i)
      if (capsule_hits(obstacles_[i], s.radius + options_.obstacle_margin, s.a, s.b))
        return hit(Verdict::collision_obstacle, s.link, scene_.obstacles[i].name.c_str());
    if (std::min(s.a.z(), s.b.z()) - s.radius < scene_.table_z && s.a.x() > 0)
      return hit(Verdict::collision_obstacle, s.link, "table");
    if (check_idle_ && !idle_hit_.link[0]) note_idle_contact(&s - &segments[0], s);
    if (in_hand || (is_hand && (hand_touches || glancing))) continue;
    const double margin = is_hand && pushing ? s.radius - options_.contact_tolerance : s.radius;
    if (capsule_hits(moved, margin, s.a, s.b))
      return hit(Verdict::collision_object, s.link, target_.name.c_str());
  }
  if (!displacement_.isZero())
    for (std::size_t i = 0; i < obstacles_.size(); ++i)
      if (boxes_overlap(moved, obstacles_[i]))
        return hit(Verdict::collision_obstacle, "target", scene_.obstacles[i].name.c_str());
  return Verdict::ok;
}

}  // namespace cogil
