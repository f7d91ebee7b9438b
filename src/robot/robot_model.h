// robot: the ISAC-like dual-arm model read from one URDF file, and its arm kinematics.
//
// Units: the URDF is in metres and radians (the URDF standard); the reader converts every length
// to centimetres on load, so a RobotModel is in centimetres and radians like the rest of cogil.
// Frame: the URDF's root link is the robot base frame of CONTRACT.md (origin midway between the
// shoulders, x forward, y to the robot's left, z up; table top at z = -46 cm).
//
// What the reader expects of the URDF:
//   - links "right_tool" and "left_tool": the manipulation point (tool point) of each hand; the
//     tool frame's z axis is the tool axis, pointing out of the hand;
//   - on the path from the root to each tool link, six revolute joints, numbered 1..6 as in eqs
//     77-80 (any fixed joints between them are folded into the next joint's origin), or seven for a
//     redundant arm (a description must then name its links, below);
//   - a collision cylinder on the child links of joints 2, 3 and 6: upper arm (Link 2, P2 -> P3),
//     forearm (Link 3, P3 -> P4) and hand (end-effector, P6 -> tool point). Their radii are the
//     widths w2, w3, we of eqs 78-80.
//
// Or a robot description (JSON, beside its URDF; README "Another robot"), which names the URDF, its
// base link, each arm's tool link (and optionally the arm's first link) and may give what the URDF
// lacks or should not decide:
//   {"urdf": "dual_ur5e.urdf", "base": "base_link", "name": "dual_ur5e",
//    "arms": {"right": {"tool": "right_tool", "first": "r_base",
//                       "radii_cm": {"upper_arm": 5.5, "forearm": 4.5, "hand": 4},
//                       "radii_override_urdf": false,
//                       "lower_rad": [6], "upper_rad": [6], "effort_nm": [6], "home_rad": [6],
//                       "links": [{"name": "link 2", "from": 2, "to": 3, "radius_cm": 6}, ...,
//                                 {"name": "end-effector", "from": 7, "to": "tool",
//                                  "radius_cm": 4}]},
//             "left": {...}}}
// Radii: a URDF collision cylinder wins over radii_cm unless radii_override_urdf is true; a link
// with neither is an InputError. Joints between the base and the first link are folded into the
// arm's mounting at their zero position. lower_rad/upper_rad/effort_nm replace the URDF's limits;
// home_rad replaces the derived home (robot_model.cpp). "links" replaces the capsules of eqs 78-80
// (required for seven joints): joints numbered from 1, each link from one joint's position to a
// later joint's or to the tool point; the last is the end-effector, from the last joint to "tool".
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.h"

namespace cogil {

// An arm has six revolute joints (ISAC's, eqs 77-80) or seven (a redundant arm). A JointVector
// always holds seven; an arm of six leaves the seventh at 0, with limits 0..0.
inline constexpr int kMaxArmDof = 7;
using JointVector = Eigen::Matrix<double, kMaxArmDof, 1>;

// One revolute joint of an arm chain.
struct JointModel {
  std::string name;
  // X_PJ: this joint's frame (at q = 0) in the previous revolute joint's moving frame (the base
  // frame for joint 1), in cm.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Vec3 axis = Vec3::UnitX();  // unit, in this joint's frame
  double lower = 0;           // rad
  double upper = 0;           // rad
  double velocity = 0;        // rad/s, from <limit velocity>
  double effort = 0;          // N m, from <limit effort>
  // Derived when the RobotModel is made, for forward kinematics; the defaults take its general
  // path. The index of the coordinate axis `axis` lies along (either sign), else -1; whether
  // `origin` turns the frame at all.
  int principal_axis = -1;
  bool origin_turns = true;
  // The coordinate axis `origin`'s translation lies along, 3 when it is zero, else -1.
  int translation_axis = -1;
};

// One link of an arm as the rehearsal's capsule (eqs 78-80): the segment from joint `from`'s
// position to joint `to`'s (0-based; `to` == the arm's dof: the tool point), grown by `radius`.
struct ArmLink {
  std::string name;  // "link 2", "link 3", "wrist", "end-effector"
  int from = 0, to = 0;
  double radius = 0;  // cm
};
inline constexpr int kMaxArmLinks = 8;

// One arm of six or seven revolute joints: the chain, the tool point and its links' capsules.
struct ArmModel {
  Arm arm = Arm::right;
  int dof = 6;
  std::array<JointModel, kMaxArmDof> joints;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // the tool frame in the last joint's
  std::string tool_link;
  double upper_arm_radius = 0;  // w2 (cm), Link 2
  double forearm_radius = 0;    // w3 (cm), Link 3
  double hand_radius = 0;       // we (cm), end-effector
  // Six joints by default: link 2 (P2-P3, w2), link 3 (P3-P4, w3), the wrist (P4-P6, w3) and the
  // end-effector (P6 to the tool point, we). The end-effector is always last.
  std::vector<ArmLink> links;
  Vec3 shoulder = Vec3::Zero();  // P2 at q = 0, base frame (cm): where the upper arm starts
  JointVector lower = JointVector::Zero();
  JointVector upper = JointVector::Zero();
  // Hands in front of the body above the table, tool axis down (see robot_model.cpp). A redundant
  // arm's inverse kinematics prefers it in the null space (kinematics.h).
  JointVector home = JointVector::Zero();
  // Derived: every joint turns about a coordinate axis of its frame, which its origin neither
  // turns nor moves off a coordinate axis (ISAC's URDF, and most arms'): the forward kinematics'
  // short path.
  bool principal_chain = false;
  bool redundant() const { return dof > 6; }
};

// Where the end-effector's capsule (radius we) ends on the way from `wrist` (P6) to `tool`: its
// cap reaches the manipulation point and not past it. Shared by the rehearsal and the MJCF body.
inline Vec3 hand_capsule_end(const Vec3& wrist, const Vec3& tool, double radius) {
  const Vec3 along = tool - wrist;
  const double len = along.norm();
  return len > radius ? Vec3(wrist + along * (1 - radius / len)) : wrist;
}

// The workspace parameters of eqs 74-75, derived from the model.
struct WorkspaceParameters {
  double length_shoulder = 0;  // distance from the base origin to the shoulder P2 (cm)
  double length_arm = 0;       // P2 -> P3 -> P4 -> P5 -> P6 -> tool point at q = 0 (cm)
};

// What a robot description (JSON) says about one arm; empty fields leave the URDF's value.
struct ArmDescription {
  std::string tool_link;
  std::string first_link;  // empty: the arm starts at the base link
  std::optional<double> upper_arm_radius, forearm_radius, hand_radius;  // cm
  bool radii_override_urdf = false;
  std::optional<JointVector> lower, upper, effort, home;
  int joint_values = 0;        // how many values each of those gives (all give the same)
  std::vector<ArmLink> links;  // empty: the six-joint default
};

// The robot description; the default is what a bare URDF implies (ISAC's conventions).
struct RobotDescription {
  std::string name;       // empty: the URDF's robot@name
  std::string urdf;       // the URDF file (resolved against the description's folder)
  std::string base_link;  // empty: the URDF's only root link
  ArmDescription right = tool("right_tool");
  ArmDescription left = tool("left_tool");
  const ArmDescription& arm(Arm a) const { return a == Arm::right ? right : left; }

 private:
  static ArmDescription tool(std::string link) {
    ArmDescription d;
    d.tool_link = std::move(link);
    return d;
  }
};

// Immutable after loading; cheap to share by const reference, copyable as a value.
class RobotModel {
 public:
  // `home` replaces the derived home of an arm; `urdf` is the URDF file (default: `source`).
  RobotModel(std::string name, std::string source, ArmModel right, ArmModel left,
             std::array<std::optional<JointVector>, 2> home = {}, std::string urdf = "");

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }  // the file it was read from
  const std::string& urdf() const { return urdf_; }      // the URDF (source() or its description)
  const ArmModel& arm(Arm arm) const { return arms_[arm == Arm::right ? 0 : 1]; }
  WorkspaceParameters workspace(Arm arm) const;

 private:
  std::string name_;
  std::string source_;
  std::string urdf_;
  std::array<ArmModel, 2> arms_;
};

// Reads a URDF file, or a robot description when `path` ends in ".json". Throws InputError naming
// the file, the element or field and the value at fault.
RobotModel read_robot_model(const std::string& path);
// Parses URDF text; `where` names the source in error messages.
RobotModel parse_robot_model(std::string_view urdf, const std::string& where,
                             const RobotDescription& description = {});
// Reads a robot description (JSON) and the URDF it names.
RobotModel read_robot_description(const std::string& path);

// $COGIL_DATA/robot/isac.urdf when COGIL_DATA is set, else the source tree's data/robot/isac.urdf.
std::string default_robot_urdf();

}  // namespace cogil
