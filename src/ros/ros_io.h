// ros: the one place that includes ROS 1's headers (ros_io.cpp). Debian's ROS 1 message headers
// do not compile as C++20 (they use std::allocator<void>::rebind, removed in C++20), so
// ros_io.cpp is built as C++17 and this header holds only plain C++17 types: the nodes
// (nodes.cpp, C++20) reach ROS through it.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace cogil::rosio {

// trajectory_msgs/JointTrajectory: positions (rad) at times from its start (s).
struct JointTrajectory {
  double stamp = 0;  // header.stamp, s: trajectories of one plan share it
  std::string frame_id;
  std::vector<std::string> joint_names;
  std::vector<double> times;
  std::vector<std::vector<double>> positions;
};

// A visualization_msgs/Marker LINE_STRIP, metres.
struct Path {
  std::string ns;
  int id = 0;
  std::array<float, 3> rgb{0, 0, 1};
  std::vector<std::array<double, 3>> points;
};

// One ROS node: ros::init (which strips roslaunch's remapping arguments from argv) and a handle.
class Node {
 public:
  Node(int& argc, char** argv, const std::string& name);
  ~Node();
  bool ok() const;
  void spin_once(double timeout_s);  // handles the callbacks that are due
  double now() const;                // ros::Time::now(), s
  bool wait_for_master(double timeout_s) const;

  void publish_string(const std::string& topic, const std::string& text, bool latched = false);
  void subscribe_string(const std::string& topic, std::function<void(const std::string&)> f);
  void publish_trajectory(const std::string& topic, const JointTrajectory& t);
  void subscribe_trajectory(const std::string& topic,
                            std::function<void(const JointTrajectory&)> f);
  void publish_joint_state(const std::vector<std::string>& names, const std::vector<double>& q,
                           const std::vector<double>& qd);
  void publish_paths(const std::string& topic, const std::vector<Path>& paths);
  // sensor_msgs/JointState on /joint_states: names and positions (rad).
  void subscribe_joint_state(
      std::function<void(const std::vector<std::string>&, const std::vector<double>&)> f);
  // The LINE_STRIP markers of a visualization_msgs/MarkerArray.
  void subscribe_paths(const std::string& topic, std::function<void(const std::vector<Path>&)> f);
  int subscribers(const std::string& topic) const;  // of a topic this node publishes

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A recorded demonstration in a bag: geometry_msgs/PointStamped hand positions (metres, base
// frame), std_msgs/Bool grip (closed = true) and one std_msgs/String with the demonstration's
// other fields as JSON.
struct BagSample {
  double t = 0;  // header.stamp, s
  std::array<double, 3> hand_m{};
  bool grip = false;
};
struct BagDemonstration {
  std::string info_json;
  std::vector<BagSample> samples;
};
// Topics: <prefix>/hand, <prefix>/grip, <prefix>/info.
void write_bag(const std::string& path, const std::string& prefix, const BagDemonstration& d);
// std::runtime_error when the bag cannot be read; samples empty when the topic has none.
BagDemonstration read_bag(const std::string& path, const std::string& prefix);

}  // namespace cogil::rosio
