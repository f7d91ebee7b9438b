// wire: the dissertation's TCP packets (Chapter IV, "Communication", Fig. 48) as a codec.
//
// The laptop (central executive and memory) sent the control computer Octavia 602-byte packets
// of via points, and the vision computer Sally sent the laptop 1224-byte packets of a
// demonstration. The text gives the counts and sizes; what it leaves open is chosen here and
// written down in README "Wire packets" and docs/interface.md:
//  - Packet[i] counts 2-byte values in the via-point packet (301 x 2 = 602) and 4-byte values in
//    the demonstration packet (306 x 4 = 1224); the text's "Packet[208], Packet[209],
//    Packet[300]" for point 100 reads as 298, 299, 300, and its second "object at the beginning"
//    (Packet[303..305]) as the object at the end.
//  - Byte order little-endian (the original ran C# on x86 Windows).
//  - Via points: signed 16-bit integers in millimetres in the robot base frame (+-3276.7 cm);
//    the "double variables (4 bytes)" of the demonstration: IEEE-754 binary32, millimetres too.
//  - Operation codes (not listed in the text): 0 hold (the points are ignored), 1 move the right
//    arm through the points, 2 move the left arm through them.
// In memory every position is in centimetres, as everywhere in cogil.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/types.h"

namespace cogil::wire {

inline constexpr std::size_t kPoints = 100;
inline constexpr std::size_t kViaPointPacketSize = 2 + kPoints * 3 * 2;         // 602
inline constexpr std::size_t kDemonstrationPacketSize = (kPoints + 2) * 3 * 4;  // 1224

enum class OpCode : std::int16_t { hold = 0, move_right = 1, move_left = 2 };
const char* to_string(OpCode op);
OpCode op_code_of(Arm arm);

// kPoints zero points. `std::array<Vec3, N> a{}` leaves Eigen's vectors uninitialized: a default
// packet held NaNs in the sanitizer build.
inline std::array<Vec3, kPoints> zero_points() {
  std::array<Vec3, kPoints> points;
  points.fill(Vec3::Zero());
  return points;
}

struct ViaPointPacket {
  OpCode op = OpCode::hold;
  std::array<Vec3, kPoints> points = zero_points();  // cm, base frame
};

struct DemonstrationPacket {
  std::array<Vec3, kPoints> hand = zero_points();  // cm, base frame
  Vec3 object_start = Vec3::Zero();                // cm
  Vec3 object_end = Vec3::Zero();                  // cm
};

using Bytes = std::vector<std::uint8_t>;

// InputError (naming `where`) for a coordinate that is not finite or not representable (whole
// millimetres within a 16-bit integer, or a binary32 for the demonstration).
Bytes encode(const ViaPointPacket& packet, const std::string& where = "via-point packet");
Bytes encode(const DemonstrationPacket& packet, const std::string& where = "demonstration packet");

// InputError for a packet of another size ("short"/"long"), an unknown operation code, or a
// coordinate that is not finite.
ViaPointPacket decode_via_points(std::span<const std::uint8_t> bytes,
                                 const std::string& where = "via-point packet");
DemonstrationPacket decode_demonstration(std::span<const std::uint8_t> bytes,
                                         const std::string& where = "demonstration packet");

// `points` (cm) sampled at 100 instants evenly spaced over `times` (linear interpolation; a
// single point is repeated). InputError when empty or when times and points differ in length.
std::array<Vec3, kPoints> resample(const std::vector<double>& times,
                                   const std::vector<Vec3>& points);

// The demonstration packet as a demonstration file's content: sample k at t = k * period with
// the gripper open; the target named `target`, of `size`.
Demonstration to_demonstration(const DemonstrationPacket& packet, double period,
                               const std::string& target, const Vec3& size);
// A demonstration's hand path resampled to 100 points and its target's start and end.
DemonstrationPacket to_packet(const Demonstration& demonstration);

}  // namespace cogil::wire
