// The host's half of signed firmware images (issue #21, `ssltool flash keygen|sign`): Ed25519 key
// pairs and detached signatures on libsodium (Debian libsodium-dev, linked privately: no header
// here includes it). The robot verifies with its own code (firmware/include/ssl_fw/ed25519.hpp);
// tests/flash/signing_test.cpp checks that the two agree.
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace ssl {

using Ed25519PublicKey = std::array<std::uint8_t, 32>;
/// libsodium's secret key: the 32-byte seed followed by the public key.
using Ed25519SecretKey = std::array<std::uint8_t, 64>;
using Ed25519Signature = std::array<std::uint8_t, 64>;

struct Ed25519KeyPair {
  Ed25519PublicKey public_key{};
  Ed25519SecretKey secret_key{};
};

/// A fresh key pair from the system's random source. @throws std::runtime_error when libsodium
/// cannot start.
Ed25519KeyPair generateKeyPair();

/// The key pair of a 32-byte seed (deterministic: tests, and keys kept as seeds).
Ed25519KeyPair keyPairFromSeed(const std::array<std::uint8_t, 32>& seed);

Ed25519Signature signDetached(const Ed25519SecretKey& key, std::span<const std::uint8_t> message);

/// libsodium's verification (strict: S < L, canonical encodings).
bool verifyDetached(const Ed25519PublicKey& key, std::span<const std::uint8_t> message, const Ed25519Signature& signature);

}  // namespace ssl
