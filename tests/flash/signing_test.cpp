// The host's signatures (flash/signing.hpp, libsodium) and the robot's verification (firmware's
// ed25519Verify, written from RFC 8032) agree: on 10,000 random keys and messages (issue #21,
// point 2) both accept libsodium's signature, and both refuse it with one random bit changed.
// libsodium's own key from RFC 8032 TEST 1's seed is the RFC's public key.
#include "ssltool/flash/signing.hpp"

#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "ssl_fw/ed25519.hpp"

namespace ssl {
namespace {

bool robotVerifies(const Ed25519PublicKey& pk, const std::vector<std::uint8_t>& m, const Ed25519Signature& sig) {
  std::uint8_t a[32], s[64];
  for (std::size_t i = 0; i < 32; ++i) a[i] = pk[i];
  for (std::size_t i = 0; i < 64; ++i) s[i] = sig[i];
  return ssl_fw::ed25519Verify(a, m.data(), m.size(), s);
}

TEST_CASE("a seed's key pair is RFC 8032's (TEST 1), and a signature of the empty message is the RFC's", "[flash][signing]") {
  const std::array<std::uint8_t, 32> seed = {0x9d, 0x61, 0xb1, 0x9d, 0xef, 0xfd, 0x5a, 0x60, 0xba, 0x84, 0x4a,
                                             0xf4, 0x92, 0xec, 0x2c, 0xc4, 0x44, 0x49, 0xc5, 0x69, 0x7b, 0x32,
                                             0x69, 0x19, 0x70, 0x3b, 0xac, 0x03, 0x1c, 0xae, 0x7f, 0x60};
  const Ed25519KeyPair k = keyPairFromSeed(seed);
  CHECK(k.public_key[0] == 0xd7);
  CHECK(k.public_key[31] == 0x1a);
  const Ed25519Signature s = signDetached(k.secret_key, {});
  CHECK(s[0] == 0xe5);
  CHECK(s[63] == 0x0b);
  CHECK(verifyDetached(k.public_key, {}, s));
  CHECK(robotVerifies(k.public_key, {}, s));
}

TEST_CASE("the robot's verification agrees with libsodium on 10,000 random keys and messages", "[flash][signing][property]") {
  std::mt19937_64 rng(25519);
  int both_accept = 0, both_refuse = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    std::array<std::uint8_t, 32> seed;
    for (auto& b : seed) b = static_cast<std::uint8_t>(rng());
    const Ed25519KeyPair k = keyPairFromSeed(seed);
    std::vector<std::uint8_t> m(std::uniform_int_distribution<std::size_t>(0, 300)(rng));
    for (auto& b : m) b = static_cast<std::uint8_t>(rng());
    Ed25519Signature s = signDetached(k.secret_key, m);
    const bool sodium_ok = verifyDetached(k.public_key, m, s), robot_ok = robotVerifies(k.public_key, m, s);
    both_accept += sodium_ok && robot_ok ? 1 : 0;
    // One bit changed, in the signature or the message.
    const std::size_t bit = std::uniform_int_distribution<std::size_t>(0, 8 * (64 + m.size()) - 1)(rng);
    if (bit < 8 * 64) {
      s[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    } else {
      const std::size_t b = bit - 8 * 64;
      m[b / 8] ^= static_cast<std::uint8_t>(1u << (b % 8));
    }
    const bool sodium_bad = verifyDetached(k.public_key, m, s), robot_bad = robotVerifies(k.public_key, m, s);
    CHECK(sodium_bad == robot_bad);
    both_refuse += !sodium_bad && !robot_bad ? 1 : 0;
  }
  CHECK(both_accept == 10000);
  CHECK(both_refuse == 10000);
}

}  // namespace
}  // namespace ssl
