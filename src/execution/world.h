// execution: the robot's simulated body. A MuJoCo world generated from the same RobotModel (URDF)
// the kinematics use: both 6-DOF arms as hinge chains with the URDF's joint origins, axes, limits,
// torque limits and link inertials, capsules of the link radii (w2, w3, we of eqs 78-80), a torque
// motor per joint, the table at scene.table_z, the target and the other objects as free boxes, the
// obstacles as fixed boxes. Headless: nothing is rendered.
//
// Units: the public interface is in cm (positions) and radians (joint angles, as JointVector
// everywhere in cogil); MuJoCo works in metres inside.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "robot/robot_model.h"

struct mjModel_;
struct mjData_;

namespace cogil {

struct WorldOptions {
  double timestep = 0.002;       // s
  double target_mass = 0.5;      // kg: a cardboard box of the seed's size with some content
  double object_mass = 0.5;      // kg: the scene's other (free) objects
  double friction = 0.5;         // sliding friction of table, boxes and hands (cardboard on wood)
  double armature = 0.02;        // kg m^2: reflected motor inertia of each joint
  double joint_damping = 0.5;    // N m s / rad: viscous friction of each joint
  double table_thickness = 4.0;  // cm
};

// Throws InputError unless every box of the scene and the target has a finite position and a
// positive finite size, no two boxes (objects, obstacles, target) share volume and none starts
// below the table top.
void validate_scene(const Scene& scene, const Box& target);

// The MJCF document of the world (metres). The target is the scene object of the same name when
// there is one, else it is added.
std::string world_mjcf(const RobotModel& robot, const Scene& scene, const Box& target,
                       const WorldOptions& options = {});

// What a MuJoCo geom of the world is.
enum class GeomRole { robot, table, target, object, obstacle };

// One simulated world: model and data, with the addresses of both arms. Not copyable, movable.
class World {
 public:
  // Validates the scene (InputError), builds and loads the MJCF, puts both arms at home and
  // checks that they start clear.
  World(const RobotModel& robot, const Scene& scene, const Box& target,
        const WorldOptions& options = {});
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const mjModel_* model() const;
  mjData_* data();
  const mjData_* data() const;
  const std::string& mjcf() const;

  // Sets an arm's true joint angles (zero velocity) and recomputes the kinematics.
  void set_arm(Arm arm, const JointVector& q);
  // InputError when an arm now touches a box (an object, the target or an obstacle).
  void check_start_clear() const;
  JointVector joint_angles(Arm arm) const;      // true angles, rad
  JointVector joint_velocities(Arm arm) const;  // rad/s
  JointVector torque_limits(Arm arm) const;     // N m, the URDF's <limit effort>
  JointVector mass_diagonal(Arm arm) const;     // M_ii (kg m^2, with armature) now
  JointVector gravity_torques(Arm arm) const;   // bias forces (N m) of the last forward pass
  // M(q) qdd (N m) for an acceleration of this arm's joints alone: its rows of the mass matrix.
  JointVector inertia_times(Arm arm, const JointVector& qdd) const;
  void set_torques(Arm arm, const JointVector& tau);  // motor commands, clamped by MuJoCo

  // The free boxes: the target (index 0), then the scene's other objects in order. -1 when no
  // free box has the name.
  int box_index(const std::string& name) const;
  int box_of(int geom) const;                 // the free box a geom belongs to, -1 for the others
  std::optional<Arm> arm_of(int geom) const;  // the arm a robot geom belongs to

  // The gripper. The body has no fingers: from the moment the hand closes on a box until it
  // opens, the box keeps the pose relative to the hand's tool frame it had at the closing, and
  // the hand's velocity (a rigid hold; the box's weight does not load the arm). Each arm holds
  // at most one box.
  void grip(Arm arm, int box);
  void release(Arm arm);
  int held_by(Arm arm) const;  // the box the arm holds, -1 when none
  // Distance (cm) from the tool point to a free box, 0 inside it.
  double tool_to_box(Arm arm, int box) const;
  // The free box nearest the arm's tool point within `reach` cm, -1 when none.
  int nearest_box(Arm arm, double reach) const;
  Vec3 box_position(int box) const;  // footprint centre, cm

  // The same for the target.
  void grip_target(Arm arm);
  void release_target();
  bool holding_target() const;
  double tool_to_target(Arm arm) const;

  void step();
  double time() const;

  Vec3 tool_point(Arm arm) const;  // cm, base frame
  Vec3 target_position() const;    // footprint centre of the target, cm
  GeomRole role(int geom) const;
  const std::string& label(int geom) const;  // "right link 2", an obstacle's name, "table"
  int end_effector(Arm arm) const;           // the geom of the arm's end-effector

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cogil
