// fuzz: a stream of bridge frames carrying the wire packets (bridge/frames.h read_frame; a socket
// pair stands in for TCP).
// Bad input must be an InputError; anything else escaping is a finding.
#include <sys/socket.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <span>

#include "bridge/frames.h"
#include "core/error.h"

using namespace cogil;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 60000) return 0;  // within one socket buffer, so writing never blocks
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM, 0, fds) != 0) return 0;
  if (write(fds[1], data, size) != static_cast<ssize_t>(size)) std::abort();
  close(fds[1]);
  try {
    while (const auto frame = bridge::read_frame(fds[0], std::chrono::milliseconds(50))) {
      try {
        if (frame->kind == bridge::Kind::via_points)
          (void)wire::decode_via_points(frame->payload);
        else if (frame->kind == bridge::Kind::demonstration)
          (void)wire::decode_demonstration(frame->payload);
      } catch (const InputError&) {
      }
    }
  } catch (const InputError&) {
  }
  close(fds[0]);
  return 0;
}
