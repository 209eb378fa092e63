#pragma once
// The wire format between leggo's controller and a drive driver (docs/guide/hardware-driver.md).
//
// Two fixed-size messages travel over iceoryx shared memory, one of each per
// control period:
//   driver → controller  StateMessage   joint encoders, SEA torques, the IMU
//   controller → driver  CommandMessage joint torques, answering one state
// Plain data only (no pointers, no heap, standard layout): a chunk in shared
// memory is read in place by the other process. This header needs nothing
// but the C++ standard library, so a vendor's driver can include it alone.
//
// Joint order: leg-major FL, ML, RL, FR, MR, RR; coxa, femur, tibia within a
// leg (index = 3 × leg + joint), as leggo's plant interface.
//
// Versioning: `version` is kWireVersion of the writer. A reader refuses (and
// counts) messages of another version; any change to a message's layout or
// meaning raises kWireVersion.

#include <cstdint>
#include <type_traits>

namespace leggo::hardware {

inline constexpr std::uint32_t kWireVersion = 1;
inline constexpr int kWireJoints = 18;

/// iceoryx service names: service "leggo", instance = the link's name
/// (`--link`, default "leggo-<user id>": shm_link.hpp's defaultLinkName()),
/// event "state" or "command".
inline constexpr const char* kServiceName = "leggo";
inline constexpr const char* kStateEvent = "state";
inline constexpr const char* kCommandEvent = "command";

/// StateMessage::flags
inline constexpr std::uint32_t kStateImuValid = 1u << 0;  ///< the imu_* fields hold a sample

struct StateMessage {
  std::uint32_t version = kWireVersion;
  std::uint32_t flags = 0;
  std::uint64_t sequence = 0;  ///< 1, 2, 3 … one per period; a gap is a lost message
  std::int64_t stamp_ns = 0;   ///< CLOCK_MONOTONIC when the joints were read, ns
  double time = 0.0;           ///< s of plant time since the driver started (simulated time for the simulator)
  double q[kWireJoints] = {};    ///< rad, joint encoders
  double qd[kWireJoints] = {};   ///< rad/s
  double tau[kWireJoints] = {};  ///< N·m, measured (series spring) joint torque
  double imu_orientation[4] = {1, 0, 0, 0};  ///< w, x, y, z: body to world
  double imu_angular_velocity[3] = {};       ///< rad/s, body frame
  double imu_linear_acceleration[3] = {};    ///< m/s², specific force, body frame
  double imu_stamp = 0.0;                    ///< s of plant time the IMU sample was taken
};

/// CommandMessage::mode
enum class CommandMode : std::uint32_t {
  Torque = 0,  ///< apply `tau`
  Damp = 1,    ///< the controller has stopped the robot: damp the joints (the drive's own damping law)
};

struct CommandMessage {
  std::uint32_t version = kWireVersion;
  CommandMode mode = CommandMode::Torque;
  std::uint64_t sequence = 0;  ///< 1, 2, 3 … one per command
  std::uint64_t answers = 0;   ///< the StateMessage::sequence this command was computed from
  std::int64_t stamp_ns = 0;   ///< CLOCK_MONOTONIC when it was sent, ns
  double tau[kWireJoints] = {};  ///< N·m, joint torque, within the joints' peak ratings
};

static_assert(std::is_standard_layout_v<StateMessage> && std::is_trivially_copyable_v<StateMessage>);
static_assert(std::is_standard_layout_v<CommandMessage> && std::is_trivially_copyable_v<CommandMessage>);
// The layout is part of the version: a change of size is a change of version.
static_assert(sizeof(StateMessage) == 552, "StateMessage layout changed: raise kWireVersion");
static_assert(sizeof(CommandMessage) == 176, "CommandMessage layout changed: raise kWireVersion");

}  // namespace leggo::hardware
