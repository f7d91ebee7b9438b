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
  std::array<std::array<int, kMaxArmDof>, 2> qpos{}, dof{}, motor{};
  std::array<int, 2> joints{};  // each arm's dof
  std::array<int, 2> tool{};
  // The free boxes: the target first, then the scene's other objects.
  struct FreeBox {
    std::string name;
    int body = -1, qpos = -1, dof = -1;
    double half_height = 0;         // cm
    Vec3 half_size = Vec3::Zero();  // m
  };
  std::vector<FreeBox> boxes;
  // What each arm holds: a free box's index (-1 when none) and its pose in the tool frame.
  struct Hold {
    int box = -1;
    mjtNum pos[3] = {0, 0, 0};      // box centre in the tool frame (m)
    mjtNum quat[4] = {1, 0, 0, 0};  // box orientation in the tool frame
  };
  std::array<Hold, 2> holds;
  std::vector<int> box_of_geom;  // free box index per geom, -1 for the others
  std::vector<int> arm_of_geom;  // 0 right, 1 left, -1 not the robot's
  std::vector<GeomRole> roles;
  std::vector<std::string> labels;
  std::array<int, 2> end_effectors{-1, -1};         // geom ids, by arm
  mutable std::vector<mjtNum> acceleration, force;  // nv each: inertia_times's buffers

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

// Loads MJCF text through MuJoCo's virtual file system (no file on disk). One load at a time:
// MuJoCo 2.2's parser keeps a global copy of the last model (for mj_saveLastXML), and sweeps
// build worlds on several threads.
mjModel* load_from_string(const std::string& xml) {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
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
    w.joints[a] = robot.arm(arm).dof;
    for (int i = 0; i < w.joints[a]; ++i) {
      const int j = w.id(mjOBJ_JOINT, detail::part_name(arm, "j", i + 1));
      w.qpos[a][i] = w.m->jnt_qposadr[j];
      w.dof[a][i] = w.m->jnt_dofadr[j];
      w.motor[a][i] = w.id(mjOBJ_ACTUATOR, detail::part_name(arm, "m", i + 1));
    }
    w.tool[a] = w.id(mjOBJ_SITE, detail::part_name(arm, "tool"));
  }
  auto add_box = [&](const Box& b, const std::string& body) {
    Impl::FreeBox f;
    f.name = b.name;
    f.body = w.id(mjOBJ_BODY, body);
    f.half_height = b.size.z() / 2;
    f.half_size = b.size / 200.0;
    f.qpos = w.m->jnt_qposadr[w.m->body_jntadr[f.body]];
    f.dof = w.m->jnt_dofadr[w.m->body_jntadr[f.body]];
    w.boxes.push_back(f);
  };
  add_box(target, "target");
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].name != target.name)
      add_box(scene.objects[i], "object_" + std::to_string(i));
  w.roles.assign(w.m->ngeom, GeomRole::robot);
  w.labels.assign(w.m->ngeom, "");
  w.box_of_geom.assign(w.m->ngeom, -1);
  w.arm_of_geom.assign(w.m->ngeom, -1);
  for (const detail::MjcfGeom& g : mjcf.geoms) {
    const int i = w.id(mjOBJ_GEOM, g.name);
    w.roles[i] = g.role;
    w.labels[i] = g.label;
    for (Arm arm : kArms) {
      const std::string side = to_string(arm);
      if (g.role == GeomRole::robot && g.label.rfind(side + " ", 0) == 0)
        w.arm_of_geom[i] = Impl::index(arm);
      if (g.label == side + " end-effector") w.end_effectors[Impl::index(arm)] = i;
    }
  }
  for (std::size_t b = 0; b < w.boxes.size(); ++b)
    for (int g = 0; g < w.m->ngeom; ++g)
      if (w.m->geom_bodyid[g] == w.boxes[b].body) w.box_of_geom[g] = static_cast<int>(b);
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
  for (int i = 0; i < w.joints[Impl::index(arm)]; ++i) {
    w.d->qpos[w.qpos[Impl::index(arm)][i]] = q[i];
    w.d->qvel[w.dof[Impl::index(arm)][i]] = 0;
  }
  mj_forward(w.m, w.d);
}

JointVector World::joint_angles(Arm arm) const {
  JointVector q = JointVector::Zero();
  for (int i = 0; i < impl_->joints[Impl::index(arm)]; ++i)
    q[i] = impl_->d->qpos[impl_->qpos[Impl::index(arm)][i]];
  return q;
}

JointVector World::joint_velocities(Arm arm) const {
  JointVector v = JointVector::Zero();
  for (int i = 0; i < impl_->joints[Impl::index(arm)]; ++i)
    v[i] = impl_->d->qvel[impl_->dof[Impl::index(arm)][i]];
  return v;
}

JointVector World::torque_limits(Arm arm) const {
  JointVector t = JointVector::Zero();
  for (int i = 0; i < impl_->joints[Impl::index(arm)]; ++i)
    t[i] = impl_->m->actuator_ctrlrange[2 * impl_->motor[Impl::index(arm)][i] + 1];
  return t;
}

JointVector World::mass_diagonal(Arm arm) const {
  JointVector md = JointVector::Zero();
  for (int i = 0; i < impl_->joints[Impl::index(arm)]; ++i)
    md[i] = impl_->d->qM[impl_->m->dof_Madr[impl_->dof[Impl::index(arm)][i]]];
  return md;
}

JointVector World::inertia_times(Arm arm, const JointVector& qdd) const {
  Impl& w = *impl_;
  const int a = Impl::index(arm);
  w.acceleration.assign(w.m->nv, 0.0);  // keeps its capacity: no allocation after the first
  w.force.resize(w.m->nv);
  for (int i = 0; i < w.joints[a]; ++i) w.acceleration[w.dof[a][i]] = qdd[i];
  mj_mulM(w.m, w.d, w.force.data(), w.acceleration.data());
  JointVector tau = JointVector::Zero();
  for (int i = 0; i < w.joints[a]; ++i) tau[i] = w.force[w.dof[a][i]];
  return tau;
}

JointVector World::gravity_torques(Arm arm) const {
  JointVector g = JointVector::Zero();
  for (int i = 0; i < impl_->joints[Impl::index(arm)]; ++i)
    g[i] = impl_->d->qfrc_bias[impl_->dof[Impl::index(arm)][i]];
  return g;
}

void World::set_torques(Arm arm, const JointVector& tau) {
  for (int i = 0; i < impl_->joints[Impl::index(arm)]; ++i)
    impl_->d->ctrl[impl_->motor[Impl::index(arm)][i]] = tau[i];
}

void World::step() {
  Impl& w = *impl_;
  for (int a = 0; a < 2; ++a) {  // a held box takes the hand's pose and velocity (grip)
    const Impl::Hold& h = w.holds[a];
    if (h.box < 0) continue;
    const Impl::FreeBox& box = w.boxes[h.box];
    const int site = w.tool[a];
    mjtNum site_quat[4], offset[3], velocity[6], spin[3], local_spin[3];
    mju_mat2Quat(site_quat, w.d->site_xmat + 9 * site);
    mju_rotVecQuat(offset, h.pos, site_quat);
    mjtNum* q = w.d->qpos + box.qpos;
    mju_add3(q, w.d->site_xpos + 3 * site, offset);
    mju_mulQuat(q + 3, site_quat, h.quat);
    mj_objectVelocity(w.m, w.d, mjOBJ_SITE, site, velocity, 0);  // [angular, linear], world axes
    mju_cross(spin, velocity, offset);
    mjtNum* v = w.d->qvel + box.dof;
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

int World::box_index(const std::string& name) const {
  for (std::size_t b = 0; b < impl_->boxes.size(); ++b)
    if (impl_->boxes[b].name == name) return static_cast<int>(b);
  return -1;
}

int World::box_of(int geom) const {
  return impl_->box_of_geom.at(geom);
}

std::optional<Arm> World::arm_of(int geom) const {
  const int a = impl_->arm_of_geom.at(geom);
  if (a < 0) return std::nullopt;
  return a == 0 ? Arm::right : Arm::left;
}

void World::grip(Arm arm, int box) {
  Impl& w = *impl_;
  Impl::Hold& h = w.holds[Impl::index(arm)];
  const int body = w.boxes.at(box).body;
  const int site = w.tool[Impl::index(arm)];
  mjtNum site_quat[4], inverse[4], offset[3];
  mju_mat2Quat(site_quat, w.d->site_xmat + 9 * site);
  mju_negQuat(inverse, site_quat);
  mju_sub3(offset, w.d->xpos + 3 * body, w.d->site_xpos + 3 * site);
  mju_rotVecQuat(h.pos, offset, inverse);
  mju_mulQuat(h.quat, inverse, w.d->xquat + 4 * body);
  h.box = box;
}

void World::release(Arm arm) {
  impl_->holds[Impl::index(arm)].box = -1;
}

int World::held_by(Arm arm) const {
  return impl_->holds[Impl::index(arm)].box;
}

double World::tool_to_box(Arm arm, int box) const {
  const Impl& w = *impl_;
  const Impl::FreeBox& f = w.boxes.at(box);
  const mjtNum* p = w.d->site_xpos + 3 * w.tool[Impl::index(arm)];
  const mjtNum* c = w.d->xpos + 3 * f.body;
  const mjtNum* r = w.d->xmat + 9 * f.body;  // the box's axes are the columns
  double outside = 0;
  for (int i = 0; i < 3; ++i) {
    double along = 0;
    for (int k = 0; k < 3; ++k) along += (p[k] - c[k]) * r[3 * k + i];
    const double gap = std::abs(along) - f.half_size[i];
    if (gap > 0) outside += gap * gap;
  }
  return std::sqrt(outside) * 100.0;
}

int World::nearest_box(Arm arm, double reach) const {
  int nearest = -1;
  for (int box = 0; box < static_cast<int>(impl_->boxes.size()); ++box) {
    const double d = tool_to_box(arm, box);
    if (d <= reach) nearest = box, reach = d;
  }
  return nearest;
}

Vec3 World::box_position(int box) const {
  const Impl::FreeBox& f = impl_->boxes.at(box);
  const mjtNum* p = impl_->d->xpos + 3 * f.body;
  return Vec3(p[0], p[1], p[2]) * 100.0 - Vec3(0, 0, f.half_height);
}

void World::grip_target(Arm arm) {
  grip(arm, 0);
}

void World::release_target() {
  for (Arm arm : kArms)
    if (held_by(arm) == 0) release(arm);
}

bool World::holding_target() const {
  return held_by(Arm::right) == 0 || held_by(Arm::left) == 0;
}

double World::tool_to_target(Arm arm) const {
  return tool_to_box(arm, 0);
}

Vec3 World::target_position() const {
  return box_position(0);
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
