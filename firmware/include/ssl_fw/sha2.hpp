// SHA-256 and SHA-512 (FIPS 180-4), written from the standard for the robot's bootloader (issue #21):
// SHA-256 is the image trailer's digest, SHA-512 the hash inside Ed25519 (RFC 8032). Freestanding: no
// heap, no exceptions, no library; streaming (update in any pieces gives the one-shot digest) and
// one-shot forms. Big-endian words and lengths, as the standard writes them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ssl_fw {

inline constexpr std::size_t kSha256DigestBytes = 32;
inline constexpr std::size_t kSha512DigestBytes = 64;

class Sha256 {
 public:
  Sha256();
  void update(const std::uint8_t* data, std::size_t size);
  /// The digest of everything updated; the object is then spent (reset() to reuse it).
  void finish(std::uint8_t (&digest)[kSha256DigestBytes]);
  void reset();

 private:
  void block(const std::uint8_t* p);
  std::uint32_t h_[8];
  std::uint8_t buffer_[64];
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  // bytes so far
};

class Sha512 {
 public:
  Sha512();
  void update(const std::uint8_t* data, std::size_t size);
  void finish(std::uint8_t (&digest)[kSha512DigestBytes]);
  void reset();

 private:
  void block(const std::uint8_t* p);
  std::uint64_t h_[8];
  std::uint8_t buffer_[128];
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  // bytes so far (a robot's images are far below 2^61 bytes)
};

void sha256(const std::uint8_t* data, std::size_t size, std::uint8_t (&digest)[kSha256DigestBytes]);
void sha512(const std::uint8_t* data, std::size_t size, std::uint8_t (&digest)[kSha512DigestBytes]);

}  // namespace ssl_fw
