// A real roscore on a free loopback port and the cogil-ros nodes as child processes, for the
// tests and the benchmark. Each stops with SIGINT.
#pragma once

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>
#include "core/test/paths.h"

namespace cogil::test {

inline int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

inline bool port_open(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return ok;
}

// A child process (the environment is this process's); stopped with SIGINT when destroyed.
class Child {
 public:
  explicit Child(std::vector<std::string> argv, const std::string& log = "/dev/null") {
    pid_ = ::fork();
    if (pid_ == 0) {
      // Standard error too: a grandchild left behind (roscore's rosmaster) must not hold the
      // test's own output open, or ctest waits for it until its timeout.
      if (std::freopen(log.c_str(), "w", stdout) == nullptr) std::_Exit(127);
      ::dup2(::fileno(stdout), STDERR_FILENO);
      std::vector<char*> args;
      for (std::string& a : argv) args.push_back(a.data());
      args.push_back(nullptr);
      ::setpgid(0, 0);  // roscore's children stop with it
      ::execvp(args[0], args.data());
      std::_Exit(127);
    }
  }
  ~Child() { stop(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  bool running() { return pid_ > 0 && ::waitpid(pid_, nullptr, WNOHANG) == 0; }
  void stop() {
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGINT);
    for (int i = 0; i < 300 && ::waitpid(pid_, nullptr, WNOHANG) == 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (::waitpid(pid_, nullptr, WNOHANG) == 0) {
      ::kill(-pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

// roscore on 127.0.0.1:<free port>; this process's ROS_MASTER_URI, ROS_IP, ROS_HOME and
// ROS_LOG_DIR point at it and at `dir`.
class RosCore {
 public:
  explicit RosCore(const std::filesystem::path& dir) : port_(free_port()), dir_(dir) {
    ::setenv("ROS_MASTER_URI", ("http://127.0.0.1:" + std::to_string(port_)).c_str(), 1);
    ::setenv("ROS_IP", "127.0.0.1", 1);
    ::setenv("ROS_HOME", dir.c_str(), 1);
    ::setenv("ROS_LOG_DIR", dir.c_str(), 1);
    core_ =
        std::make_unique<Child>(std::vector<std::string>{"roscore", "-p", std::to_string(port_)},
                                (dir / "roscore.log").string());
    for (int i = 0; i < 200 && !port_open(port_); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!port_open(port_)) throw std::runtime_error("roscore did not start");
  }
  // roslaunch starts rosmaster and rosout in sessions of their own: when roscore is killed
  // before it stops them (a loaded machine), they are stopped here by their log folder.
  ~RosCore() {
    core_.reset();
    const std::string pattern = "__log:=" + dir_.string() + "/";
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
      const std::string name = e.path().filename().string();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      std::ifstream in(e.path() / "cmdline", std::ios::binary);
      const std::string cmdline((std::istreambuf_iterator<char>(in)), {});
      if (cmdline.find(pattern) != std::string::npos) ::kill(std::stoi(name), SIGKILL);
    }
  }
  RosCore(const RosCore&) = delete;
  RosCore& operator=(const RosCore&) = delete;
  int port() const { return port_; }

 private:
  int port_;
  std::filesystem::path dir_;
  std::unique_ptr<Child> core_;
};

inline std::string cogil_ros() {
  return test::binary_dir() + "/cogil-ros";
}

}  // namespace cogil::test
