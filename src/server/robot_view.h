// server: what the 3-D view draws (assets/view3d.js): the robot as the kinematics read it (its
// URDF, each arm's joint names and home) and, for every rehearsed arm of a plan, the IRS's motion
// joint by joint (Fig. 51's "3-D simulation of the rehearsed motion").
#pragma once

#include "core/json_field.h"
#include "executive/executive.h"

namespace cogil {

// {"name", "urdf": "/api/robot.urdf", "arms": {"right": {"joints": [names], "home": [rad],
//  "tool": link, "home_tool": [x, y, z] cm by forward kinematics}, "left": ...}}. Joints are each
// arm's revolute chain in the order of eqs 77-80.
Json robot_json(const RobotModel& robot);

// Each rehearsed attempt's view, by arm: {"hand_path": [[x, y, z] cm per via point],
// "times": [s per via point, behavior after behavior], "joint_path": [[rad] per via point the
// rehearsal solved, up to the failure], "tool_path": [[x, y, z] cm, the tool point of each of
// those poses by the robot's forward kinematics (eq 77)]}. Attempts "both" and arms not
// rehearsed are left out. A command with two goals decided `both` adds "both": {arm: the same
// keys for its goal, with "target", its times on the executor's clock (via_point_times)}.
Json rehearsal_views(const Plan& plan, const RobotModel& robot);

// The IRS top view's paths: each attempt's generated hand path ([[x, y, z] cm]) by arm.
Json hand_paths(const Plan& plan);

}  // namespace cogil
