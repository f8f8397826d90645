// Ed25519 signature verification (RFC 8032 §5.1.7), written from the RFC for the robot's bootloader
// (issue #21): an image is booted only when its trailer's signature verifies under the team's
// public key. Verification only (the host signs, with libsodium). Freestanding: no heap, no
// exceptions; field elements in 16 limbs of 16 bits held in int64 (products fit without a 128-bit
// type, which the Cortex-M4 lacks). Not constant time: it handles only public data (the image, its
// signature, the public key). The check is the cofactorless [S]B = R + [k]A on the encodings, S < L
// required (no malleable signatures), A and R decoded strictly (y < p, x = 0 with the sign bit
// refused).
#pragma once

#include <cstddef>
#include <cstdint>

namespace ssl_fw {

inline constexpr std::size_t kEd25519PublicKeyBytes = 32;
inline constexpr std::size_t kEd25519SignatureBytes = 64;

/// Whether `signature` (R ‖ S) is `public_key`'s signature of `message`.
bool ed25519Verify(const std::uint8_t (&public_key)[kEd25519PublicKeyBytes], const std::uint8_t* message,
                   std::size_t message_size, const std::uint8_t (&signature)[kEd25519SignatureBytes]);

}  // namespace ssl_fw
