// The URDF subset ISAC's description uses: links with collision cylinders, revolute and fixed
// joints with origin, axis and limits. Lengths in metres are converted to centimetres here.
#include <tinyxml2.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <vector>

#include "core/error.h"
#include "core/json_field.h"
#include "core/read_file.h"
#include "robot/robot_model.h"

namespace cogil {
namespace {

constexpr double kCmPerMetre = 100.0;

struct UrdfJoint {
  std::string name;
  std::string type;
  std::string parent;
  std::string child;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // cm
  Vec3 axis = Vec3::UnitX();
  double lower = 0, upper = 0, velocity = 0, effort = 0;
};

struct UrdfLink {
  std::string name;
  double cylinder_radius = -1;  // cm; negative when the link has no collision cylinder
};

class Reader {
 public:
  explicit Reader(std::string where) : where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& element, std::string_view value,
                         std::string_view why) const {
    throw_input_error(where_, element, value, why);
  }

  std::string attribute(const tinyxml2::XMLElement& e, const std::string& path,
                        const char* name) const {
    const char* text = e.Attribute(name);
    if (text == nullptr) fail(path, "", std::string("has no attribute '") + name + "'");
    return text;
  }

  double number(std::string_view text, const std::string& path) const {
    const auto first = text.find_first_not_of(" \t\n\r");
    if (first == std::string_view::npos) fail(path, "''", "is not a number");
    const std::string_view trimmed =
        text.substr(first, text.find_last_not_of(" \t\n\r") - first + 1);
    double value = 0;
    const auto [end, ec] = std::from_chars(trimmed.data(), trimmed.data() + trimmed.size(), value);
    if (ec != std::errc() || end != trimmed.data() + trimmed.size() || !std::isfinite(value)) {
      fail(path, "'" + std::string(text) + "'", "is not a finite number");
    }
    return value;
  }

  Vec3 triple(const char* text, const std::string& path) const {
    std::vector<std::string_view> parts;
    std::string_view rest(text);
    while (!rest.empty()) {
      const auto start = rest.find_first_not_of(" \t\n\r");
      if (start == std::string_view::npos) break;
      rest.remove_prefix(start);
      const auto stop = std::min(rest.find_first_of(" \t\n\r"), rest.size());
      parts.push_back(rest.substr(0, stop));
      rest.remove_prefix(stop);
    }
    if (parts.size() != 3) fail(path, "'" + std::string(text) + "'", "is not three numbers");
    return {number(parts[0], path), number(parts[1], path), number(parts[2], path)};
  }

  // <origin xyz="m m m" rpy="roll pitch yaw"/>: R = Rz(yaw) Ry(pitch) Rx(roll) (URDF standard).
  Eigen::Isometry3d origin(const tinyxml2::XMLElement* e, const std::string& path) const {
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    if (e == nullptr) return x;
    if (const char* xyz = e->Attribute("xyz")) {
      x.translation() = kCmPerMetre * triple(xyz, path + "/origin@xyz");
    }
    if (const char* rpy = e->Attribute("rpy")) {
      const Vec3 a = triple(rpy, path + "/origin@rpy");
      x.linear() =
          (Eigen::AngleAxisd(a.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
           Eigen::AngleAxisd(a.x(), Vec3::UnitX()))
              .toRotationMatrix();
    }
    return x;
  }

  UrdfLink link(const tinyxml2::XMLElement& e) const {
    UrdfLink link;
    link.name = attribute(e, "robot/link", "name");
    const std::string path = "link[" + link.name + "]";
    for (auto* c = e.FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
      const auto* geometry = c->FirstChildElement("geometry");
      const auto* cylinder = geometry ? geometry->FirstChildElement("cylinder") : nullptr;
      if (cylinder == nullptr) continue;
      const std::string cpath = path + "/collision/geometry/cylinder@radius";
      link.cylinder_radius = kCmPerMetre * number(attribute(*cylinder, cpath, "radius"), cpath);
      if (link.cylinder_radius <= 0)
        fail(cpath, std::to_string(link.cylinder_radius), "is not positive");
    }
    return link;
  }

  UrdfJoint joint(const tinyxml2::XMLElement& e) const {
    UrdfJoint j;
    j.name = attribute(e, "robot/joint", "name");
    const std::string path = "joint[" + j.name + "]";
    j.type = attribute(e, path, "type");
    const auto* parent = e.FirstChildElement("parent");
    const auto* child = e.FirstChildElement("child");
    if (parent == nullptr) fail(path + "/parent", "", "is missing");
    if (child == nullptr) fail(path + "/child", "", "is missing");
    j.parent = attribute(*parent, path + "/parent", "link");
    j.child = attribute(*child, path + "/child", "link");
    j.origin = origin(e.FirstChildElement("origin"), path);
    if (j.type != "revolute") return j;
    if (const auto* axis = e.FirstChildElement("axis")) {
      j.axis = triple(attribute(*axis, path + "/axis", "xyz").c_str(), path + "/axis@xyz");
      if (j.axis.norm() < 1e-9) fail(path + "/axis@xyz", "0 0 0", "is not a direction");
      j.axis.normalize();
    }
    const auto* limit = e.FirstChildElement("limit");
    if (limit == nullptr) fail(path + "/limit", "", "is missing (required for a revolute joint)");
    const std::string lpath = path + "/limit";
    j.lower = number(attribute(*limit, lpath, "lower"), lpath + "@lower");
    j.upper = number(attribute(*limit, lpath, "upper"), lpath + "@upper");
    j.velocity = number(attribute(*limit, lpath, "velocity"), lpath + "@velocity");
    j.effort = number(attribute(*limit, lpath, "effort"), lpath + "@effort");
    if (!(j.lower < j.upper)) {
      fail(lpath, std::to_string(j.lower) + ".." + std::to_string(j.upper), "is an empty range");
    }
    return j;
  }

  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

ArmModel build_arm(const Reader& reader, Arm arm, const ArmDescription& d,
                   const std::map<std::string, UrdfJoint>& joint_by_child,
                   const std::map<std::string, UrdfLink>& links, const std::string& root) {
  const std::string& tool_link = d.tool_link;
  if (!links.contains(tool_link))
    reader.fail("robot/link", tool_link, "is missing (the tool point)");
  std::vector<const UrdfJoint*> chain;  // tool -> root
  for (std::string link = tool_link; link != root;) {
    const auto it = joint_by_child.find(link);
    if (it == joint_by_child.end() || chain.size() > links.size()) {
      reader.fail("link[" + link + "]", "", "is not connected to the root link '" + root + "'");
    }
    chain.push_back(&it->second);
    link = it->second.parent;
  }
  ArmModel model;
  model.arm = arm;
  model.tool_link = tool_link;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  int n = 0;
  std::array<std::string, kMaxArmDof> child_links;
  // Joints before the arm's first link are folded into its mounting at their zero position.
  bool in_arm = d.first_link.empty() || d.first_link == root;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const UrdfJoint& j = **it;
    const std::string path = "joint[" + j.name + "]";
    pending = pending * j.origin;
    if (!in_arm) {
      in_arm = j.child == d.first_link;
      continue;
    }
    if (j.type == "fixed") continue;
    if (j.type != "revolute")
      reader.fail(path + "@type", j.type, "is not supported (revolute or fixed)");
    if (n == kMaxArmDof) {
      reader.fail(path, "",
                  "is an 8th revolute joint on the path to '" + tool_link + "' (expected 6 or 7)");
    }
    model.joints[n] = {j.name, pending, j.axis, j.lower, j.upper, j.velocity, j.effort};
    child_links[n] = j.child;
    model.lower[n] = j.lower;
    model.upper[n] = j.upper;
    pending.setIdentity();
    ++n;
  }
  if (!in_arm) {
    reader.fail("link[" + d.first_link + "]", "",
                "is not on the path from '" + root + "' to '" + tool_link + "' (the first link)");
  }
  if (n < 6) {
    reader.fail("link[" + tool_link + "]", std::to_string(n),
                "revolute joints on its path from the root (expected 6 or 7)");
  }
  model.dof = n;
  model.tool = pending;
  if (d.joint_values != 0 && d.joint_values != n) {
    reader.fail("link[" + tool_link + "]", std::to_string(n),
                "revolute joints on its path, but the description gives " +
                    std::to_string(d.joint_values) + " values per joint field");
  }
  if (!d.links.empty()) {
    model.links = d.links;
    for (ArmLink& l : model.links) {
      if (l.to == kMaxArmDof + 1) l.to = n;  // "tool"
      if (l.from >= n || l.to > n) {
        reader.fail("link[" + tool_link + "]", l.name,
                    "names a joint past the arm's " + std::to_string(n));
      }
      const UrdfLink& link = links.at(child_links[l.from]);
      if (l.radius <= 0 || (link.cylinder_radius > 0 && !d.radii_override_urdf))
        l.radius = link.cylinder_radius;
      if (l.radius <= 0) {
        reader.fail("link[" + link.name + "]/collision/geometry/cylinder", "",
                    "is missing (the width of the description's '" + l.name + "')");
      }
    }
    if (model.links.back().to != n || model.links.back().from != n - 1) {
      reader.fail("link[" + tool_link + "]", model.links.back().name,
                  "is the description's last link, but not from the last joint to the tool");
    }
    model.hand_radius = model.links.back().radius;
  } else {
    if (n != 6) {
      reader.fail("link[" + tool_link + "]", std::to_string(n),
                  "revolute joints: an arm of 7 needs its links in a robot description");
    }
    const auto radius = [&](int joint_index, const char* what, const std::optional<double>& given) {
      const UrdfLink& link = links.at(child_links[joint_index]);
      if (given && (d.radii_override_urdf || link.cylinder_radius <= 0)) return *given;
      if (link.cylinder_radius <= 0) {
        reader.fail("link[" + link.name + "]/collision/geometry/cylinder", "",
                    std::string("is missing (the ") + what + "'s width)");
      }
      return link.cylinder_radius;
    };
    model.upper_arm_radius = radius(1, "upper arm", d.upper_arm_radius);
    model.forearm_radius = radius(2, "forearm", d.forearm_radius);
    model.hand_radius = radius(5, "hand", d.hand_radius);
    model.links = {{"link 2", 1, 2, model.upper_arm_radius},
                   {"link 3", 2, 3, model.forearm_radius},
                   {"wrist", 3, 5, model.forearm_radius},
                   {"end-effector", 5, 6, model.hand_radius}};
  }
  if (d.lower) model.lower = *d.lower;
  if (d.upper) model.upper = *d.upper;
  for (int i = 0; i < n; ++i) {
    model.joints[i].lower = model.lower[i];
    model.joints[i].upper = model.upper[i];
    if (d.effort) model.joints[i].effort = (*d.effort)[i];
  }
  return model;
}

// `where` (the URDF) names the source of errors; `source` is the file the model was read from.
RobotModel parse_urdf(std::string_view urdf, const std::string& where,
                      const RobotDescription& description, const std::string& source) {
  Reader reader(where);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(urdf.data(), urdf.size()) != tinyxml2::XML_SUCCESS) {
    reader.fail("line " + std::to_string(doc.ErrorLineNum()), "", doc.ErrorStr());
  }
  const auto* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) reader.fail("robot", "", "root element is missing");
  std::map<std::string, UrdfLink> links;
  for (auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    UrdfLink link = reader.link(*e);
    const std::string name = link.name;
    if (!links.emplace(name, std::move(link)).second)
      reader.fail("robot/link", name, "is defined twice");
  }
  std::map<std::string, UrdfJoint> joint_by_child;
  for (auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    UrdfJoint j = reader.joint(*e);
    const std::string path = "joint[" + j.name + "]";
    if (!links.contains(j.parent)) reader.fail(path + "/parent@link", j.parent, "is not a link");
    if (!links.contains(j.child)) reader.fail(path + "/child@link", j.child, "is not a link");
    const std::string child = j.child;
    if (!joint_by_child.emplace(child, std::move(j)).second) {
      reader.fail(path + "/child@link", child, "already has a parent joint");
    }
  }
  std::string root = description.base_link;
  if (!root.empty() && !links.contains(root))
    reader.fail("robot/link", root, "is missing (the base link)");
  for (const auto& [name, link] : links) {
    if (!description.base_link.empty()) break;
    if (joint_by_child.contains(name)) continue;
    if (!root.empty())
      reader.fail("robot/link", name, "is a second root (the first is '" + root + "')");
    root = name;
  }
  if (root.empty()) reader.fail("robot", "", "has no root link");
  ArmModel right = build_arm(reader, Arm::right, description.right, joint_by_child, links, root);
  ArmModel left = build_arm(reader, Arm::left, description.left, joint_by_child, links, root);
  return RobotModel(
      description.name.empty() ? reader.attribute(*robot, "robot", "name") : description.name,
      source, std::move(right), std::move(left), {description.right.home, description.left.home},
      where);
}

// 6 or 7 numbers, one per joint; every joint field of one arm gives as many.
JointVector joint_vector(const JsonField& f, int& count) {
  const int n = static_cast<int>(f.size());
  if (n != 6 && n != 7) f.fail("is not an array of 6 or 7 numbers (one per joint)");
  if (count != 0 && n != count)
    f.fail("has " + std::to_string(n) + " numbers, another joint field " + std::to_string(count));
  count = n;
  JointVector v = JointVector::Zero();
  for (int i = 0; i < n; ++i) v[i] = f.at(static_cast<std::size_t>(i)).number();
  return v;
}

double positive(const JsonField& f) {
  const double x = f.number();
  if (x <= 0) f.fail("is not positive");
  return x;
}

void check_keys(const JsonField& f, std::initializer_list<const char*> known) {
  if (!f.json().is_object()) f.fail("is not an object");
  for (const auto& [key, value] : f.json().items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) f.at(key).fail("is not a known field");
  }
}

// {"name": "link 2", "from": 2, "to": 3 | "tool", "radius_cm": 6}, joints numbered from 1.
std::vector<ArmLink> arm_links(const JsonField& f) {
  if (f.size() == 0 || f.size() > kMaxArmLinks)
    f.fail("is not an array of 1 to " + std::to_string(kMaxArmLinks) + " links");
  std::vector<ArmLink> out;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const JsonField l = f.at(i);
    check_keys(l, {"name", "from", "to", "radius_cm"});
    ArmLink link;
    link.name = l.at("name").string();
    const JsonField from = l.at("from"), to = l.at("to");
    const double a = from.number();
    if (a != std::floor(a) || a < 1 || a > kMaxArmDof) from.fail("is not a joint number 1..7");
    link.from = static_cast<int>(a) - 1;
    if (to.json().is_string()) {
      if (to.string() != "tool") to.fail("is neither a joint number nor \"tool\"");
      link.to = kMaxArmDof + 1;  // resolved to the arm's dof by the reader
    } else {
      const double b = to.number();
      if (b != std::floor(b) || b <= a || b > kMaxArmDof) to.fail("is not a later joint's number");
      link.to = static_cast<int>(b) - 1;
    }
    if (const auto r = l.find("radius_cm")) link.radius = positive(*r);
    out.push_back(std::move(link));
  }
  return out;
}

ArmDescription arm_description(const JsonField& f) {
  check_keys(f, {"tool", "first", "radii_cm", "radii_override_urdf", "lower_rad", "upper_rad",
                 "effort_nm", "home_rad", "links"});
  ArmDescription d;
  d.tool_link = f.at("tool").string();
  if (d.tool_link.empty()) f.at("tool").fail("is empty");
  if (const auto first = f.find("first")) d.first_link = first->string();
  if (const auto r = f.find("radii_cm")) {
    check_keys(*r, {"upper_arm", "forearm", "hand"});
    if (const auto x = r->find("upper_arm")) d.upper_arm_radius = positive(*x);
    if (const auto x = r->find("forearm")) d.forearm_radius = positive(*x);
    if (const auto x = r->find("hand")) d.hand_radius = positive(*x);
  }
  if (const auto o = f.find("radii_override_urdf")) d.radii_override_urdf = o->boolean();
  int& n = d.joint_values;
  if (const auto x = f.find("lower_rad")) d.lower = joint_vector(*x, n);
  if (const auto x = f.find("upper_rad")) d.upper = joint_vector(*x, n);
  if (const auto x = f.find("effort_nm")) {
    d.effort = joint_vector(*x, n);
    for (int i = 0; i < n; ++i)
      if ((*d.effort)[i] <= 0) x->at(static_cast<std::size_t>(i)).fail("is not positive");
  }
  if (const auto x = f.find("home_rad")) d.home = joint_vector(*x, n);
  if (const auto x = f.find("links")) d.links = arm_links(*x);
  return d;
}

}  // namespace

RobotModel parse_robot_model(std::string_view urdf, const std::string& where,
                             const RobotDescription& description) {
  return parse_urdf(urdf, where, description, where);
}

RobotModel read_robot_description(const std::string& path) {
  const Json json = read_json_file(path);
  const JsonField top(json, path);
  check_keys(top, {"name", "note", "urdf", "base", "arms"});
  RobotDescription d;
  if (const auto name = top.find("name")) d.name = name->string();
  const JsonField urdf = top.at("urdf");
  d.urdf = urdf.string();
  if (d.urdf.empty()) urdf.fail("is empty");
  if (const auto base = top.find("base")) d.base_link = base->string();
  const JsonField arms = top.at("arms");
  check_keys(arms, {"right", "left"});
  d.right = arm_description(arms.at("right"));
  d.left = arm_description(arms.at("left"));
  const std::filesystem::path file(d.urdf);
  const std::string urdf_path =
      file.is_absolute() ? d.urdf : (std::filesystem::path(path).parent_path() / file).string();
  const std::optional<std::string> text = file_contents(urdf_path);
  if (!text) urdf.fail("names a file that cannot be opened (" + urdf_path + ")");
  RobotModel model = parse_urdf(*text, urdf_path, d, path);
  // The description's own limits and home, checked against each other.
  for (Arm a : kArms) {
    const ArmModel& arm = model.arm(a);
    const JsonField f = arms.at(std::string(to_string(a)));
    for (int i = 0; i < arm.dof; ++i) {
      if (!(arm.lower[i] < arm.upper[i])) {
        (f.has("lower_rad") ? f.at("lower_rad") : f.at("upper_rad"))
            .at(static_cast<std::size_t>(i))
            .fail("leaves an empty joint range (" + std::to_string(arm.lower[i]) + ".." +
                  std::to_string(arm.upper[i]) + ")");
      }
      if (d.arm(a).home && (arm.home[i] < arm.lower[i] || arm.home[i] > arm.upper[i]))
        f.at("home_rad").at(static_cast<std::size_t>(i)).fail("is outside the joint's limits");
    }
  }
  return model;
}

RobotModel read_robot_model(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".json") return read_robot_description(path);
  return parse_robot_model(read_file_contents(path), path);
}

}  // namespace cogil
