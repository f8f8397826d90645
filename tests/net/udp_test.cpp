// UDP on loopback only: unicast on 127.0.0.1 and multicast on lo, with ephemeral ports (and
// random groups for multicast) so that parallel test runs do not hear each other.
#include "ssltool/net/udp.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <exception>
#include <cstdint>
#include <random>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <pthread.h>
#include <sys/socket.h>
#include <unistd.h>

#include "ssltool/core/error.hpp"

namespace ssl {
namespace {
using namespace std::chrono_literals;

constexpr int kPackets = 1000;

/// Packet `i`: its number in the first 4 bytes, then a pattern; 4 to 1400 bytes, varied.
std::string packet(int i) {
  const std::size_t size = 4 + static_cast<std::size_t>((i * 7919) % 1397);
  std::string bytes(size, '\0');
  for (std::size_t k = 0; k < 4; ++k) {
    bytes[k] = static_cast<char>((static_cast<unsigned>(i) >> (8 * k)) & 0xffu);
  }
  for (std::size_t k = 4; k < size; ++k) {
    bytes[k] = static_cast<char>((static_cast<std::size_t>(i) * 31 + k) & 0xffu);
  }
  return bytes;
}

/// packet(0..kPackets-1), made once: the reader compares without building them.
const std::vector<std::string>& packets() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v;
    for (int i = 0; i < kPackets; ++i) {
      v.push_back(packet(i));
    }
    return v;
  }();
  return all;
}

int packetNumber(const std::string& bytes) {
  if (bytes.size() < 4) {
    return -1;
  }
  unsigned n = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    n |= static_cast<unsigned>(static_cast<unsigned char>(bytes[k])) << (8 * k);
  }
  return static_cast<int>(n);
}

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// A group in 224.5.23.100-249, away from the league's .1 and .2, different for each run.
std::string randomGroup() {
  std::random_device device;
  return fmt::format("224.5.23.{}", 100 + device() % 150);
}

/// Receives until `count` datagrams came or one wait of 2 s passed without any; checks that they
/// are packets 0..count-1 in order, byte-exact, and counts how many did.
struct Exchange {
  int received = 0;
  int in_order_and_exact = 0;
  std::string sender_address;
  std::int64_t first_time_ns = 0;
  std::int64_t last_time_ns = 0;
};

Exchange receivePackets(UdpReceiver& receiver, int count) {
  Exchange result;
  Datagram datagram;
  while (result.received < count && receiver.receive(datagram, 2000ms)) {
    if (packetNumber(datagram.payload) == result.received && result.received < kPackets &&
        datagram.payload == packets()[static_cast<std::size_t>(result.received)]) {
      ++result.in_order_and_exact;
    }
    if (result.received == 0) {
      result.first_time_ns = datagram.receive_time_ns;
      result.sender_address = datagram.sender_address;
    }
    result.last_time_ns = datagram.receive_time_ns;
    ++result.received;
  }
  return result;
}

/// How many datagrams to send back to back before a 10 ms pause. All of them with the receive
/// buffer asked for (8 MiB; 1000 datagrams of up to 1400 bytes take about 2.5 MB of kernel
/// memory on loopback). Where the kernel capped it (net.core.rmem_max without CAP_NET_ADMIN; 208 kB
/// by default), a sender at full speed outruns any reader, so bursts a quarter of the buffer big,
/// still far more than the league's 235 packets/s.
int burstFor(const UdpReceiver& receiver) {
  const int bytes = receiver.receiveBufferBytes();
  if (bytes >= 4 * 1024 * 1024) {
    return kPackets;
  }
  const int burst = std::max(1, bytes / 4 / 2400);
  WARN("the kernel granted a receive buffer of " << bytes << " bytes only (raise net.core.rmem_max): "
                                                 << "sending in bursts of " << burst << " every 10 ms");
  return burst;
}

void sendPackets(UdpSender& sender, int count, int burst) {
  for (int i = 0; i < count; ++i) {
    if (i > 0 && i % burst == 0) {
      std::this_thread::sleep_for(10ms);
    }
    sender.send(packets()[static_cast<std::size_t>(i)]);  // back to back within a burst
  }
}

/// Runs `send` on a thread; join() rethrows what it threw (a throw must not end the test binary).
class SenderThread {
 public:
  template <typename F>
  explicit SenderThread(F send)
      : thread_([this, send] {
          try {
            send();
          } catch (...) {
            error_ = std::current_exception();
          }
        }) {}
  ~SenderThread() {
    if (thread_.joinable()) {
      thread_.join();
    }
  }
  SenderThread(const SenderThread&) = delete;
  SenderThread& operator=(const SenderThread&) = delete;
  void join() {
    thread_.join();
    if (error_) {
      std::rethrow_exception(error_);
    }
  }

 private:
  std::exception_ptr error_;
  std::thread thread_;
};

/// Opens a multicast receiver, or says why this machine cannot (then the caller skips).
std::optional<UdpReceiver> multicastReceiver(const UdpEndpoint& endpoint) {
  try {
    return UdpReceiver(endpoint);
  } catch (const std::system_error& e) {
    WARN("skipped: no multicast on loopback here: " << e.what());
    return std::nullopt;
  }
}

}  // namespace

TEST_CASE("parseEndpoint reads ADDRESS:PORT with an optional interface", "[io][udp]") {
  CHECK(parseEndpoint("224.5.23.2:10006") == UdpEndpoint{"224.5.23.2", 10006, ""});
  CHECK(parseEndpoint("127.0.0.1:20011@lo") == UdpEndpoint{"127.0.0.1", 20011, "lo"});
  CHECK(parseEndpoint("224.5.23.1:10003@192.168.1.5") == UdpEndpoint{"224.5.23.1", 10003, "192.168.1.5"});
  CHECK(parseEndpoint("localhost:10300") == UdpEndpoint{"127.0.0.1", 10300, ""});
  // Missing parts come from the defaults; an interface given replaces the default's.
  CHECK(parseEndpoint("224.5.23.3", kVisionEndpoint) == UdpEndpoint{"224.5.23.3", 10006, ""});
  CHECK(parseEndpoint(":10020", kVisionEndpoint) == UdpEndpoint{"224.5.23.2", 10020, ""});
  CHECK(parseEndpoint("10020", kVisionEndpoint) == UdpEndpoint{"224.5.23.2", 10020, ""});
  CHECK(parseEndpoint("10010") == UdpEndpoint{"", 10010, ""});
  CHECK(parseEndpoint("224.5.23.2@eth0", kVisionEndpoint) == UdpEndpoint{"224.5.23.2", 10006, "eth0"});
  CHECK(parseEndpoint("224.5.23.2", UdpEndpoint{"", 10006, "lo"}).interface_address == "lo");
  CHECK(parseEndpoint("65535").port == 65535);
  CHECK(toString(parseEndpoint("224.5.23.2:10006@eth0")) == "224.5.23.2:10006@eth0");
  CHECK(toString(UdpEndpoint{"", 10006, ""}) == "0.0.0.0:10006");
}

TEST_CASE("parseEndpoint rejects malformed endpoints naming the option", "[io][udp]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(parseEndpoint("", {}, "--vision"), Contains("--vision") && Contains("ADDRESS:PORT"));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23.2:", {}, "--vision"),
                    Contains("--vision") && Contains("port from 1 to 65535") && Contains("\"224.5.23.2:\""));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23.2:70000"), Contains("port from 1 to 65535"));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23.2:0"), Contains("port from 1 to 65535"));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23.2:-1"), Contains("port from 1 to 65535"));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23.2:10006x"), Contains("port from 1 to 65535"));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23.2: 10006"), Contains("port from 1 to 65535"));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23:10006"), Contains("IPv4 address"));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23.256:10006"), Contains("IPv4 address"));
  CHECK_THROWS_WITH(parseEndpoint("vision.local:10006"), Contains("host names are not resolved"));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23.2"), Contains("no port given"));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23.2:10006@"), Contains("interface"));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23.2:10006@a/b"), Contains("interface"));
  CHECK_THROWS_WITH(parseEndpoint("224.5.23.2:10006@averyveryverylongname"), Contains("interface"));
  CHECK_THROWS_AS(parseEndpoint("1.2.3.4:x"), InputError);
}

TEST_CASE("the league defaults name the SSL groups and ports", "[io][udp]") {
  CHECK(toString(kVisionEndpoint) == "224.5.23.2:10006");
  CHECK(toString(kRefereeEndpoint) == "224.5.23.1:10003");
  CHECK(toString(kTrackerEndpoint) == "224.5.23.2:10010");
  CHECK(toString(kLegacyVisionEndpoint) == "224.5.23.2:10005");
  CHECK(toString(kGrSimVisionEndpoint) == "224.5.23.2:10020");
  CHECK(toString(kGrSimCommandEndpoint) == "127.0.0.1:20011");
  CHECK(toString(kSimControlEndpoint) == "127.0.0.1:10300");
  CHECK(toString(kSimBlueEndpoint) == "127.0.0.1:10301");
  CHECK(toString(kSimYellowEndpoint) == "127.0.0.1:10302");
  CHECK(kGrSimBlueStatusPort == 30011);
  CHECK(kGrSimYellowStatusPort == 30012);
  CHECK(isMulticast(kVisionEndpoint.address));
  CHECK(isMulticast(kRefereeEndpoint.address));
  CHECK(isMulticast("239.255.255.255"));
  CHECK_FALSE(isMulticast("240.0.0.1"));
  CHECK_FALSE(isMulticast(kGrSimCommandEndpoint.address));
  CHECK_FALSE(isMulticast("not an address"));
}

TEST_CASE("a thousand unicast datagrams on loopback arrive all in order byte-exact", "[io][udp]") {
  UdpReceiver receiver(UdpEndpoint{"127.0.0.1", 0, ""});
  REQUIRE(receiver.port() != 0);
  CHECK_FALSE(receiver.multicast());
  const std::int64_t start_ns = nowNs();
  SenderThread sender_thread([port = receiver.port(), burst = burstFor(receiver)] {
    UdpSender sender(UdpEndpoint{"127.0.0.1", port, ""});
    sendPackets(sender, kPackets, burst);  // as fast as it can
  });
  const Exchange exchange = receivePackets(receiver, kPackets);
  sender_thread.join();
  const std::int64_t end_ns = nowNs();
  CHECK(exchange.received == kPackets);
  CHECK(exchange.in_order_and_exact == kPackets);
  CHECK(exchange.sender_address == "127.0.0.1");
  // Arrival times are wall-clock nanoseconds of this run.
  CHECK(exchange.first_time_ns >= start_ns - 1'000'000'000);
  CHECK(exchange.last_time_ns <= end_ns + 1'000'000'000);
  CHECK(exchange.first_time_ns <= exchange.last_time_ns);
}

TEST_CASE("with the kernel's default receive buffer bursts of datagrams arrive all", "[io][udp]") {
  UdpReceiverOptions kernel_default;
  kernel_default.receive_buffer_bytes = 0;
  UdpReceiver receiver(UdpEndpoint{"127.0.0.1", 0, ""}, kernel_default);
  const int burst = std::max(1, receiver.receiveBufferBytes() / 4 / 2400);
  SenderThread sender_thread([port = receiver.port(), burst] {
    UdpSender sender(UdpEndpoint{"127.0.0.1", port, ""});
    sendPackets(sender, kPackets, burst);
  });
  const Exchange exchange = receivePackets(receiver, kPackets);
  sender_thread.join();
  INFO("bursts of " << burst);
  CHECK(exchange.received == kPackets);
  CHECK(exchange.in_order_and_exact == kPackets);
}

TEST_CASE("a burst of a thousand datagrams waits in the receive buffer of a busy reader", "[io][udp]") {
  UdpReceiver receiver(UdpEndpoint{"127.0.0.1", 0, ""});
  // 1000 datagrams of up to 1400 bytes take about 2.5 MB of kernel memory on loopback.
  if (receiver.receiveBufferBytes() < 4 * 1024 * 1024) {
    WARN("skipped: the kernel granted a receive buffer of " << receiver.receiveBufferBytes()
                                                           << " bytes only (raise net.core.rmem_max)");
    return;
  }
  UdpSender sender(UdpEndpoint{"127.0.0.1", receiver.port(), ""});
  for (int i = 0; i < kPackets; ++i) {
    sender.send(packet(i));  // nobody reads meanwhile
  }
  const Exchange exchange = receivePackets(receiver, kPackets);
  CHECK(exchange.received == kPackets);
  CHECK(exchange.in_order_and_exact == kPackets);
  CHECK_FALSE(receiver.receive(0ms).has_value());  // and nothing more
}

TEST_CASE("a thousand multicast datagrams on lo arrive all in order byte-exact", "[io][udp]") {
  const std::string group = randomGroup();
  std::optional<UdpReceiver> receiver = multicastReceiver(UdpEndpoint{group, 0, "lo"});
  if (!receiver) {
    return;
  }
  CHECK(receiver->multicast());
  REQUIRE(receiver->port() != 0);
  SenderThread sender_thread([&group, port = receiver->port(), burst = burstFor(*receiver)] {
    UdpSender sender(UdpEndpoint{group, port, "127.0.0.1"});
    sendPackets(sender, kPackets, burst);
  });
  const Exchange exchange = receivePackets(*receiver, kPackets);
  sender_thread.join();
  CHECK(exchange.received == kPackets);
  CHECK(exchange.in_order_and_exact == kPackets);
  CHECK(exchange.sender_address == "127.0.0.1");
  CHECK_FALSE(receiver->receive(100ms).has_value());  // each datagram once, not twice
}

TEST_CASE("two receivers on one multicast group and port both get every datagram", "[io][udp]") {
  const std::string group = randomGroup();
  std::optional<UdpReceiver> first = multicastReceiver(UdpEndpoint{group, 0, "127.0.0.1"});
  if (!first) {
    return;
  }
  // The second tool on the same port: SO_REUSEADDR/SO_REUSEPORT let it bind.
  UdpReceiver second(UdpEndpoint{group, first->port(), "lo"});
  REQUIRE(second.port() == first->port());
  UdpSender sender(UdpEndpoint{group, first->port(), "lo"});
  constexpr int kCount = 200;
  for (int i = 0; i < kCount; ++i) {
    sender.send(packet(i));
  }
  const Exchange a = receivePackets(*first, kCount);
  const Exchange b = receivePackets(second, kCount);
  CHECK(a.in_order_and_exact == kCount);
  CHECK(b.in_order_and_exact == kCount);
}

TEST_CASE("a multicast receiver does not hear another group on the same port", "[io][udp]") {
  const std::string group = randomGroup();
  const std::string other_group = group == "224.5.23.100" ? "224.5.23.101" : "224.5.23.100";
  std::optional<UdpReceiver> receiver = multicastReceiver(UdpEndpoint{group, 0, "lo"});
  if (!receiver) {
    return;
  }
  UdpReceiver other(UdpEndpoint{other_group, receiver->port(), "lo"});
  UdpSender(UdpEndpoint{other_group, receiver->port(), "lo"}).send("other");
  UdpSender(UdpEndpoint{group, receiver->port(), "lo"}).send("mine");
  const std::optional<Datagram> datagram = receiver->receive(2000ms);
  REQUIRE(datagram.has_value());
  CHECK(datagram->payload == "mine");
  CHECK_FALSE(receiver->receive(100ms).has_value());
  const std::optional<Datagram> others = other.receive(2000ms);
  REQUIRE(others.has_value());
  CHECK(others->payload == "other");
}

TEST_CASE("a unicast port is not shared: a second receiver fails to bind", "[io][udp]") {
  UdpReceiver first(UdpEndpoint{"127.0.0.1", 0, ""});
  CHECK_THROWS_AS(UdpReceiver(UdpEndpoint{"127.0.0.1", first.port(), ""}), std::system_error);
  CHECK_THROWS_WITH(UdpReceiver(UdpEndpoint{"127.0.0.1", first.port(), ""}), Catch::Matchers::Contains("bind"));
  // Unless asked for.
  UdpReceiverOptions shared;
  shared.reuse_unicast_port = true;
  UdpReceiver a(UdpEndpoint{"127.0.0.1", 0, ""}, shared);
  CHECK_NOTHROW(UdpReceiver(UdpEndpoint{"127.0.0.1", a.port(), ""}, shared));
}

TEST_CASE("bad endpoints and interfaces are input errors when opening", "[io][udp]") {
  CHECK_THROWS_AS(UdpReceiver(UdpEndpoint{"224.5.23.2", 0, "nosuchif0"}), InputError);
  CHECK_THROWS_WITH(UdpReceiver(UdpEndpoint{"224.5.23.2", 0, "nosuchif0"}),
                    Catch::Matchers::Contains("no such interface") && Catch::Matchers::Contains("lo"));
  CHECK_THROWS_AS(UdpReceiver(UdpEndpoint{"localhost", 0, ""}), InputError);  // not parsed: not IPv4
  CHECK_THROWS_AS(UdpSender(UdpEndpoint{"127.0.0.1", 0, ""}), InputError);   // no port to send to
  CHECK_THROWS_AS(UdpSender(UdpEndpoint{"224.5.23.2", 10006, "nosuchif0"}), InputError);
  UdpSenderOptions ttl;
  ttl.multicast_ttl = 256;
  CHECK_THROWS_AS(UdpSender(UdpEndpoint{"224.5.23.2", 10006, ""}, ttl), InputError);
}

TEST_CASE("receive returns nullopt after its timeout", "[io][udp]") {
  UdpReceiver receiver(UdpEndpoint{"127.0.0.1", 0, ""});
  auto start = std::chrono::steady_clock::now();
  CHECK_FALSE(receiver.receive(0ms).has_value());
  CHECK(std::chrono::steady_clock::now() - start < 500ms);
  start = std::chrono::steady_clock::now();
  CHECK_FALSE(receiver.receive(80ms).has_value());
  const auto waited = std::chrono::steady_clock::now() - start;
  CHECK(waited >= 75ms);
  CHECK(waited < 2000ms);
  // What is queued is returned even with a zero timeout.
  UdpSender(UdpEndpoint{"127.0.0.1", receiver.port(), ""}).send("queued");
  std::this_thread::sleep_for(20ms);
  const std::optional<Datagram> datagram = receiver.receive(0ms);
  REQUIRE(datagram.has_value());
  CHECK(datagram->payload == "queued");
}

TEST_CASE("the receive buffer is at least the kernel default and reported as granted", "[io][udp]") {
  const int plain = ::socket(AF_INET, SOCK_DGRAM, 0);
  REQUIRE(plain >= 0);
  int default_size = 0;
  socklen_t length = sizeof default_size;
  REQUIRE(::getsockopt(plain, SOL_SOCKET, SO_RCVBUF, &default_size, &length) == 0);
  ::close(plain);

  const UdpReceiver forced(UdpEndpoint{"127.0.0.1", 0, ""});
  CHECK(forced.receiveBufferBytes() >= default_size);
  if (!forced.receiveBufferCapped()) {
    CHECK(forced.receiveBufferBytes() >= 2 * kDefaultReceiveBufferBytes);  // Linux counts double
  }
  UdpReceiverOptions unforced;
  unforced.force_receive_buffer = false;  // capped at rmem_max: no error, just reported
  const UdpReceiver capped(UdpEndpoint{"127.0.0.1", 0, ""}, unforced);
  CHECK(capped.receiveBufferBytes() >= default_size);
  INFO("granted without force: " << capped.receiveBufferBytes() << " bytes");
  UdpReceiverOptions small;
  small.receive_buffer_bytes = 64 * 1024;
  small.force_receive_buffer = false;
  const UdpReceiver little(UdpEndpoint{"127.0.0.1", 0, ""}, small);
  CHECK(little.receiveBufferBytes() == 2 * 64 * 1024);
  CHECK_FALSE(little.receiveBufferCapped());
}

TEST_CASE("interrupt wakes a receive in progress and only once", "[io][udp]") {
  UdpReceiver receiver(UdpEndpoint{"127.0.0.1", 0, ""});
  std::atomic<bool> returned{false};
  std::chrono::steady_clock::duration waited{};
  std::thread reader([&] {
    const auto start = std::chrono::steady_clock::now();
    const bool got = receiver.receive(10s).has_value();
    waited = std::chrono::steady_clock::now() - start;
    returned = !got;
  });
  std::this_thread::sleep_for(100ms);
  receiver.interrupt();
  reader.join();
  CHECK(returned.load());
  CHECK(waited < 5s);
  // The wake-up was used up: the next receive gets data again.
  UdpSender(UdpEndpoint{"127.0.0.1", receiver.port(), ""}).send("after");
  const std::optional<Datagram> datagram = receiver.receive(2000ms);
  REQUIRE(datagram.has_value());
  CHECK(datagram->payload == "after");
  // An interrupt() with no receive in progress ends the next one at once.
  receiver.interrupt();
  const auto start = std::chrono::steady_clock::now();
  CHECK_FALSE(receiver.receive(10s).has_value());
  CHECK(std::chrono::steady_clock::now() - start < 5s);
}

namespace {
std::atomic<int> g_signals{0};
extern "C" void countSignal(int) { g_signals.fetch_add(1); }
}  // namespace

TEST_CASE("a signal ends a blocked receive with SA_RESTART or without", "[io][udp]") {
  for (const int flags : {0, SA_RESTART}) {
    struct sigaction action {};
    action.sa_handler = countSignal;
    action.sa_flags = flags;
    sigemptyset(&action.sa_mask);
    struct sigaction previous {};
    REQUIRE(::sigaction(SIGUSR1, &action, &previous) == 0);
    UdpReceiver receiver(UdpEndpoint{"127.0.0.1", 0, ""});
    const int before = g_signals.load();
    std::atomic<bool> done{false};
    bool got = true;
    std::thread reader([&] {
      got = receiver.receive(10s).has_value();
      done = true;
    });
    const auto start = std::chrono::steady_clock::now();
    // Signal until the reader notices (a signal landing just before its poll() is only seen at
    // the timeout: the documented race that callers close with their own flag and short waits).
    while (!done.load() && std::chrono::steady_clock::now() - start < 8s) {
      std::this_thread::sleep_for(50ms);
      ::pthread_kill(reader.native_handle(), SIGUSR1);
    }
    reader.join();
    ::sigaction(SIGUSR1, &previous, nullptr);
    INFO("sa_flags " << flags);
    CHECK_FALSE(got);
    CHECK(g_signals.load() > before);
    CHECK(std::chrono::steady_clock::now() - start < 5s);
  }
}

TEST_CASE("replies go back to the sender's port", "[io][udp]") {
  UdpReceiver simulator(UdpEndpoint{"127.0.0.1", 0, ""});
  UdpSender client(UdpEndpoint{"127.0.0.1", simulator.port(), ""});
  REQUIRE(client.localPort() != 0);
  client.send("command");
  const std::optional<Datagram> command = simulator.receive(2000ms);
  REQUIRE(command.has_value());
  CHECK(command->payload == "command");
  CHECK(command->sender_port == client.localPort());
  simulator.sendTo(command->sender(), "response");
  const std::optional<Datagram> reply = client.receiveReply(2000ms);
  REQUIRE(reply.has_value());
  CHECK(reply->payload == "response");
  CHECK(reply->sender_port == simulator.port());
  CHECK_FALSE(client.receiveReply(50ms).has_value());
}

TEST_CASE("receiveLoop hands over every datagram until stopped", "[io][udp]") {
  UdpReceiver receiver(UdpEndpoint{"127.0.0.1", 0, ""});
  UdpSender sender(UdpEndpoint{"127.0.0.1", receiver.port(), ""});
  for (int i = 0; i < 50; ++i) {
    sender.send(packet(i));
  }
  int next = 0;
  int exact = 0;
  const std::uint64_t count = receiveLoop(
      receiver, [&] { return next == 50; },
      [&](const Datagram& datagram) {
        exact += datagram.payload == packet(next) ? 1 : 0;
        ++next;
      },
      20ms);
  CHECK(count == 50);
  CHECK(exact == 50);
  // A stop flag owned by the caller ends an idle loop within the check interval.
  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(100ms);
    stop = true;
  });
  const auto start = std::chrono::steady_clock::now();
  CHECK(receiveLoop(receiver, [&] { return stop.load(); }, [](const Datagram&) {}, 20ms) == 0);
  stopper.join();
  CHECK(std::chrono::steady_clock::now() - start < 2s);
}

TEST_CASE("a moved receiver keeps its socket", "[io][udp]") {
  UdpReceiver original(UdpEndpoint{"127.0.0.1", 0, ""});
  const std::uint16_t port = original.port();
  UdpReceiver moved(std::move(original));
  CHECK(moved.port() == port);
  CHECK(original.fd() == -1);  // NOLINT(bugprone-use-after-move): the moved-from state is the point
  UdpSender(UdpEndpoint{"127.0.0.1", port, ""}).send("x");
  const std::optional<Datagram> datagram = moved.receive(2000ms);
  REQUIRE(datagram.has_value());
  CHECK(datagram->payload == "x");
}

}  // namespace ssl
