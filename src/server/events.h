// server: the live status of Fig. 51's GUI. Each stage of a command (parsing, sequencing,
// generation, rehearsal per arm, decision, execution) and of teaching (recording, generalizing,
// stored) is published here as it happens and sent to every subscriber as a server-sent event.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace cogil {

struct StatusEvent {
  std::uint64_t id = 0;  // 1, 2, ... in the order published
  std::string task;      // "command" or "teaching"
  std::string stage;     // "parsing", "sequencing", ..., "stored"
  std::string detail;
};

// The SSE text of one event: "id: N\nevent: stage\ndata: {json}\n\n".
std::string sse_text(const StatusEvent& event);

class StatusEvents {
 public:
  void publish(const std::string& task, const std::string& stage, const std::string& detail);
  // The events after `after` (at most the last kKept), waiting up to `wait_ms` for one.
  std::vector<StatusEvent> since(std::uint64_t after, int wait_ms);
  std::uint64_t last_id();
  // Wakes every waiting subscriber (the server is stopping).
  void close();
  bool closed();

  static constexpr std::size_t kKept = 1000;

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<StatusEvent> events_;
  std::uint64_t next_ = 1;
  bool closed_ = false;
};

}  // namespace cogil
