// Built as C++17 (see ros_io.h).
#include "ros_io.h"

#include <geometry_msgs/PointStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>

#include <map>
#include <stdexcept>

namespace cogil::rosio {

struct Node::Impl {
  std::unique_ptr<ros::NodeHandle> nh;
  std::map<std::string, ros::Publisher> pubs;
  std::vector<ros::Subscriber> subs;

  template <class M>
  ros::Publisher& pub(const std::string& topic, bool latched = false) {
    auto it = pubs.find(topic);
    if (it == pubs.end()) it = pubs.emplace(topic, nh->advertise<M>(topic, 10, latched)).first;
    return it->second;
  }
};

Node::Node(int& argc, char** argv, const std::string& name) : impl_(new Impl) {
  ros::init(argc, argv, name);
  impl_->nh = std::make_unique<ros::NodeHandle>();
}

Node::~Node() {
  impl_->subs.clear();
  impl_->pubs.clear();
  impl_->nh.reset();
  ros::shutdown();
}

bool Node::ok() const {
  return ros::ok();
}

void Node::spin_once(double timeout_s) {
  ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(timeout_s));
}

double Node::now() const {
  return ros::Time::now().toSec();
}

bool Node::wait_for_master(double timeout_s) const {
  return ros::master::check() || (ros::WallDuration(timeout_s).sleep() && ros::master::check());
}

void Node::publish_string(const std::string& topic, const std::string& text, bool latched) {
  std_msgs::String m;
  m.data = text;
  impl_->pub<std_msgs::String>(topic, latched).publish(m);
}

void Node::subscribe_string(const std::string& topic, std::function<void(const std::string&)> f) {
  impl_->subs.push_back(impl_->nh->subscribe<std_msgs::String>(
      topic, 10, [f](const std_msgs::String::ConstPtr& m) { f(m->data); }, ros::VoidConstPtr(),
      ros::TransportHints().tcpNoDelay()));
}

void Node::publish_trajectory(const std::string& topic, const JointTrajectory& t) {
  trajectory_msgs::JointTrajectory m;
  m.header.stamp = ros::Time(t.stamp);
  m.header.frame_id = t.frame_id;
  m.joint_names = t.joint_names;
  for (std::size_t k = 0; k < t.times.size(); ++k) {
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions = t.positions[k];
    p.time_from_start = ros::Duration(t.times[k]);
    m.points.push_back(p);
  }
  impl_->pub<trajectory_msgs::JointTrajectory>(topic).publish(m);
}

void Node::subscribe_trajectory(const std::string& topic,
                                std::function<void(const JointTrajectory&)> f) {
  impl_->subs.push_back(impl_->nh->subscribe<trajectory_msgs::JointTrajectory>(
      topic, 10,
      [f](const trajectory_msgs::JointTrajectory::ConstPtr& m) {
        JointTrajectory t;
        t.stamp = m->header.stamp.toSec();
        t.frame_id = m->header.frame_id;
        t.joint_names = m->joint_names;
        for (const auto& p : m->points) {
          t.times.push_back(p.time_from_start.toSec());
          t.positions.push_back(p.positions);
        }
        f(t);
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
}

void Node::publish_joint_state(const std::vector<std::string>& names, const std::vector<double>& q,
                               const std::vector<double>& qd) {
  sensor_msgs::JointState m;
  m.header.stamp = ros::Time::now();
  m.name = names;
  m.position = q;
  m.velocity = qd;
  impl_->pub<sensor_msgs::JointState>("/joint_states").publish(m);
}

void Node::publish_paths(const std::string& topic, const std::vector<Path>& paths) {
  visualization_msgs::MarkerArray a;
  for (const Path& p : paths) {
    visualization_msgs::Marker m;
    m.header.frame_id = "base";
    m.header.stamp = ros::Time::now();
    m.ns = p.ns;
    m.id = p.id;
    m.type = visualization_msgs::Marker::LINE_STRIP;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1;
    m.scale.x = 0.01;
    m.color.r = p.rgb[0], m.color.g = p.rgb[1], m.color.b = p.rgb[2], m.color.a = 1;
    for (const auto& q : p.points) {
      geometry_msgs::Point g;
      g.x = q[0], g.y = q[1], g.z = q[2];
      m.points.push_back(g);
    }
    a.markers.push_back(m);
  }
  impl_->pub<visualization_msgs::MarkerArray>(topic, true).publish(a);
}

void Node::subscribe_joint_state(
    std::function<void(const std::vector<std::string>&, const std::vector<double>&)> f) {
  impl_->subs.push_back(impl_->nh->subscribe<sensor_msgs::JointState>(
      "/joint_states", 100,
      [f](const sensor_msgs::JointState::ConstPtr& m) { f(m->name, m->position); },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
}

void Node::subscribe_paths(const std::string& topic,
                           std::function<void(const std::vector<Path>&)> f) {
  impl_->subs.push_back(impl_->nh->subscribe<visualization_msgs::MarkerArray>(
      topic, 10,
      [f](const visualization_msgs::MarkerArray::ConstPtr& a) {
        std::vector<Path> paths;
        for (const auto& m : a->markers) {
          if (m.type != visualization_msgs::Marker::LINE_STRIP) continue;
          Path p{m.ns, m.id, {m.color.r, m.color.g, m.color.b}, {}};
          for (const auto& g : m.points) p.points.push_back({g.x, g.y, g.z});
          paths.push_back(std::move(p));
        }
        f(paths);
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
}

int Node::subscribers(const std::string& topic) const {
  auto it = impl_->pubs.find(topic);
  return it == impl_->pubs.end() ? 0 : static_cast<int>(it->second.getNumSubscribers());
}

void write_bag(const std::string& path, const std::string& prefix, const BagDemonstration& d) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  const double t0 = 1000;  // bag times must be positive; the stamps keep the samples' times
  std_msgs::String info;
  info.data = d.info_json;
  bag.write(prefix + "/info", ros::Time(t0), info);
  for (const BagSample& s : d.samples) {
    const ros::Time at(t0 + s.t);
    std_msgs::Bool grip;
    grip.data = s.grip;
    bag.write(prefix + "/grip", at - ros::Duration(1e-6), grip);  // before its sample
    geometry_msgs::PointStamped p;
    p.header.stamp = at;
    p.header.frame_id = "base";
    p.point.x = s.hand_m[0], p.point.y = s.hand_m[1], p.point.z = s.hand_m[2];
    bag.write(prefix + "/hand", at, p);
  }
  bag.close();
}

BagDemonstration read_bag(const std::string& path, const std::string& prefix) {
  BagDemonstration d;
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    rosbag::View view(bag,
                      rosbag::TopicQuery({prefix + "/hand", prefix + "/grip", prefix + "/info"}));
    bool grip = false;
    double first = -1;
    for (const rosbag::MessageInstance& m : view) {
      if (auto s = m.instantiate<std_msgs::String>()) {
        d.info_json = s->data;
      } else if (auto g = m.instantiate<std_msgs::Bool>()) {
        grip = g->data;
      } else if (auto p = m.instantiate<geometry_msgs::PointStamped>()) {
        const double t = p->header.stamp.toSec();
        if (first < 0) first = t;
        d.samples.push_back({t - first, {p->point.x, p->point.y, p->point.z}, grip});
      }
    }
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(e.what());
  }
  return d;
}

}  // namespace cogil::rosio
