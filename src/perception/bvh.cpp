// perception: BVH motion capture (Biovision Hierarchy) as a skeleton stream. HIERARCHY: ROOT,
// JOINT and End Site blocks with OFFSET and CHANNELS (positions and rotations in any order, each
// rotation about the joint's own moved axes, in the order listed); MOTION: Frames, Frame Time and
// one line of channel values per frame. Forward kinematics gives each joint's position per frame.
#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "perception/skeleton.h"

namespace cogil {
namespace {

struct Token {
  std::string text;
  int line = 0;
};

struct BvhJoint {
  std::string name;  // "" for an End Site
  int parent = -1;
  Vec3 offset = Vec3::Zero();
  std::vector<int> channels;  // 0-2 X/Y/Z position, 3-5 X/Y/Z rotation
  int first_channel = 0;
  std::vector<int> children;
};

class Parser {
 public:
  Parser(std::vector<Token> tokens, std::string file)
      : t_(std::move(tokens)), file_(std::move(file)) {}

  const Token& peek() {
    if (i_ >= t_.size())
      throw_input_error(file_, "line " + std::to_string(t_.empty() ? 0 : t_.back().line), "",
                        "the file ends inside the HIERARCHY (truncated?)");
    return t_[i_];
  }
  Token next() {
    Token t = peek();
    ++i_;
    return t;
  }
  void expect(const std::string& word) {
    const Token t = next();
    if (t.text != word) fail(t, "'" + word + "' is expected here (a broken hierarchy)");
  }
  [[noreturn]] void fail(const Token& t, const std::string& why) {
    throw_input_error(file_, "line " + std::to_string(t.line), "'" + t.text + "'", why);
  }
  double number() {
    const Token t = next();
    char* end = nullptr;
    const double x = std::strtod(t.text.c_str(), &end);
    if (end != t.text.c_str() + t.text.size() || !std::isfinite(x)) fail(t, "is not a number");
    return x;
  }

  // After ROOT/JOINT name or End Site: { OFFSET x y z [CHANNELS n ...] children }.
  void block(int index, int depth) {
    expect("{");
    expect("OFFSET");
    Vec3 offset;
    for (int k = 0; k < 3; ++k) offset[k] = number();  // in order (not as three arguments)
    joints[std::size_t(index)].offset = offset;
    if (!joints[std::size_t(index)].name.empty()) {
      expect("CHANNELS");
      const Token count = peek();
      const double n = number();
      if (n < 0 || n > 6 || n != std::floor(n)) fail(count, "is not a channel count (0-6)");
      joints[std::size_t(index)].first_channel = channels;
      for (int c = 0; c < int(n); ++c) {
        const Token name = next();
        static const std::map<std::string, int> kinds = {{"Xposition", 0}, {"Yposition", 1},
                                                         {"Zposition", 2}, {"Xrotation", 3},
                                                         {"Yrotation", 4}, {"Zrotation", 5}};
        const auto k = kinds.find(name.text);
        if (k == kinds.end()) fail(name, "is not a channel (Xposition ... Zrotation)");
        joints[std::size_t(index)].channels.push_back(k->second);
      }
      channels += int(n);
    }
    for (;;) {
      const Token t = next();
      if (t.text == "}") return;
      if (joints[std::size_t(index)].name.empty()) fail(t, "an End Site has no children");
      if (t.text == "JOINT") {
        add(next().text, index, depth + 1);
      } else if (t.text == "End") {
        expect("Site");
        add("", index, depth + 1);
      } else {
        fail(t, "is not JOINT, End Site or '}' (a broken hierarchy)");
      }
    }
  }
  void add(const std::string& name, int parent, int depth = 0) {
    // Deeper than any body (a hand's finger is about 10 joints from the root): a broken or
    // hostile file, refused before it can exhaust the stack.
    if (depth > kMaxDepth)
      fail(t_[i_ - 1], "nests joints deeper than " + std::to_string(kMaxDepth) + " levels");
    const int index = int(joints.size());
    joints.push_back({name, parent, Vec3::Zero(), {}, 0, {}});
    if (parent >= 0) joints[std::size_t(parent)].children.push_back(index);
    block(index, depth);
  }

  static constexpr int kMaxDepth = 64;

  std::vector<Token> t_;
  std::string file_;
  std::size_t i_ = 0;
  std::vector<BvhJoint> joints;
  int channels = 0;
};

std::vector<Token> tokenize(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw_input_error(path, "", "", "cannot be opened");
  std::vector<Token> tokens;
  int line = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++line;
    std::stringstream s(raw);
    for (std::string w; s >> w;) tokens.push_back({w, line});
  }
  return tokens;
}

std::string normalized(std::string name) {
  if (const auto colon = name.rfind(':'); colon != std::string::npos) name = name.substr(colon + 1);
  std::string out;
  for (char c : name)
    if (c != '_' && c != ' ' && c != '.') out += char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

int find_joint(const std::vector<BvhJoint>& joints, const std::string& side,
               const std::vector<std::string>& stems) {
  for (const std::string& stem : stems)
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const std::string n = normalized(joints[i].name);
      if (n == side + stem || n == side.substr(0, 1) + stem) return int(i);
    }
  return -1;
}

// Shoulder, elbow, wrist and hand point of one side, by the usual names (CMU, Mixamo, Poser and
// the like): RightArm / RightUpArm / rShldr / RightShoulder, RightForeArm / RightElbow,
// RightWrist or else RightHand, the hand point RightHand below a RightWrist or else the wrist's
// first child (a finger joint or its End Site).
std::array<int, kArmJoints> arm_joints(const std::vector<BvhJoint>& joints, Arm arm) {
  const std::string side = arm == Arm::right ? "right" : "left";
  std::array<int, kArmJoints> j{};
  j[0] = find_joint(joints, side, {"arm", "uparm", "upperarm", "shldr", "shoulder"});
  j[1] = find_joint(joints, side, {"forearm", "lowarm", "lowerarm", "elbow"});
  const int wrist = find_joint(joints, side, {"wrist"});
  j[2] = wrist >= 0 ? wrist : find_joint(joints, side, {"hand"});
  j[3] = -1;
  if (wrist >= 0) j[3] = find_joint(joints, side, {"hand"});
  if (j[3] < 0 && j[2] >= 0 && !joints[std::size_t(j[2])].children.empty())
    j[3] = joints[std::size_t(j[2])].children.front();
  return j;
}

Eigen::Matrix3d rotation(int kind, double degrees) {
  const Vec3 axis = kind == 3 ? Vec3::UnitX() : kind == 4 ? Vec3::UnitY() : Vec3::UnitZ();
  return Eigen::AngleAxisd(degrees * M_PI / 180, axis).toRotationMatrix();
}

// Every joint's position (file units) for one frame's channel values.
std::vector<Vec3> forward_kinematics(const std::vector<BvhJoint>& joints, const double* values) {
  std::vector<Eigen::Isometry3d> global(joints.size());
  std::vector<Vec3> positions(joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i) {  // parents come before their children
    const BvhJoint& j = joints[i];
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translation() = j.offset;
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
      const double v = values[j.first_channel + int(c)];
      if (j.channels[c] < 3)
        local.translation()[j.channels[c]] += v;
      else
        r = r * rotation(j.channels[c], v);
    }
    local.linear() = r;
    global[i] = j.parent < 0 ? local : global[std::size_t(j.parent)] * local;
    positions[i] = global[i].translation();
  }
  return positions;
}

}  // namespace

SkeletonStream read_bvh(const std::string& path, const SkeletonOptions& options) {
  Parser p(tokenize(path), path);
  p.expect("HIERARCHY");
  p.expect("ROOT");
  p.add(p.next().text, -1);
  p.expect("MOTION");
  p.expect("Frames:");
  const Token frames_token = p.peek();
  const double frames = p.number();
  // Every frame needs a line of its own, so more frames than lines cannot be there.
  if (frames < 1 || frames != std::floor(frames) || frames > double(p.t_.size()))
    p.fail(frames_token, "is not a frame count (1 up to the file's lines)");
  p.expect("Frame");
  p.expect("Time:");
  const Token dt_token = p.peek();
  const double dt = p.number();
  if (dt <= 0) p.fail(dt_token, "is not a positive frame time");

  SkeletonStream s;
  s.file = path;
  s.format = "bvh";
  s.where_kind = "line";
  s.arm = options.arm;
  const auto j = arm_joints(p.joints, options.arm);
  static const char* role[] = {"shoulder (RightArm, RightShoulder ...)", "elbow",
                               "wrist (RightHand)", "hand point (a child of the wrist)"};
  for (int k : {0, 2, 3})
    if (j[std::size_t(k)] < 0)
      throw_input_error(path, "HIERARCHY", to_string(options.arm),
                        std::string("arm has no ") + role[k] + " joint");
  const auto other = arm_joints(p.joints, cogil::other(options.arm))[0];

  // The motion: one line of values per frame.
  std::vector<double> values(std::size_t(p.channels));
  const int first_line = p.i_ < p.t_.size() ? p.t_[p.i_].line : 0;
  int line = first_line - 1;
  double cm_per_unit = options.bvh_unit_cm;
  for (int f = 0; f < int(frames); ++f) {
    if (p.i_ >= p.t_.size())
      throw_input_error(path, "frame " + std::to_string(f + 1),
                        std::to_string(int(frames)) + " frames",
                        "are announced but the file ends here (truncated)");
    line = p.t_[p.i_].line;
    for (int c = 0; c < p.channels; ++c) {
      if (p.i_ >= p.t_.size() || p.t_[p.i_].line != line)
        throw_input_error(path,
                          "frame " + std::to_string(f + 1) + " (line " + std::to_string(line) + ")",
                          std::to_string(c) + " values",
                          "where the hierarchy has " + std::to_string(p.channels) +
                              " channels (a truncated frame)");
      values[std::size_t(c)] = p.number();
    }
    if (p.i_ < p.t_.size() && p.t_[p.i_].line == line)
      p.fail(p.t_[p.i_],
             "is more values than the hierarchy's " + std::to_string(p.channels) + " channels");
    const std::vector<Vec3> at = forward_kinematics(p.joints, values.data());
    if (f == 0) {
      if (cm_per_unit <= 0) {  // from the arm: an adult's is 0.5-0.7 m
        const Vec3 elbow = j[1] >= 0 ? at[std::size_t(j[1])] : at[std::size_t(j[2])];
        const double arm =
            (elbow - at[std::size_t(j[0])]).norm() + (at[std::size_t(j[2])] - elbow).norm();
        if (arm >= 0.3 && arm <= 1.2)
          cm_per_unit = 100;
        else if (arm >= 30 && arm <= 120)
          cm_per_unit = 1;
        else if (arm >= 300 && arm <= 1200)
          cm_per_unit = 0.1;
        else
          throw_input_error(path, "HIERARCHY", std::to_string(arm),
                            "is the arm's length in file units: neither metres, centimetres nor "
                            "millimetres (give the unit)");
      }
      // Y up; forward from the shoulders at the first frame (the torso stays still), or the
      // format's habit of facing +Z when the other shoulder is missing.
      const Vec3 up = Vec3::UnitY();
      Vec3 left = Vec3::UnitX();
      if (other >= 0) {
        const Vec3 across = options.arm == Arm::right
                                ? at[std::size_t(other)] - at[std::size_t(j[0])]
                                : at[std::size_t(j[0])] - at[std::size_t(other)];
        const Vec3 flat(across.x(), 0, across.z());
        if (flat.norm() > 1e-9) left = flat.normalized();
      }
      const Vec3 forward = left.cross(up);
      s.body_from_sensor.row(0) = forward.transpose();
      s.body_from_sensor.row(1) = left.transpose();
      s.body_from_sensor.row(2) = up.transpose();
    }
    ArmFrame frame;
    frame.t = f * dt;
    frame.where = line;
    for (int k = 0; k < kArmJoints; ++k) {
      if (j[std::size_t(k)] < 0) continue;
      frame.joint[std::size_t(k)] = at[std::size_t(j[std::size_t(k)])] * cm_per_unit;
      frame.seen[std::size_t(k)] = true;
    }
    s.frames.push_back(frame);
  }
  if (p.i_ < p.t_.size())
    p.fail(p.t_[p.i_], "follows the " + std::to_string(int(frames)) + " announced frames");
  return s;
}

}  // namespace cogil
