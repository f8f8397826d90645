#include "ssltool/flash/signing.hpp"

#include <sodium.h>

#include <stdexcept>

namespace ssl {
namespace {

void startSodium() {
  // sodium_init is safe to call again (1: already started) and from several threads.
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not start");
}

}  // namespace

Ed25519KeyPair generateKeyPair() {
  startSodium();
  Ed25519KeyPair k;
  crypto_sign_ed25519_keypair(k.public_key.data(), k.secret_key.data());
  return k;
}

Ed25519KeyPair keyPairFromSeed(const std::array<std::uint8_t, 32>& seed) {
  startSodium();
  Ed25519KeyPair k;
  crypto_sign_ed25519_seed_keypair(k.public_key.data(), k.secret_key.data(), seed.data());
  return k;
}

Ed25519Signature signDetached(const Ed25519SecretKey& key, std::span<const std::uint8_t> message) {
  startSodium();
  Ed25519Signature s{};
  crypto_sign_ed25519_detached(s.data(), nullptr, message.data(), message.size(), key.data());
  return s;
}

bool verifyDetached(const Ed25519PublicKey& key, std::span<const std::uint8_t> message, const Ed25519Signature& signature) {
  startSodium();
  return crypto_sign_ed25519_verify_detached(signature.data(), message.data(), message.size(), key.data()) == 0;
}

}  // namespace ssl
