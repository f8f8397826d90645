// UDP for the league's network traffic: multicast receivers and senders for vision, referee and
// tracker; unicast for simulator commands and replies. POSIX sockets (IPv4, Linux), no library.
//
// Endpoints are value types (UdpEndpoint): an IPv4 address, a port and optionally the interface to
// use, written `ADDRESS:PORT[@INTERFACE]` on the command line (parseEndpoint). The league's
// defaults are named below (kVisionEndpoint...).
//
// Receiving (UdpReceiver): a multicast address is joined on the given interface (or the one the
// routing table picks for the group) and bound with SO_REUSEADDR + SO_REUSEPORT, so that several
// tools on one machine each get every packet, as teams run vision clients side by side. A
// multicast receiver binds the group address itself, so it sees only that group's datagrams on the
// port. A unicast receiver binds ADDRESS:PORT ("" or 0.0.0.0: every local address; port 0: an
// ephemeral port, see port()) without the reuse options: on Linux a second socket on a unicast
// port would silently split the traffic, so a second tool there fails with "Address in use"
// instead. The receive buffer is asked for at 8 MiB by default so that bursts (grSim sends about
// 235 packets/s, a vision frame is one datagram per camera) wait in the kernel while the reader is
// busy; receiveBufferBytes() says what the kernel granted.
//
// Stopping a receive loop: receive() returns std::nullopt on timeout, when a signal interrupts it
// (EINTR: a SIGINT handler that sets a flag ends `ssltool log record` promptly, whatever
// SA_RESTART says, as Linux never restarts poll) and after interrupt() (from another thread or a
// signal handler; one wake-up per call). The caller tells these apart by its own flag. A signal
// that lands between two system calls rather than during the wait is only noticed at the timeout,
// so a loop should wait in slices (100 ms, say) and check its flag between them (receiveLoop).
// In a process with several threads a signal reaches one of them only: use interrupt() there.
//
// Errors: malformed endpoints and unknown interfaces are ssl::InputError (the user's fault); a
// socket call that fails while opening, sending or receiving is std::system_error (a
// std::runtime_error) naming the endpoint and the call.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ssl {

/// Where to receive from or send to.
struct UdpEndpoint {
  /// IPv4 address in dotted-quad form. Receiver: the multicast group to join, a local unicast
  /// address to bind, or "" / "0.0.0.0" for every local address. Sender: the destination.
  std::string address;
  std::uint16_t port = 0;
  /// The interface: "" for any (the kernel's choice by route), an IPv4 address of the interface
  /// ("127.0.0.1", "192.168.1.5") or an interface name ("lo", "eth0"). Used to join a group and
  /// as IP_MULTICAST_IF for multicast; for unicast a sender binds the interface's address (the
  /// source address of what it sends) and a receiver ignores it.
  std::string interface_address;

  bool operator==(const UdpEndpoint&) const = default;
};

/// `224.5.23.2:10006`, with `@eth0` when an interface is given; "" prints as 0.0.0.0.
std::string toString(const UdpEndpoint& endpoint);

/// Whether `address` is an IPv4 multicast address (224.0.0.0/4). False for anything unparsable.
bool isMulticast(std::string_view address);

/// Parses `ADDRESS:PORT`, `ADDRESS:PORT@INTERFACE`, `ADDRESS` (port from `defaults`), `:PORT` or
/// `PORT` (address from `defaults`). ADDRESS is a dotted-quad IPv4 address or `localhost`
/// (127.0.0.1): host names are not resolved. PORT is 1 to 65535. INTERFACE is an IPv4 address or
/// an interface name (whether it exists is checked when a socket uses it). Without `@INTERFACE`
/// the interface of `defaults` is kept.
/// @throws InputError `<label>: <rule>, got "<text>"` for an empty text, a bad address, port or
///         interface, or a missing port without a default.
UdpEndpoint parseEndpoint(std::string_view text, const UdpEndpoint& defaults = {},
                          std::string_view label = "endpoint");

// The league's addresses and ports. Multicast groups are the SSL defaults of ssl-vision, the
// ssl-game-controller, tracker sources (TIGERs autoref, ER-Force) and grSim; simulator ports are
// unicast to the simulator's host (localhost here).
inline constexpr std::string_view kVisionGroup = "224.5.23.2";   ///< ssl-vision, tracker, grSim vision
inline constexpr std::string_view kRefereeGroup = "224.5.23.1";  ///< ssl-game-controller
inline constexpr std::uint16_t kVisionPort = 10006;              ///< SSL_WrapperPacket (vision 2014)
inline constexpr std::uint16_t kLegacyVisionPort = 10005;        ///< the pre-2014 vision wrapper
inline constexpr std::uint16_t kRefereePort = 10003;             ///< Referee
inline constexpr std::uint16_t kTrackerPort = 10010;             ///< TrackerWrapperPacket
inline constexpr std::uint16_t kGrSimVisionPort = 10020;         ///< grSim's vision (on kVisionGroup)
inline constexpr std::uint16_t kGrSimCommandPort = 20011;        ///< grSim_Packet commands, unicast
inline constexpr std::uint16_t kGrSimBlueStatusPort = 30011;     ///< grSim robot status, blue team
inline constexpr std::uint16_t kGrSimYellowStatusPort = 30012;   ///< grSim robot status, yellow team
inline constexpr std::uint16_t kSimControlPort = 10300;          ///< simulation protocol: SimulatorCommand
inline constexpr std::uint16_t kSimBluePort = 10301;             ///< simulation protocol: blue RobotControl
inline constexpr std::uint16_t kSimYellowPort = 10302;           ///< simulation protocol: yellow RobotControl

inline const UdpEndpoint kVisionEndpoint{std::string(kVisionGroup), kVisionPort, ""};
inline const UdpEndpoint kLegacyVisionEndpoint{std::string(kVisionGroup), kLegacyVisionPort, ""};
inline const UdpEndpoint kRefereeEndpoint{std::string(kRefereeGroup), kRefereePort, ""};
inline const UdpEndpoint kTrackerEndpoint{std::string(kVisionGroup), kTrackerPort, ""};
inline const UdpEndpoint kGrSimVisionEndpoint{std::string(kVisionGroup), kGrSimVisionPort, ""};
inline const UdpEndpoint kGrSimCommandEndpoint{"127.0.0.1", kGrSimCommandPort, ""};
inline const UdpEndpoint kSimControlEndpoint{"127.0.0.1", kSimControlPort, ""};
inline const UdpEndpoint kSimBlueEndpoint{"127.0.0.1", kSimBluePort, ""};
inline const UdpEndpoint kSimYellowEndpoint{"127.0.0.1", kSimYellowPort, ""};

/// One received datagram.
struct Datagram {
  std::string payload;                ///< the bytes, as sent (a serialized protobuf, usually)
  std::string sender_address;         ///< dotted-quad IPv4 address of the sender
  std::uint16_t sender_port = 0;
  std::int64_t receive_time_ns = 0;   ///< arrival [ns since the Unix epoch, CLOCK_REALTIME]: the
                                      ///< kernel's timestamp (SO_TIMESTAMPNS), so a datagram that
                                      ///< waited in the buffer keeps its arrival time; the clock
                                      ///< at read time when the kernel gives none

  /// The sender as an endpoint, to reply to.
  UdpEndpoint sender() const { return {sender_address, sender_port, ""}; }
};

/// The largest UDP payload over IPv4 [bytes].
inline constexpr std::size_t kMaxUdpPayload = 65507;

/// The receive buffer asked for by default [bytes].
inline constexpr int kDefaultReceiveBufferBytes = 8 * 1024 * 1024;

struct UdpReceiverOptions {
  /// SO_RCVBUF to ask for [bytes]; 0: the kernel's default. Linux caps it at net.core.rmem_max
  /// (208 kB unless raised) unless force_receive_buffer succeeds; a capped buffer is no error:
  /// receiveBufferBytes() and receiveBufferCapped() tell.
  int receive_buffer_bytes = kDefaultReceiveBufferBytes;
  /// Try SO_RCVBUFFORCE first (ignores rmem_max; needs CAP_NET_ADMIN, e.g. root), then SO_RCVBUF.
  bool force_receive_buffer = true;
  /// SO_REUSEADDR + SO_REUSEPORT on a unicast port too (always on for multicast).
  bool reuse_unicast_port = false;
};

/// A bound UDP socket that receives datagrams. Move-only; closes on destruction. receive() is for
/// one thread at a time; interrupt() may be called from any thread or a signal handler.
class UdpReceiver {
 public:
  /// Opens, binds and (for a multicast address) joins. @throws InputError for a malformed address
  /// or an unknown interface; std::system_error when a socket call fails (port in use by a tool
  /// without SO_REUSEADDR, no route for the group...).
  explicit UdpReceiver(const UdpEndpoint& endpoint, const UdpReceiverOptions& options = {});
  ~UdpReceiver();
  UdpReceiver(UdpReceiver&& other) noexcept;
  UdpReceiver& operator=(UdpReceiver&& other) noexcept;
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;

  /// The next datagram, waiting up to `timeout` (0: only what is queued; negative: no limit).
  /// std::nullopt on timeout, on a signal (EINTR) and after interrupt(). A queued datagram is read
  /// at once, without poll(), so a burst drains at one system call a datagram.
  /// @throws std::system_error when the socket fails.
  std::optional<Datagram> receive(std::chrono::milliseconds timeout);

  /// As receive(), into `datagram` (its payload's capacity is reused); false where receive() gives
  /// std::nullopt.
  bool receive(Datagram& datagram, std::chrono::milliseconds timeout);

  /// Makes the receive() in progress (or the next one) return std::nullopt now. Thread- and
  /// async-signal-safe.
  void interrupt() noexcept;

  /// Sends `bytes` from this socket (source port = port()) to `to`, e.g. a reply to a datagram's
  /// sender: `receiver.sendTo(datagram.sender(), reply)`. @throws std::system_error.
  void sendTo(const UdpEndpoint& to, std::string_view bytes);

  const UdpEndpoint& endpoint() const { return endpoint_; }
  bool multicast() const { return multicast_; }
  std::uint16_t port() const { return port_; }  ///< the bound port (the ephemeral one for port 0)
  /// SO_RCVBUF as getsockopt() reports it. Linux reports twice the size set (the kernel counts
  /// its bookkeeping in it), so a request of 8 MiB granted in full reads 16 MiB; capped at
  /// rmem_max it reads 2 × rmem_max.
  int receiveBufferBytes() const { return receive_buffer_bytes_; }
  /// Whether the kernel granted less than options.receive_buffer_bytes.
  bool receiveBufferCapped() const;
  int fd() const { return fd_; }  ///< for a caller that polls several sockets

 private:
  void close() noexcept;

  UdpEndpoint endpoint_;
  int requested_buffer_bytes_ = 0;
  int fd_ = -1;
  int wake_fd_ = -1;  // eventfd written by interrupt(), to end a poll() in progress
  std::atomic<bool> interrupted_{false};
  bool multicast_ = false;
  std::uint16_t port_ = 0;
  int receive_buffer_bytes_ = 0;
  std::vector<char> buffer_;
};

/// Calls `on_datagram` with each datagram `receiver` gets, until `stop` returns true (asked before
/// every wait and at least every `check_interval`) or receiver.interrupt(). Returns how many
/// datagrams it handed over. Exceptions of `on_datagram` and of the socket pass through.
template <typename Stop, typename OnDatagram>
std::uint64_t receiveLoop(UdpReceiver& receiver, Stop&& stop, OnDatagram&& on_datagram,
                          std::chrono::milliseconds check_interval = std::chrono::milliseconds(100)) {
  std::uint64_t count = 0;
  Datagram datagram;
  while (!stop()) {
    if (receiver.receive(datagram, check_interval)) {
      on_datagram(datagram);
      ++count;
    }
  }
  return count;
}

/// Waits up to `timeout` (0: only a look; negative: no limit) until one of `receivers` has a datagram
/// queued, and says which: ready[i] for receivers[i] (resized to match). All false on timeout and on
/// a signal (EINTR), so that a caller's loop checks its stop flag. Nanosecond timeouts (ppoll):
/// a real-time loop waits for its next event, not for the next millisecond.
/// @throws std::system_error when poll fails.
void waitReadable(std::span<UdpReceiver> receivers, std::chrono::nanoseconds timeout, std::vector<bool>& ready);

/// Multicast TTL by default: 1, the local network segment. League networks are one switched
/// segment (vision, game controller and team computers on one subnet) and TTL 1 keeps the field's
/// ~235 packets/s off any routed network beyond it; give more where a router sits in between.
inline constexpr int kDefaultMulticastTtl = 1;

struct UdpSenderOptions {
  int multicast_ttl = kDefaultMulticastTtl;  ///< IP_MULTICAST_TTL, 0 to 255
  /// IP_MULTICAST_LOOP: whether this machine's own receivers hear what it sends (on, so tools on
  /// the same host, e.g. a simulator and a team's client, see it).
  bool multicast_loop = true;
  std::uint16_t local_port = 0;              ///< the port to send from (0: ephemeral)
};

/// A UDP socket that sends to one destination (and may send elsewhere and read replies).
/// Unconnected: a destination with no listener raises no error. Move-only.
class UdpSender {
 public:
  /// For a multicast destination sets the interface (IP_MULTICAST_IF), TTL and loop; for unicast
  /// with an interface binds its address. @throws InputError for a malformed destination, an
  /// unknown interface or a TTL outside 0..255; std::system_error when a socket call fails.
  explicit UdpSender(const UdpEndpoint& destination, const UdpSenderOptions& options = {});
  ~UdpSender();
  UdpSender(UdpSender&& other) noexcept;
  UdpSender& operator=(UdpSender&& other) noexcept;
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;

  /// Sends one datagram to the destination. @throws std::system_error (EMSGSIZE beyond
  /// kMaxUdpPayload bytes).
  void send(std::string_view bytes);
  /// Sends one datagram to `to` (e.g. a Datagram's sender()) from this socket.
  void sendTo(const UdpEndpoint& to, std::string_view bytes);
  /// A reply that arrived at this socket's port (the simulation protocol answers RobotControl on
  /// the sender's address and port). As UdpReceiver::receive(), without interrupt().
  std::optional<Datagram> receiveReply(std::chrono::milliseconds timeout);

  const UdpEndpoint& destination() const { return destination_; }
  std::uint16_t localPort() const { return local_port_; }
  int fd() const { return fd_; }

 private:
  UdpEndpoint destination_;
  int fd_ = -1;
  std::uint16_t local_port_ = 0;
  std::vector<char> buffer_;
};

}  // namespace ssl
