#include "server/events.h"

#include <chrono>

#include "core/json_field.h"

namespace cogil {

std::string sse_text(const StatusEvent& e) {
  const Json data = {{"id", e.id}, {"task", e.task}, {"stage", e.stage}, {"detail", e.detail}};
  return "id: " + std::to_string(e.id) + "\nevent: stage\ndata: " + data.dump() + "\n\n";
}

void StatusEvents::publish(const std::string& task, const std::string& stage,
                           const std::string& detail) {
  {
    std::lock_guard lock(mutex_);
    events_.push_back({next_++, task, stage, detail});
    if (events_.size() > kKept) events_.pop_front();
  }
  changed_.notify_all();
}

std::vector<StatusEvent> StatusEvents::since(std::uint64_t after, int wait_ms) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, std::chrono::milliseconds(wait_ms),
                    [&] { return closed_ || next_ - 1 > after; });
  std::vector<StatusEvent> out;
  for (const StatusEvent& e : events_)
    if (e.id > after) out.push_back(e);
  return out;
}

std::uint64_t StatusEvents::last_id() {
  std::lock_guard lock(mutex_);
  return next_ - 1;
}

void StatusEvents::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool StatusEvents::closed() {
  std::lock_guard lock(mutex_);
  return closed_;
}

}  // namespace cogil
