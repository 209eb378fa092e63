// iceoryx behind the link classes of shm_link.hpp. Nothing of iceoryx leaks
// into the header, so the controller and a vendor's driver see only the
// wire format.
#include "leggo/hardware/shm_link.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>

#include "leggo/io/output_file.hpp"
#include "leggo/io/owner_lock.hpp"
#include "iceoryx_hoofs/cxx/optional.hpp"
#include "iceoryx_hoofs/log/logmanager.hpp"
#include "iceoryx_posh/iceoryx_posh_types.hpp"
#include "iceoryx_posh/popo/publisher.hpp"
#include "iceoryx_posh/popo/subscriber.hpp"
#include "iceoryx_posh/popo/wait_set.hpp"
#include "iceoryx_posh/runtime/posh_runtime.hpp"

namespace leggo::hardware {

std::int64_t monotonicNanoseconds() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

void closeLinkWithin(double grace_s, int exit_code, const char* who, const std::function<void()>& close) {
  std::mutex m;
  std::condition_variable cv;
  bool closed = false;
  std::thread watchdog([&] {
    std::unique_lock<std::mutex> lock(m);
    if (cv.wait_for(lock, std::chrono::duration<double>(grace_s), [&] { return closed; })) return;
    std::fflush(stdout);
    std::fprintf(stderr,
                 "%s: the shared-memory link did not close within %.1f s: a process that died on it holds one of "
                 "its locks (killed while it published); ending without closing it (restart iox-roudi before the "
                 "next run)\n",
                 who, grace_s);
    std::fflush(stderr);
    std::_Exit(exit_code);
  });
  close();
  {
    const std::lock_guard<std::mutex> lock(m);
    closed = true;
  }
  cv.notify_one();
  watchdog.join();
}

namespace {

// RouDi listens on a Unix datagram socket; a connect() succeeds only while a
// RouDi has it bound (a stale socket file left by a killed one refuses).
bool roudiAnswers(std::string& where) {
  where = std::string(iox::platform::IOX_UDS_SOCKET_PATH_PREFIX) + iox::roudi::IPC_CHANNEL_ROUDI_NAME;
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, where.c_str(), sizeof(address.sun_path) - 1);
  const bool ok = ::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0;
  ::close(fd);
  return ok;
}

std::string& appName() {
  static std::string name = "a leggo process";
  return name;
}

// A link name becomes a file name (its locks) and an iceoryx id.
void checkLinkName(const std::string& link) {
  const bool plain = !link.empty() && link.size() <= iox::capro::IdString_t::capacity() && link.front() != '.' &&
                     std::all_of(link.begin(), link.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '-';
                     });
  if (!plain) {
    throw LinkError("the link's name must be 1 to " + std::to_string(iox::capro::IdString_t::capacity()) +
                    " characters of letters, digits and ._- (not starting with a dot), not '" + link + "'");
  }
}

// This end's owner lock on the link, or a LinkError naming who has it.
std::unique_ptr<io::OwnerLock> claimEnd(const std::string& link, const char* end, const char* has) {
  checkLinkName(link);
  const std::string me = appName() + ", PID " + std::to_string(::getpid());
  std::string holder;
  std::unique_ptr<io::OwnerLock> lock;
  try {
    lock = io::OwnerLock::tryTake(linkLockPath(link, end), appName(), holder);
  } catch (const io::OutputError& e) {
    throw LinkError(std::string("cannot claim link '") + link + "' for this " + end + ": " + e.what());
  }
  if (!lock) {
    throw LinkError("link '" + link + "' " + has + ": " + holder + "; this " + end + " (" + me +
                    ") is refused. One " + end + " per link: stop the other, or give each its own --link");
  }
  return lock;
}

iox::capro::IdString_t idString(const std::string& s, const char* what) {
  if (s.empty() || s.size() > iox::capro::IdString_t::capacity())
    throw LinkError(std::string("the link's ") + what + " must be 1 to " +
                    std::to_string(iox::capro::IdString_t::capacity()) + " characters, not '" + s + "'");
  return iox::capro::IdString_t(iox::cxx::TruncateToCapacity, s.c_str());
}

iox::capro::ServiceDescription service(const std::string& link, const char* event) {
  return {idString(kServiceName, "service"), idString(link, "name"), idString(event, "event")};
}

// The newest message of one topic, read in place, with the counts of what was seen.
template <class T>
class Receiver {
 public:
  Receiver(const iox::capro::ServiceDescription& topic, LinkCounters& counters)
      : subscriber_(topic, options()), counters_(counters) {
    waitset_.attachState(subscriber_, iox::popo::SubscriberState::HAS_DATA).or_else([](auto) {
      throw LinkError("iceoryx refused to attach a subscriber to its wait set");
    });
  }
  ~Receiver() { waitset_.detachState(subscriber_, iox::popo::SubscriberState::HAS_DATA); }

  const T* wait(double timeout_s) {
    if (timeout_s > 0.0 && !subscriber_.hasData())
      waitset_.timedWait(iox::units::Duration::fromNanoseconds(static_cast<std::uint64_t>(timeout_s * 1e9)));
    bool got = false;
    for (;;) {
      auto taken = subscriber_.take();
      if (taken.has_error()) break;  // NO_CHUNK_AVAILABLE: the queue is empty
      ++counters_.received;
      auto& sample = taken.value();
      if (sample->version != kWireVersion) {
        ++counters_.wrong_version;
        continue;  // released here
      }
      const std::uint64_t seq = sample->sequence;
      if (seq <= last_sequence_) {
        ++counters_.restarts;
      } else if (last_sequence_ != 0) {
        counters_.lost += seq - last_sequence_ - 1;
      }
      last_sequence_ = seq;
      if (got) ++counters_.superseded;
      held_ = std::move(sample);  // releases the one held before
      got = true;
    }
    return got ? held_.value().get() : nullptr;
  }
  bool senderPresent() const { return subscriber_.getSubscriptionState() == iox::SubscribeState::SUBSCRIBED; }

 private:
  static iox::popo::SubscriberOptions options() {
    iox::popo::SubscriberOptions o;
    o.queueCapacity = 8;   // a few periods: a control loop reads only the newest
    o.historyRequest = 0;  // nothing from before it joined
    return o;
  }
  using Sample = std::remove_reference_t<decltype(std::declval<iox::popo::Subscriber<T>&>().take().value())>;

  iox::popo::Subscriber<T> subscriber_;
  iox::popo::WaitSet<1> waitset_;
  iox::cxx::optional<Sample> held_;
  std::uint64_t last_sequence_ = 0;
  LinkCounters& counters_;
};

// Loans a chunk, lets the caller fill it in place, publishes it.
template <class T>
class Sender {
 public:
  Sender(const iox::capro::ServiceDescription& topic, LinkCounters& counters) : publisher_(topic), counters_(counters) {}

  T* loan() {
    if (loaned_) return loaned_.value().get();
    auto result = publisher_.loan();
    if (result.has_error()) {
      ++counters_.loan_failures;
      return nullptr;
    }
    loaned_ = std::move(result.value());
    return loaned_.value().get();
  }
  std::uint64_t publish() {
    if (!loaned_) return 0;
    T* m = loaned_.value().get();
    m->version = kWireVersion;
    m->sequence = ++sequence_;
    if (m->stamp_ns == 0) m->stamp_ns = monotonicNanoseconds();
    loaned_.value().publish();
    loaned_.reset();
    ++counters_.sent;
    return sequence_;
  }
  bool receiverPresent() const { return publisher_.hasSubscribers(); }

 private:
  using Sample = std::remove_reference_t<decltype(std::declval<iox::popo::Publisher<T>&>().loan().value())>;

  iox::popo::Publisher<T> publisher_;
  iox::cxx::optional<Sample> loaned_;
  std::uint64_t sequence_ = 0;
  LinkCounters& counters_;
};

}  // namespace

bool roudiRunning() {
  std::string where;
  return roudiAnswers(where);
}

std::string defaultLinkName() { return "leggo-" + std::to_string(::getuid()); }

std::string linkLockPath(const std::string& link_name, const char* end) {
  // Beside RouDi's own socket: machine-wide, as the link is.
  return std::string(iox::platform::IOX_UDS_SOCKET_PATH_PREFIX) + "leggo-link." + link_name + "." + end + ".lock";
}

void joinSharedMemory(const std::string& app_name) {
  static std::once_flag once;
  std::string where;
  if (!roudiAnswers(where))
    throw LinkError("iceoryx's RouDi is not running (nothing answers on " + where +
                    "): start `iox-roudi` first (Debian package iceoryx)");
  std::call_once(once, [&] {
    // iceoryx's warnings and errors reach stderr; its info and debug lines do not.
    iox::log::LogManager::GetLogManager().SetDefaultLogLevel(iox::log::LogLevel::kWarn,
                                                             iox::log::LogLevelOutput::kHideLogLevel);
    appName() = app_name;
    const std::string name = app_name + "-" + std::to_string(::getpid());
    iox::runtime::PoshRuntime::initRuntime(iox::RuntimeName_t(iox::cxx::TruncateToCapacity, name.c_str()));
  });
}

struct DriverLink::Impl {
  Impl(const std::string& link)
      : owner(claimEnd(link, "driver", "already has a driver")),
        state(service(link, kStateEvent), counters),
        command(service(link, kCommandEvent), counters) {}
  std::unique_ptr<io::OwnerLock> owner;  // first: no port is offered before the link is this driver's
  LinkCounters counters;
  Sender<StateMessage> state;
  Receiver<CommandMessage> command;
};

DriverLink::DriverLink(const std::string& link_name) : impl_(std::make_unique<Impl>(link_name)) {}
DriverLink::~DriverLink() = default;
StateMessage* DriverLink::loanState() { return impl_->state.loan(); }
std::uint64_t DriverLink::publishState() { return impl_->state.publish(); }
const CommandMessage* DriverLink::waitCommand(double timeout_s) { return impl_->command.wait(timeout_s); }
bool DriverLink::controllerConnected() const { return impl_->state.receiverPresent(); }
LinkCounters DriverLink::counters() const { return impl_->counters; }

struct ControllerLink::Impl {
  Impl(const std::string& link)
      : owner(claimEnd(link, "controller", "is already served by a controller")),
        state(service(link, kStateEvent), counters),
        command(service(link, kCommandEvent), counters) {}
  std::unique_ptr<io::OwnerLock> owner;  // first: no port is offered before the link is this controller's
  LinkCounters counters;
  Receiver<StateMessage> state;
  Sender<CommandMessage> command;
};

ControllerLink::ControllerLink(const std::string& link_name) : impl_(std::make_unique<Impl>(link_name)) {}
ControllerLink::~ControllerLink() = default;
const StateMessage* ControllerLink::waitState(double timeout_s) { return impl_->state.wait(timeout_s); }
CommandMessage* ControllerLink::loanCommand() { return impl_->command.loan(); }
std::uint64_t ControllerLink::publishCommand() { return impl_->command.publish(); }
bool ControllerLink::driverConnected() const { return impl_->state.senderPresent(); }
LinkCounters ControllerLink::counters() const { return impl_->counters; }

}  // namespace leggo::hardware
