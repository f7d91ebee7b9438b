#include "execution/mjcf.h"

#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "core/error.h"

namespace cogil {
namespace {

constexpr double kM = 0.01;  // metres per cm

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
std::string vec(const Vec3& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}
std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

struct Inertial {
  double mass = 0;
  Vec3 com = Vec3::Zero();  // m, in the joint's frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

// The URDF's <inertial> of the link each revolute joint moves (the link frame is the joint frame).
// RobotModel keeps only kinematics and collision widths, so the masses are read from its source
// file; a link without one (or a model not read from a file) gets the seed-sized fallback.
std::array<Inertial, kMaxArmDof> read_inertials(const RobotModel& robot, const ArmModel& arm) {
  static constexpr double kFallbackMass[kMaxArmDof] = {1.0, 3.0, 2.0, 0.3, 0.3, 1.0, 0.3};
  std::array<Inertial, kMaxArmDof> out;
  for (int i = 0; i < arm.dof; ++i) {
    out[i].mass = kFallbackMass[i];
    out[i].inertia = Eigen::Matrix3d::Identity() * 4e-4 * kFallbackMass[i] / 0.3;
  }
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(robot.urdf().c_str()) != tinyxml2::XML_SUCCESS) return out;
  const tinyxml2::XMLElement* root = doc.FirstChildElement("robot");
  if (!root) return out;
  auto find = [&](const char* tag, const std::string& name) -> const tinyxml2::XMLElement* {
    for (auto* e = root->FirstChildElement(tag); e; e = e->NextSiblingElement(tag))
      if (const char* n = e->Attribute("name"); n && name == n) return e;
    return nullptr;
  };
  auto triple = [](const tinyxml2::XMLElement* e, const char* attr) {
    Vec3 v = Vec3::Zero();
    if (const char* s = e ? e->Attribute(attr) : nullptr)
      std::istringstream(s) >> v.x() >> v.y() >> v.z();
    return v;
  };
  for (int i = 0; i < arm.dof; ++i) {
    const auto* joint = find("joint", arm.joints[i].name);
    const auto* child = joint ? joint->FirstChildElement("child") : nullptr;
    const char* link_name = child ? child->Attribute("link") : nullptr;
    const auto* link = link_name ? find("link", link_name) : nullptr;
    const auto* in = link ? link->FirstChildElement("inertial") : nullptr;
    const auto* mass = in ? in->FirstChildElement("mass") : nullptr;
    const auto* inertia = in ? in->FirstChildElement("inertia") : nullptr;
    if (!mass || !inertia || mass->DoubleAttribute("value") <= 0) continue;
    const auto* origin = in->FirstChildElement("origin");
    const Vec3 rpy = triple(origin, "rpy");
    const Eigen::Matrix3d r =
        (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
         Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
            .toRotationMatrix();
    Eigen::Matrix3d j;
    const double ixy = inertia->DoubleAttribute("ixy"), ixz = inertia->DoubleAttribute("ixz"),
                 iyz = inertia->DoubleAttribute("iyz");
    j << inertia->DoubleAttribute("ixx"), ixy, ixz, ixy, inertia->DoubleAttribute("iyy"), iyz, ixz,
        iyz, inertia->DoubleAttribute("izz");
    out[i] = {mass->DoubleAttribute("value"), triple(origin, "xyz"), r * j * r.transpose()};
  }
  return out;
}

void check_box(const Box& b, const std::string& field) {
  if (!b.position.allFinite())
    throw_input_error("scene", field + ".position", "'" + b.name + "'", "is not finite");
  if (!b.size.allFinite() || b.size.minCoeff() <= 0)
    throw_input_error("scene", field + ".size", "'" + b.name + "'", "must be positive and finite");
}

}  // namespace

void validate_scene(const Scene& scene, const Box& target) {
  if (!std::isfinite(scene.table_z)) throw_input_error("scene", "table_z", "", "is not finite");
  std::vector<std::pair<const Box*, std::string>> boxes{{&target, "target"}};
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].name != target.name)
      boxes.push_back({&scene.objects[i], "objects[" + std::to_string(i) + "]"});
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
    boxes.push_back({&scene.obstacles[i], "obstacles[" + std::to_string(i) + "]"});
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto& [a, field] = boxes[i];
    check_box(*a, field);
    if (a->position.z() < scene.table_z - 1e-6)
      throw_input_error("scene", field, "'" + a->name + "'",
                        "starts below the table top (z = " + num(a->position.z()) + " < " +
                            num(scene.table_z) + ")");
    for (std::size_t j = 0; j < i; ++j)
      if (overlaps(*a, *boxes[j].first))
        throw_input_error("scene", field, "'" + a->name + "'",
                          "interpenetrates " + boxes[j].second + " '" + boxes[j].first->name + "'");
  }
}

namespace detail {

std::string part_name(Arm arm, const char* part, int joint) {
  return std::string(to_string(arm)) + "_" + part + (joint > 0 ? std::to_string(joint) : "");
}

Mjcf build_mjcf(const RobotModel& robot, const Scene& scene, const Box& target,
                const WorldOptions& o) {
  Mjcf out;
  std::ostringstream x;
  const std::string friction = num(o.friction) + " 0.005 0.0001";
  x << "<mujoco model=\"" << robot.name() << "\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "  <option timestep=\"" << num(o.timestep) << "\" gravity=\"0 0 -9.81\"/>\n"
    << "  <size njmax=\"500\" nconmax=\"200\"/>\n"
    << "  <default><joint armature=\"" << num(o.armature) << "\" damping=\"" << num(o.joint_damping)
    << "\"/><geom friction=\"" << friction << "\" contype=\"1\" conaffinity=\"3\"/></default>\n"
    << "  <worldbody>\n";
  // Robot geoms collide with the world (contype 1, conaffinity 3) and with the other arm's
  // (right: contype 2, conaffinity 5; left: 4 and 3), never with their own arm's.
  auto robot_geom = [&](const std::string& name, const std::string& label, const Vec3& a,
                        const Vec3& b, double radius, int depth) {
    const bool right = label.rfind("right", 0) == 0;
    x << std::string(depth, ' ') << "<geom name=\"" << name << "\" type=\"capsule\" contype=\""
      << (right ? 2 : 4) << "\" conaffinity=\"" << (right ? 5 : 3) << "\" fromto=\"" << vec(a * kM)
      << " " << vec(b * kM) << "\" size=\"" << num(radius * kM) << "\"/>\n";
    out.geoms.push_back({name, GeomRole::robot, label});
  };
  for (Arm arm : kArms) {
    const ArmModel& a = robot.arm(arm);
    const auto inertials = read_inertials(robot, a);
    const std::string side = to_string(arm);
    for (int i = 0; i < a.dof; ++i) {
      const JointModel& j = a.joints[i];
      const int d = 4 + 2 * i;
      const std::string pad(d, ' ');
      x << pad << "<body name=\"" << detail::part_name(arm, "b", i + 1) << "\" pos=\""
        << vec(j.origin.translation() * kM) << "\" quat=\"" << quat(j.origin.rotation()) << "\">\n"
        << pad << "  <joint name=\"" << part_name(arm, "j", i + 1) << "\" type=\"hinge\" axis=\""
        << vec(j.axis) << "\" range=\"" << num(j.lower) << " " << num(j.upper) << "\"/>\n";
      const Inertial& in = inertials[i];
      const Eigen::Matrix3d& I = in.inertia;
      x << pad << "  <inertial pos=\"" << vec(in.com) << "\" mass=\"" << num(in.mass)
        << "\" fullinertia=\"" << num(I(0, 0)) << " " << num(I(1, 1)) << " " << num(I(2, 2)) << " "
        << num(I(0, 1)) << " " << num(I(0, 2)) << " " << num(I(1, 2)) << "\"/>\n";
      // The links rigid in this joint's body: to the next joint, or the end-effector to the tool.
      // A link over more joints (six joints: the wrist) is the rehearsal's alone.
      for (const ArmLink& l : a.links) {
        if (l.from != i || l.to != i + 1) continue;
        if (l.to < a.dof) {
          robot_geom(part_name(arm, "link", i + 1), side + " " + l.name, Vec3::Zero(),
                     a.joints[i + 1].origin.translation(), l.radius, d + 2);
        }
      }
      if (i == a.dof - 1) {
        const Vec3 tip = a.tool.translation();
        robot_geom(part_name(arm, "hand"), side + " end-effector", Vec3::Zero(),
                   hand_capsule_end(Vec3::Zero(), tip, a.hand_radius), a.hand_radius, d + 2);
        x << pad << "  <site name=\"" << part_name(arm, "tool") << "\" pos=\"" << vec(tip * kM)
          << "\" quat=\"" << quat(a.tool.rotation()) << "\"/>\n";
      }
    }
    for (int i = a.dof - 1; i >= 0; --i) x << std::string(4 + 2 * i, ' ') << "</body>\n";
  }
  // The table spans the scene's boxes with room around them, clear of the robot's body.
  Vec3 lo(10, -120, 0), hi(150, 120, 0);
  auto cover = [&](const Box& b) {
    lo = lo.cwiseMin(b.min_corner() - Vec3(20, 20, 0));
    hi = hi.cwiseMax(b.max_corner() + Vec3(20, 20, 0));
  };
  cover(target);
  for (const Box& b : scene.objects) cover(b);
  for (const Box& b : scene.obstacles) cover(b);
  const Vec3 table_centre((lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2,
                          scene.table_z - o.table_thickness / 2);
  const Vec3 table_half((hi.x() - lo.x()) / 2, (hi.y() - lo.y()) / 2, o.table_thickness / 2);
  x << "    <geom name=\"table\" type=\"box\" pos=\"" << vec(table_centre * kM) << "\" size=\""
    << vec(table_half * kM) << "\"/>\n";
  out.geoms.push_back({"table", GeomRole::table, "table"});
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Box& b = scene.obstacles[i];
    const std::string name = "obstacle_" + std::to_string(i);
    x << "    <geom name=\"" << name << "\" type=\"box\" pos=\"" << vec(b.centre() * kM)
      << "\" size=\"" << vec(b.size * kM / 2) << "\"/>\n";
    out.geoms.push_back({name, GeomRole::obstacle, b.name});
  }
  auto free_box = [&](const Box& b, const std::string& name, double mass, GeomRole role) {
    x << "    <body name=\"" << name << "\" pos=\"" << vec(b.centre() * kM)
      << "\"><freejoint/><geom name=\"" << name << "\" type=\"box\" size=\"" << vec(b.size * kM / 2)
      << "\" mass=\"" << num(mass) << "\"/></body>\n";
    out.geoms.push_back({name, role, b.name});
  };
  free_box(target, "target", o.target_mass, GeomRole::target);
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].name != target.name)
      free_box(scene.objects[i], "object_" + std::to_string(i), o.object_mass, GeomRole::object);
  x << "  </worldbody>\n  <actuator>\n";
  for (Arm arm : kArms)
    for (int i = 0; i < robot.arm(arm).dof; ++i) {
      const double effort = robot.arm(arm).joints[i].effort;
      const double e = effort > 0 ? effort : 100.0;  // a URDF without <limit effort>
      x << "    <motor name=\"" << part_name(arm, "m", i + 1) << "\" joint=\""
        << part_name(arm, "j", i + 1) << "\" ctrlrange=\"" << num(-e) << " " << num(e) << "\"/>\n";
    }
  x << "  </actuator>\n</mujoco>\n";
  out.xml = x.str();
  return out;
}

}  // namespace detail

std::string world_mjcf(const RobotModel& robot, const Scene& scene, const Box& target,
                       const WorldOptions& options) {
  return detail::build_mjcf(robot, scene, target, options).xml;
}

}  // namespace cogil
