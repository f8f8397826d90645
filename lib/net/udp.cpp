#include "ssltool/net/udp.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cstring>
#include <ctime>
#include <string>
#include <system_error>
#include <utility>

#include <arpa/inet.h>
#include <fmt/format.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

std::system_error systemError(const std::string& what) {
  return std::system_error(errno, std::generic_category(), what);
}

/// Closes on scope exit unless released: the constructors throw half-way through.
class FdGuard {
 public:
  explicit FdGuard(int fd) : fd_(fd) {}
  ~FdGuard() {
    if (fd_ >= 0) {
      ::close(fd_);
    }
  }
  FdGuard(const FdGuard&) = delete;
  FdGuard& operator=(const FdGuard&) = delete;
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

bool parseIpv4(std::string_view text, in_addr& out) {
  const std::string s(text);
  return ::inet_pton(AF_INET, s.c_str(), &out) == 1;
}

std::string formatIpv4(const in_addr& address) {
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &address, text, sizeof text);
  return text;
}

bool isInterfaceName(std::string_view name) {
  if (name.empty() || name.size() >= IF_NAMESIZE) {
    return false;
  }
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '-' || c == '_' || c == ':';
  });
}

std::string knownInterfaces() {
  std::string names;
  if (struct if_nameindex* list = ::if_nameindex()) {
    for (struct if_nameindex* i = list; i->if_index != 0 && i->if_name != nullptr; ++i) {
      names += names.empty() ? "" : ", ";
      names += i->if_name;
    }
    ::if_freenameindex(list);
  }
  return names;
}

/// An interface as the socket options want it: an index (0: none) and an IPv4 address (any: none).
struct Interface {
  in_addr address{};
  int index = 0;
  bool given = false;
};

Interface resolveInterface(const UdpEndpoint& endpoint) {
  Interface result;
  result.address.s_addr = htonl(INADDR_ANY);
  const std::string& name = endpoint.interface_address;
  if (name.empty()) {
    return result;
  }
  result.given = true;
  if (parseIpv4(name, result.address)) {
    return result;
  }
  if (!isInterfaceName(name)) {
    throw InputError(fmt::format("{}: interface: expected an IPv4 address or an interface name, got \"{}\"",
                                 toString(endpoint), shownValue(name)));
  }
  const unsigned index = ::if_nametoindex(name.c_str());
  if (index == 0) {
    throw InputError(fmt::format("{}: interface \"{}\": no such interface (this machine has: {})",
                                 toString(endpoint), shownValue(name), knownInterfaces()));
  }
  result.index = static_cast<int>(index);
  struct ifaddrs* list = nullptr;
  if (::getifaddrs(&list) == 0) {
    for (struct ifaddrs* i = list; i != nullptr; i = i->ifa_next) {
      if (i->ifa_addr != nullptr && i->ifa_addr->sa_family == AF_INET && name == i->ifa_name) {
        sockaddr_in address{};
        std::memcpy(&address, i->ifa_addr, sizeof address);
        result.address = address.sin_addr;
        break;
      }
    }
    ::freeifaddrs(list);
  }
  return result;
}

/// The endpoint's address; "" is any. @throws InputError when it is not IPv4.
in_addr endpointAddress(const UdpEndpoint& endpoint) {
  in_addr address{};
  address.s_addr = htonl(INADDR_ANY);
  if (!endpoint.address.empty() && !parseIpv4(endpoint.address, address)) {
    throw InputError(fmt::format("udp endpoint: expected an IPv4 address such as 224.5.23.2, got \"{}\"",
                                 shownValue(endpoint.address)));
  }
  return address;
}

sockaddr_in socketAddress(const in_addr& address, std::uint16_t port) {
  sockaddr_in result{};
  result.sin_family = AF_INET;
  result.sin_addr = address;
  result.sin_port = htons(port);
  return result;
}

sockaddr_in destinationAddress(const UdpEndpoint& to) {
  if (to.port == 0) {
    throw InputError(fmt::format("{}: a destination needs a port from 1 to 65535", toString(to)));
  }
  return socketAddress(endpointAddress(to), to.port);
}

void setOption(int fd, int level, int name, int value, const std::string& what) {
  if (::setsockopt(fd, level, name, &value, sizeof value) != 0) {
    throw systemError(what);
  }
}

std::uint16_t boundPort(int fd, const std::string& what) {
  sockaddr_in address{};
  socklen_t size = sizeof address;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) != 0) {
    throw systemError(what + ": getsockname");
  }
  return ntohs(address.sin_port);
}

std::int64_t realtimeNs() {
  timespec now{};
  ::clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

/// One non-blocking recvmsg() into `datagram`. False when nothing is queued; throws on errors.
bool readOne(int fd, std::vector<char>& buffer, Datagram& datagram, std::string_view what,
             const UdpEndpoint& endpoint) {
  for (;;) {
    sockaddr_in from{};
    iovec iov{buffer.data(), buffer.size()};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec)) + 64];
    msghdr message{};
    message.msg_name = &from;
    message.msg_namelen = sizeof from;
    message.msg_iov = &iov;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(fd, &message, MSG_DONTWAIT);
    if (n >= 0) {
      datagram.payload.assign(buffer.data(), static_cast<std::size_t>(n));
      datagram.sender_address = formatIpv4(from.sin_addr);
      datagram.sender_port = ntohs(from.sin_port);
      datagram.receive_time_ns = 0;
      for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS &&
            c->cmsg_len >= CMSG_LEN(sizeof(timespec))) {
          timespec stamp{};
          std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
          datagram.receive_time_ns = static_cast<std::int64_t>(stamp.tv_sec) * 1'000'000'000 + stamp.tv_nsec;
        }
      }
      if (datagram.receive_time_ns == 0) {
        datagram.receive_time_ns = realtimeNs();
      }
      return true;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) {
      return false;
    }
    if (errno == ECONNREFUSED) {
      continue;  // an ICMP port-unreachable for an earlier send: not this socket's data
    }
    throw systemError(fmt::format("{} {}: recvmsg", what, toString(endpoint)));
  }
}

/// The poll() timeout [ms] left until `deadline`; -1 without one.
int pollTimeout(std::optional<std::chrono::steady_clock::time_point> deadline) {
  if (!deadline) {
    return -1;
  }
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(*deadline - std::chrono::steady_clock::now());
  return static_cast<int>(std::clamp<std::chrono::milliseconds::rep>(left.count(), 0, INT_MAX));
}

enum class Wait { kReadable, kTimeout, kSignal, kWoken };

/// Waits until `fd` (or `wake_fd`, when ≥ 0) is readable or the deadline passes.
Wait waitReadable(int fd, int wake_fd, std::optional<std::chrono::steady_clock::time_point> deadline,
                  std::string_view what, const UdpEndpoint& endpoint) {
  pollfd fds[2] = {{fd, POLLIN, 0}, {wake_fd, POLLIN, 0}};
  const int ready = ::poll(fds, wake_fd >= 0 ? 2 : 1, pollTimeout(deadline));
  if (ready < 0) {
    if (errno == EINTR) {
      return Wait::kSignal;
    }
    throw systemError(fmt::format("{} {}: poll", what, toString(endpoint)));
  }
  if (ready == 0) {
    return Wait::kTimeout;
  }
  if (wake_fd >= 0 && (fds[1].revents & POLLIN) != 0) {
    std::uint64_t count = 0;
    [[maybe_unused]] const ssize_t n = ::read(wake_fd, &count, sizeof count);
    return Wait::kWoken;
  }
  return Wait::kReadable;
}

std::optional<std::chrono::steady_clock::time_point> deadlineAfter(std::chrono::milliseconds timeout) {
  if (timeout.count() < 0) {
    return std::nullopt;
  }
  return std::chrono::steady_clock::now() + timeout;
}

/// receive() of UdpReceiver (wake_fd ≥ 0, with its flag) and of UdpSender (wake_fd -1).
bool receiveOne(int fd, int wake_fd, std::atomic<bool>* interrupted, std::vector<char>& buffer,
                Datagram& datagram, std::chrono::milliseconds timeout, std::string_view what,
                const UdpEndpoint& endpoint) {
  const auto deadline = deadlineAfter(timeout);
  for (;;) {
    if (interrupted != nullptr && interrupted->exchange(false)) {
      return false;
    }
    if (readOne(fd, buffer, datagram, what, endpoint)) {
      return true;
    }
    switch (waitReadable(fd, wake_fd, deadline, what, endpoint)) {
      case Wait::kReadable:
        break;
      case Wait::kTimeout:
        // A datagram may have come with the deadline: take it rather than report a timeout.
        return readOne(fd, buffer, datagram, what, endpoint);
      case Wait::kSignal:
        return false;
      case Wait::kWoken:
        // The flag is consumed at the top of the loop. A wake-up left over from an interrupt()
        // already answered there (flag seen before the poll) finds it false and waits on.
        break;
    }
  }
}

void sendDatagram(int fd, const sockaddr_in& to, std::string_view bytes, const UdpEndpoint& to_endpoint) {
  for (;;) {
    const ssize_t n = ::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to),
                               sizeof to);
    if (n >= 0) {
      return;
    }
    if (errno == EINTR) {
      continue;
    }
    throw systemError(fmt::format("udp send of {} bytes to {}", bytes.size(), toString(to_endpoint)));
  }
}

void setInterfaceOption(int fd, int option, const in_addr& group, const Interface& interface,
                        const std::string& what) {
  ip_mreqn request{};
  request.imr_multiaddr = group;
  request.imr_address = interface.address;
  request.imr_ifindex = interface.index;
  if (::setsockopt(fd, IPPROTO_IP, option, &request, sizeof request) != 0) {
    throw systemError(what);
  }
}

}  // namespace

std::string toString(const UdpEndpoint& endpoint) {
  std::string text = fmt::format("{}:{}", endpoint.address.empty() ? "0.0.0.0" : endpoint.address, endpoint.port);
  if (!endpoint.interface_address.empty()) {
    text += "@" + endpoint.interface_address;
  }
  return text;
}

bool isMulticast(std::string_view address) {
  in_addr parsed{};
  return parseIpv4(address, parsed) && IN_MULTICAST(ntohl(parsed.s_addr));
}

UdpEndpoint parseEndpoint(std::string_view text, const UdpEndpoint& defaults, std::string_view label) {
  const auto fail = [&](std::string_view rule) {
    return InputError(fmt::format("{}: {}, got \"{}\"", label, rule, shownValue(text)));
  };
  if (text.empty()) {
    throw fail("expected ADDRESS:PORT such as 224.5.23.2:10006");
  }
  UdpEndpoint result = defaults;
  std::string_view rest = text;
  if (const auto at = rest.find('@'); at != std::string_view::npos) {
    const std::string_view interface = rest.substr(at + 1);
    in_addr unused{};
    if (!parseIpv4(interface, unused) && !isInterfaceName(interface)) {
      throw fail("expected an interface (an IPv4 address or a name such as eth0) after '@'");
    }
    result.interface_address = std::string(interface);
    rest = rest.substr(0, at);
  }
  std::string_view address = rest;
  std::optional<std::string_view> port;
  if (const auto colon = rest.rfind(':'); colon != std::string_view::npos) {
    address = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  } else if (!rest.empty() && std::all_of(rest.begin(), rest.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    address = {};
    port = rest;
  }
  if (!address.empty()) {
    in_addr parsed{};
    if (address == "localhost") {
      result.address = "127.0.0.1";
    } else if (parseIpv4(address, parsed)) {
      result.address = formatIpv4(parsed);
    } else {
      throw fail("expected an IPv4 address such as 224.5.23.2 before the port (host names are not resolved)");
    }
  }
  if (port) {
    unsigned value = 0;
    const char* end = port->data() + port->size();
    const auto [ptr, ec] = std::from_chars(port->data(), end, value);
    if (port->empty() || ec != std::errc() || ptr != end || value < 1 || value > 65535) {
      throw fail("expected a port from 1 to 65535 after ':'");
    }
    result.port = static_cast<std::uint16_t>(value);
  }
  if (result.port == 0) {
    throw fail("expected ADDRESS:PORT such as 224.5.23.2:10006 (no port given)");
  }
  return result;
}

// --- UdpReceiver -------------------------------------------------------------------------------

UdpReceiver::UdpReceiver(const UdpEndpoint& endpoint, const UdpReceiverOptions& options)
    : endpoint_(endpoint), requested_buffer_bytes_(std::max(options.receive_buffer_bytes, 0)) {
  const in_addr address = endpointAddress(endpoint);
  multicast_ = IN_MULTICAST(ntohl(address.s_addr));
  const Interface interface = multicast_ ? resolveInterface(endpoint) : Interface{};
  const std::string what = "udp receiver " + toString(endpoint);

  FdGuard fd(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (fd.get() < 0) {
    throw systemError(what + ": socket");
  }
  if (multicast_ || options.reuse_unicast_port) {
    setOption(fd.get(), SOL_SOCKET, SO_REUSEADDR, 1, what + ": SO_REUSEADDR");
    setOption(fd.get(), SOL_SOCKET, SO_REUSEPORT, 1, what + ": SO_REUSEPORT");
  }
  if (requested_buffer_bytes_ > 0) {
    const int size = requested_buffer_bytes_;
    const bool forced =
        options.force_receive_buffer && ::setsockopt(fd.get(), SOL_SOCKET, SO_RCVBUFFORCE, &size, sizeof size) == 0;
    if (!forced) {
      // Capped at rmem_max without the privilege: what was granted is read back below.
      setOption(fd.get(), SOL_SOCKET, SO_RCVBUF, size, what + ": SO_RCVBUF");
    }
  }
  socklen_t length = sizeof receive_buffer_bytes_;
  if (::getsockopt(fd.get(), SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes_, &length) != 0) {
    throw systemError(what + ": getsockopt SO_RCVBUF");
  }
  // The kernel's arrival time with each datagram; readOne() falls back to the clock without it.
  const int on = 1;
  ::setsockopt(fd.get(), SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);

  // A multicast socket binds the group: it then gets that group's datagrams only, not those of
  // another group on the same port that some other socket of this host joined.
  const sockaddr_in local = socketAddress(address, endpoint.port);
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    throw systemError(what + ": bind");
  }
  port_ = boundPort(fd.get(), what);
  if (multicast_) {
    ip_mreqn request{};
    request.imr_multiaddr = address;
    request.imr_address = interface.address;
    request.imr_ifindex = interface.index;
    if (::setsockopt(fd.get(), IPPROTO_IP, IP_ADD_MEMBERSHIP, &request, sizeof request) != 0) {
      throw systemError(what + ": join group (IP_ADD_MEMBERSHIP)" +
                        (interface.given ? std::string() : " on the interface of the route to the group; "
                                                           "no route? give an interface, e.g. @eth0"));
    }
  }
  FdGuard wake(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK));
  if (wake.get() < 0) {
    throw systemError(what + ": eventfd");
  }
  buffer_.resize(65536);
  fd_ = fd.release();
  wake_fd_ = wake.release();
}

UdpReceiver::~UdpReceiver() { close(); }

UdpReceiver::UdpReceiver(UdpReceiver&& other) noexcept
    : endpoint_(std::move(other.endpoint_)),
      requested_buffer_bytes_(other.requested_buffer_bytes_),
      fd_(std::exchange(other.fd_, -1)),
      wake_fd_(std::exchange(other.wake_fd_, -1)),
      interrupted_(other.interrupted_.exchange(false)),
      multicast_(other.multicast_),
      port_(other.port_),
      receive_buffer_bytes_(other.receive_buffer_bytes_),
      buffer_(std::move(other.buffer_)) {}

UdpReceiver& UdpReceiver::operator=(UdpReceiver&& other) noexcept {
  if (this != &other) {
    close();
    endpoint_ = std::move(other.endpoint_);
    requested_buffer_bytes_ = other.requested_buffer_bytes_;
    fd_ = std::exchange(other.fd_, -1);
    wake_fd_ = std::exchange(other.wake_fd_, -1);
    interrupted_.store(other.interrupted_.exchange(false));
    multicast_ = other.multicast_;
    port_ = other.port_;
    receive_buffer_bytes_ = other.receive_buffer_bytes_;
    buffer_ = std::move(other.buffer_);
  }
  return *this;
}

void UdpReceiver::close() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);  // leaving the group too
    fd_ = -1;
  }
  if (wake_fd_ >= 0) {
    ::close(wake_fd_);
    wake_fd_ = -1;
  }
}

std::optional<Datagram> UdpReceiver::receive(std::chrono::milliseconds timeout) {
  Datagram datagram;
  if (!receive(datagram, timeout)) {
    return std::nullopt;
  }
  return datagram;
}

bool UdpReceiver::receive(Datagram& datagram, std::chrono::milliseconds timeout) {
  SSL_DEMAND(fd_ >= 0);  // not a moved-from receiver
  return receiveOne(fd_, wake_fd_, &interrupted_, buffer_, datagram, timeout, "udp receiver", endpoint_);
}

void UdpReceiver::interrupt() noexcept {
  interrupted_.store(true);
  if (wake_fd_ >= 0) {
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);
  }
}

void UdpReceiver::sendTo(const UdpEndpoint& to, std::string_view bytes) {
  SSL_DEMAND(fd_ >= 0);
  sendDatagram(fd_, destinationAddress(to), bytes, to);
}

bool UdpReceiver::receiveBufferCapped() const {
  // Linux reports twice what was set (its bookkeeping counted in).
  return static_cast<long long>(receive_buffer_bytes_) < 2LL * requested_buffer_bytes_;
}

// --- UdpSender ---------------------------------------------------------------------------------

UdpSender::UdpSender(const UdpEndpoint& destination, const UdpSenderOptions& options)
    : destination_(destination) {
  const sockaddr_in to = destinationAddress(destination);
  const bool multicast = IN_MULTICAST(ntohl(to.sin_addr.s_addr));
  const Interface interface = resolveInterface(destination);
  if (options.multicast_ttl < 0 || options.multicast_ttl > 255) {
    throw InputError(fmt::format("{}: multicast TTL: expected 0 to 255, got {}", toString(destination),
                                 options.multicast_ttl));
  }
  const std::string what = "udp sender to " + toString(destination);

  FdGuard fd(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (fd.get() < 0) {
    throw systemError(what + ": socket");
  }
  in_addr local_address{};
  local_address.s_addr = htonl(INADDR_ANY);
  if (multicast) {
    if (interface.given) {
      setInterfaceOption(fd.get(), IP_MULTICAST_IF, in_addr{}, interface, what + ": IP_MULTICAST_IF");
    }
    setOption(fd.get(), IPPROTO_IP, IP_MULTICAST_TTL, options.multicast_ttl, what + ": IP_MULTICAST_TTL");
    setOption(fd.get(), IPPROTO_IP, IP_MULTICAST_LOOP, options.multicast_loop ? 1 : 0,
              what + ": IP_MULTICAST_LOOP");
  } else if (interface.given) {
    if (interface.address.s_addr == htonl(INADDR_ANY)) {
      throw InputError(fmt::format("{}: interface \"{}\" has no IPv4 address to send from", toString(destination),
                                   destination.interface_address));
    }
    local_address = interface.address;
  }
  const int on = 1;
  ::setsockopt(fd.get(), SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
  // Bound now (the ephemeral port too, rather than at the first send) so that localPort() knows it.
  const sockaddr_in local = socketAddress(local_address, options.local_port);
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    throw systemError(what + fmt::format(": bind {}:{}", formatIpv4(local_address), options.local_port));
  }
  local_port_ = boundPort(fd.get(), what);
  buffer_.resize(65536);
  fd_ = fd.release();
}

UdpSender::~UdpSender() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

UdpSender::UdpSender(UdpSender&& other) noexcept
    : destination_(std::move(other.destination_)),
      fd_(std::exchange(other.fd_, -1)),
      local_port_(other.local_port_),
      buffer_(std::move(other.buffer_)) {}

UdpSender& UdpSender::operator=(UdpSender&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) {
      ::close(fd_);
    }
    destination_ = std::move(other.destination_);
    fd_ = std::exchange(other.fd_, -1);
    local_port_ = other.local_port_;
    buffer_ = std::move(other.buffer_);
  }
  return *this;
}

void UdpSender::send(std::string_view bytes) { sendTo(destination_, bytes); }

void UdpSender::sendTo(const UdpEndpoint& to, std::string_view bytes) {
  SSL_DEMAND(fd_ >= 0);  // not a moved-from sender
  sendDatagram(fd_, destinationAddress(to), bytes, to);
}

std::optional<Datagram> UdpSender::receiveReply(std::chrono::milliseconds timeout) {
  SSL_DEMAND(fd_ >= 0);
  Datagram datagram;
  if (!receiveOne(fd_, -1, nullptr, buffer_, datagram, timeout, "udp sender to", destination_)) {
    return std::nullopt;
  }
  return datagram;
}

void waitReadable(std::span<UdpReceiver> receivers, std::chrono::nanoseconds timeout, std::vector<bool>& ready) {
  ready.assign(receivers.size(), false);
  std::vector<pollfd> fds(receivers.size());
  for (std::size_t i = 0; i < receivers.size(); ++i) fds[i] = pollfd{receivers[i].fd(), POLLIN, 0};
  timespec wait{};
  const timespec* wait_for = nullptr;
  if (timeout.count() >= 0) {
    wait.tv_sec = static_cast<time_t>(timeout.count() / 1'000'000'000);
    wait.tv_nsec = static_cast<long>(timeout.count() % 1'000'000'000);
    wait_for = &wait;
  }
  const int n = ::ppoll(fds.data(), fds.size(), wait_for, nullptr);
  if (n < 0) {
    if (errno == EINTR) return;  // a signal: the caller's loop decides
    throw systemError("udp receivers: ppoll");
  }
  for (std::size_t i = 0; i < receivers.size(); ++i) ready[i] = (fds[i].revents & POLLIN) != 0;
}

}  // namespace ssl
