#pragma once
// The two ends of the hardware boundary over iceoryx zero-copy shared memory
// (wire_format.hpp has the messages; docs/guide/hardware-driver.md the protocol):
//   DriverLink      in the drive driver: publishes states, takes commands
//   ControllerLink  in `leggo serve --plant shm`: takes states, publishes commands
// Messages are written in place into a chunk loaned from shared memory and
// read in place by the other process: no copy, no heap allocation per
// message on either side, no exception after construction. Each receiver
// keeps the newest message (a control loop wants the latest state, not a
// backlog) and counts what it saw: lost sequence numbers, messages
// superseded before it read them, wrong versions, restarts of the sender.
//
// iceoryx needs its broker, RouDi (`iox-roudi`, Debian package iceoryx),
// running on the machine: joinSharedMemory() says so if it is not.

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "leggo/hardware/wire_format.hpp"

namespace leggo::hardware {

class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Whether a RouDi answers on this machine now.
bool roudiRunning();

/// The link name when none is given: "leggo-<user id>", so that two users
/// (or a user and a test run that names its own) do not join each other's
/// robot by default.
std::string defaultLinkName();

/// Where a link end's owner lock lives: one file per link and end
/// ("driver" or "controller"), machine-wide like RouDi itself.
std::string linkLockPath(const std::string& link_name, const char* end);

/// Registers this process with iceoryx's RouDi, once per process, as
/// `app_name` followed by the process id (the name the link locks give). Throws LinkError when no RouDi
/// answers (instead of iceoryx's own 60 s wait and abort).
void joinSharedMemory(const std::string& app_name);

/// What one end of the link has seen; all counts since construction.
struct LinkCounters {
  std::uint64_t sent = 0;           ///< messages published
  std::uint64_t received = 0;       ///< messages taken from the queue
  std::uint64_t superseded = 0;     ///< of those, skipped for a newer one taken at the same time
  std::uint64_t lost = 0;           ///< sequence numbers that never arrived (gaps)
  std::uint64_t wrong_version = 0;  ///< messages refused: another wire version
  std::uint64_t restarts = 0;       ///< the sender's sequence went back (it restarted)
  std::uint64_t loan_failures = 0;  ///< no free chunk to publish into (the message was not sent)
};

/// CLOCK_MONOTONIC in ns: the stamps' clock, the same in every process on the machine.
std::int64_t monotonicNanoseconds();

/// Runs `close` (a link's destruction) — unless it blocks: a process killed
/// while it published on the link can die holding a lock of one of its
/// ports in shared memory, and iceoryx 2.0 then blocks for ever whoever
/// touches that port next (its issues #779, #1711; seen in CI: `leggo
/// sim-driver` stopped by SIGINT after its controller was killed). After
/// `grace_s` the process ends with `exit_code`, saying why on stderr
/// (`who` leads the line). Call it last: what the program had to say, said.
void closeLinkWithin(double grace_s, int exit_code, const char* who, const std::function<void()>& close);
/// s the commands give a link to close (closing takes milliseconds).
inline constexpr double kLinkCloseGrace = 3.0;

// One driver and one controller per link. Each end holds an owner lock on
// the link for its life (io::OwnerLock: released by the kernel if the
// process dies); a second driver, or a second controller, is refused with a
// LinkError naming the one that has it (two drivers both answered every
// command, and the controller saw their interleaved sequences as thousands
// of restarts).

class DriverLink {
 public:
  /// Offers `link_name`'s state and subscribes to its commands. joinSharedMemory() first.
  /// Throws LinkError when another driver has the link.
  explicit DriverLink(const std::string& link_name = defaultLinkName());
  ~DriverLink();
  DriverLink(const DriverLink&) = delete;
  DriverLink& operator=(const DriverLink&) = delete;

  /// A state to fill in place, in shared memory; nullptr if no chunk is free
  /// (counted as a loan failure). Valid until publishState().
  StateMessage* loanState();
  /// Sends the loaned state: sets its version and next sequence number, and
  /// its stamp to now if the driver left it 0. Returns the sequence number (0: nothing was loaned).
  std::uint64_t publishState();
  /// Waits up to `timeout_s` (0: not at all) for commands; returns the newest
  /// that arrived since the last call, or nullptr. It stays valid until the next call.
  const CommandMessage* waitCommand(double timeout_s);
  /// Whether a controller subscribes to the states.
  bool controllerConnected() const;
  LinkCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class ControllerLink {
 public:
  /// Subscribes to `link_name`'s states and offers its commands. joinSharedMemory() first.
  /// Throws LinkError when another controller serves the link.
  explicit ControllerLink(const std::string& link_name = defaultLinkName());
  ~ControllerLink();
  ControllerLink(const ControllerLink&) = delete;
  ControllerLink& operator=(const ControllerLink&) = delete;

  /// Waits up to `timeout_s` for states; returns the newest that arrived
  /// since the last call, or nullptr. It stays valid until the next call.
  const StateMessage* waitState(double timeout_s);
  /// A command to fill in place; nullptr if no chunk is free (counted).
  CommandMessage* loanCommand();
  /// Sends it (version, sequence, stamp as publishState()); returns its sequence number.
  std::uint64_t publishCommand();
  bool driverConnected() const;
  LinkCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace leggo::hardware
