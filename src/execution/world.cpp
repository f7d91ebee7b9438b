#include "execution/world.h"

#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "core/error.h"
#include "execution/mjcf.h"

namespace cogil {

struct World::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::string xml;
  std::array<std::array<int, kArmDof>, 2> qpos{}, dof{}, motor{};
  std::array<int, 2> tool{};
  int target_body = -1;
  double target_half_height = 0;
  Vec3 target_half_size = Vec3::Zero();  // m
  int target_qpos = -1, target_dof = -1;
  int holding = -1;                    // index of the arm holding the target, -1 when none
  mjtNum held_pos[3] = {0, 0, 0};      // target centre in the tool frame (m)
  mjtNum held_quat[4] = {1, 0, 0, 0};  // target orientation in the tool frame
  std::vector<GeomRole> roles;
  std::vector<std::string> labels;
  std::array<int, 2> end_effectors{-1, -1};  // geom ids, by arm

  ~Impl() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
  static int index(Arm arm) { return arm == Arm::right ? 0 : 1; }
  int id(mjtObj type, const std::string& name) const {
    const int i = mj_name2id(m, type, name.c_str());
    if (i < 0) throw std::logic_error("generated world lacks '" + name + "'");
    return i;
  }
};

namespace {

// MuJoCo's default warning handler prints to stdout (where --json output goes) and appends to
// MUJOCO_LOG.TXT; send warnings to stderr instead, unless the program installed its own.
void warn_to_stderr(const char* message) {
  std::fprintf(stderr, "mujoco: %s\n", message);
}

// Loads MJCF text through MuJoCo's virtual file system (no file on disk).
mjModel* load_from_string(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo VFS: cannot make " + std::string(name));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo rejected the generated world: ") + error);
  return m;
}

}  // namespace

World::World(const RobotModel& robot, const Scene& scene, const Box& target,
             const WorldOptions& options)
    : impl_(std::make_unique<Impl>()) {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!mju_user_warning) mju_user_warning = warn_to_stderr;
  });
  validate_scene(scene, target);
  detail::Mjcf mjcf = detail::build_mjcf(robot, scene, target, options);
  Impl& w = *impl_;
  w.xml = std::move(mjcf.xml);
  w.m = load_from_string(w.xml);
  w.d = mj_makeData(w.m);
  for (Arm arm : kArms) {
    const int a = Impl::index(arm);
    for (int i = 0; i < kArmDof; ++i) {
      const int j = w.id(mjOBJ_JOINT, detail::part_name(arm, "j", i + 1));
      w.qpos[a][i] = w.m->jnt_qposadr[j];
      w.dof[a][i] = w.m->jnt_dofadr[j];
      w.motor[a][i] = w.id(mjOBJ_ACTUATOR, detail::part_name(arm, "m", i + 1));
    }
    w.tool[a] = w.id(mjOBJ_SITE, detail::part_name(arm, "tool"));
  }
  w.target_body = w.id(mjOBJ_BODY, "target");
  w.target_half_height = target.size.z() / 2;
  w.target_half_size = target.size / 200.0;
  w.target_qpos = w.m->jnt_qposadr[w.m->body_jntadr[w.target_body]];
  w.target_dof = w.m->jnt_dofadr[w.m->body_jntadr[w.target_body]];
  w.roles.assign(w.m->ngeom, GeomRole::robot);
  w.labels.assign(w.m->ngeom, "");
  for (const detail::MjcfGeom& g : mjcf.geoms) {
    const int i = w.id(mjOBJ_GEOM, g.name);
    w.roles[i] = g.role;
    w.labels[i] = g.label;
    for (Arm arm : kArms)
      if (g.label == std::string(to_string(arm)) + " end-effector")
        w.end_effectors[arm == Arm::right ? 0 : 1] = i;
  }
  for (Arm arm : kArms) set_arm(arm, robot.arm(arm).home);
  check_start_clear();
}

void World::check_start_clear() const {
  const Impl& w = *impl_;
  for (int c = 0; c < w.d->ncon; ++c) {
    const mjContact& con = w.d->contact[c];
    for (auto [a, b] : {std::pair{con.geom1, con.geom2}, std::pair{con.geom2, con.geom1}})
      if (w.roles[a] == GeomRole::robot && w.roles[b] != GeomRole::robot &&
          w.roles[b] != GeomRole::table)
        throw_input_error("scene", "", "'" + w.labels[b] + "'",
                          "overlaps the " + w.labels[a] + " at its start pose");
  }
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const mjModel_* World::model() const {
  return impl_->m;
}
mjData_* World::data() {
  return impl_->d;
}
const mjData_* World::data() const {
  return impl_->d;
}
const std::string& World::mjcf() const {
  return impl_->xml;
}

void World::set_arm(Arm arm, const JointVector& q) {
  const Impl& w = *impl_;
  for (int i = 0; i < kArmDof; ++i) {
    w.d->qpos[w.qpos[Impl::index(arm)][i]] = q[i];
    w.d->qvel[w.dof[Impl::index(arm)][i]] = 0;
  }
  mj_forward(w.m, w.d);
}

JointVector World::joint_angles(Arm arm) const {
  JointVector q;
  for (int i = 0; i < kArmDof; ++i) q[i] = impl_->d->qpos[impl_->qpos[Impl::index(arm)][i]];
  return q;
}

JointVector World::joint_velocities(Arm arm) const {
  JointVector v;
  for (int i = 0; i < kArmDof; ++i) v[i] = impl_->d->qvel[impl_->dof[Impl::index(arm)][i]];
  return v;
}

JointVector World::torque_limits(Arm arm) const {
  JointVector t;
  for (int i = 0; i < kArmDof; ++i)
    t[i] = impl_->m->actuator_ctrlrange[2 * impl_->motor[Impl::index(arm)][i] + 1];
  return t;
}

JointVector World::mass_diagonal(Arm arm) const {
  JointVector md;
  for (int i = 0; i < kArmDof; ++i)
    md[i] = impl_->d->qM[impl_->m->dof_Madr[impl_->dof[Impl::index(arm)][i]]];
  return md;
}

JointVector World::gravity_torques(Arm arm) const {
  JointVector g;
  for (int i = 0; i < kArmDof; ++i) g[i] = impl_->d->qfrc_bias[impl_->dof[Impl::index(arm)][i]];
  return g;
}

void World::set_torques(Arm arm, const JointVector& tau) {
  for (int i = 0; i < kArmDof; ++i) impl_->d->ctrl[impl_->motor[Impl::index(arm)][i]] = tau[i];
}

void World::step() {
  Impl& w = *impl_;
  if (w.holding >= 0) {  // the held target takes the hand's pose and velocity (grip_target)
    const int site = w.tool[w.holding];
    mjtNum site_quat[4], offset[3], velocity[6], spin[3], local_spin[3];
    mju_mat2Quat(site_quat, w.d->site_xmat + 9 * site);
    mju_rotVecQuat(offset, w.held_pos, site_quat);
    mjtNum* q = w.d->qpos + w.target_qpos;
    mju_add3(q, w.d->site_xpos + 3 * site, offset);
    mju_mulQuat(q + 3, site_quat, w.held_quat);
    mj_objectVelocity(w.m, w.d, mjOBJ_SITE, site, velocity, 0);  // [angular, linear], world axes
    mju_cross(spin, velocity, offset);
    mjtNum* v = w.d->qvel + w.target_dof;
    mju_add3(v, velocity + 3, spin);
    mjtNum inverse[4];
    mju_negQuat(inverse, q + 3);
    mju_rotVecQuat(local_spin, velocity, inverse);  // a free joint's angular velocity is local
    mju_copy3(v + 3, local_spin);
  }
  mj_step(w.m, w.d);
}
double World::time() const {
  return impl_->d->time;
}

Vec3 World::tool_point(Arm arm) const {
  const mjtNum* p = impl_->d->site_xpos + 3 * impl_->tool[Impl::index(arm)];
  return Vec3(p[0], p[1], p[2]) * 100.0;
}

void World::grip_target(Arm arm) {
  Impl& w = *impl_;
  const int site = w.tool[Impl::index(arm)];
  mjtNum site_quat[4], inverse[4], offset[3];
  mju_mat2Quat(site_quat, w.d->site_xmat + 9 * site);
  mju_negQuat(inverse, site_quat);
  mju_sub3(offset, w.d->xpos + 3 * w.target_body, w.d->site_xpos + 3 * site);
  mju_rotVecQuat(w.held_pos, offset, inverse);
  mju_mulQuat(w.held_quat, inverse, w.d->xquat + 4 * w.target_body);
  w.holding = Impl::index(arm);
}

void World::release_target() {
  impl_->holding = -1;
}

bool World::holding_target() const {
  return impl_->holding >= 0;
}

double World::tool_to_target(Arm arm) const {
  const Impl& w = *impl_;
  const mjtNum* p = w.d->site_xpos + 3 * w.tool[Impl::index(arm)];
  const mjtNum* c = w.d->xpos + 3 * w.target_body;
  const mjtNum* r = w.d->xmat + 9 * w.target_body;  // the target's axes are the columns
  double outside = 0;
  for (int i = 0; i < 3; ++i) {
    double along = 0;
    for (int k = 0; k < 3; ++k) along += (p[k] - c[k]) * r[3 * k + i];
    const double gap = std::abs(along) - w.target_half_size[i];
    if (gap > 0) outside += gap * gap;
  }
  return std::sqrt(outside) * 100.0;
}

Vec3 World::target_position() const {
  const mjtNum* p = impl_->d->xpos + 3 * impl_->target_body;
  return Vec3(p[0], p[1], p[2]) * 100.0 - Vec3(0, 0, impl_->target_half_height);
}

GeomRole World::role(int geom) const {
  return impl_->roles.at(geom);
}
int World::end_effector(Arm arm) const {
  return impl_->end_effectors[arm == Arm::right ? 0 : 1];
}

const std::string& World::label(int geom) const {
  return impl_->labels.at(geom);
}

}  // namespace cogil
