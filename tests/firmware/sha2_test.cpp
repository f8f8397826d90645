// SHA-256 and SHA-512 (firmware/include/ssl_fw/sha2.hpp) against FIPS 180-4's examples (NIST's
// "abc", the empty message, the two-block messages, a million 'a') and messages of every length
// around the block and padding boundaries (digests computed with Python's hashlib, an independent
// implementation); fed in random pieces, the streaming form gives the one-shot digest.
#include "ssl_fw/sha2.hpp"

#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace {

template <std::size_t N>
std::string hex(const std::uint8_t (&d)[N]) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (std::uint8_t b : d) {
    s += digits[b >> 4];
    s += digits[b & 15];
  }
  return s;
}

std::string sha256Hex(const std::string& m) {
  std::uint8_t d[ssl_fw::kSha256DigestBytes];
  ssl_fw::sha256(reinterpret_cast<const std::uint8_t*>(m.data()), m.size(), d);
  return hex(d);
}

std::string sha512Hex(const std::string& m) {
  std::uint8_t d[ssl_fw::kSha512DigestBytes];
  ssl_fw::sha512(reinterpret_cast<const std::uint8_t*>(m.data()), m.size(), d);
  return hex(d);
}

TEST_CASE("SHA-256 and SHA-512 give FIPS 180-4's example digests", "[firmware][sha2]") {
  CHECK(sha256Hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256Hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256Hex(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  CHECK(sha512Hex("") ==
        "cf83e1357eefb8bdf1542850d66d8007d620e4050b5715dc83f4a921d36ce9ce47d0d13c5d85f2b0ff8318d2877eec2f63b931bd47417a81a538327af927da3e");
  CHECK(sha512Hex("abc") ==
        "ddaf35a193617abacc417349ae20413112e6fa4e89a97ea20a9eeee64b55d39a2192992a274fc1a836ba3c23a3feebbd454d4423643ce80e2a9ac94fa54ca49f");
  CHECK(sha512Hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu") ==
        "8e959b75dae313da8cf4f72814fc143f8f7779c6eb9f7fa17299aeadb6889018501d289e4900f7e4331b99dec4b5433ac7d329eeb6dd26545e96e55b874be909");
  CHECK(sha512Hex(std::string(1000000, 'a')) ==
        "e718483d0ce769644e2e42c7bc15b4638e1f98b13b2044285632a803afa973ebde0ff244877ea60a4cb0432ce577c31beb009c5c2c49aa2e4eadb217ad8cc09b");
}

TEST_CASE("messages at the block and padding boundaries hash as hashlib's", "[firmware][sha2]") {
  struct Vector {
    std::size_t n;
    const char* sha256;
    const char* sha512;
  };
  // Message n: bytes (7 i + 3) mod 256, i < n.
  const Vector vectors[] = {
    {55, "e7313d333c272e639f790978283f9eb392e843d0f29b7016828bb1daa4aac70b",
     "14fd424b1fcadee624da946ab03f7e1def7c0d6e00f689594319881a26ff30b875ba4c622ac13100c8cc784c9c2eb23159aecbb4a02e3999062f551193e2b256"},
    {56, "4324d65f3c103567f5589c710bc08f8523f929a9272e3af36fc968e52abc6c27",
     "480fa85be41ef55a41208ca28ffc8743c91cf7d24758defe6f95bfb16de614fc86b701034896b047dd571de4318853d80e0809df162f1752cb26da6ddb94a0dd"},
    {63, "81c80242132f230c3bd41b3e63bbcff16107339549214a99614ff26664625055",
     "ecd42a703a4e93e163d60d55e3785b1a763838b0351bc2e6f7c94b4bfb24f9aa15da5d744ebcebe11f0fc4315d45ba3a047b6e60e07448357f2795bf34b73502"},
    {64, "39e3d7b6b5d075d37d053ad89b24b41bef4f3c29760c84447cab3f3be1882241",
     "8f3cc30b3fb5bf963688a46488249248ac2c67f0f85a145233c6c1e3c16dcd1df634c07d1d31da02576f65b9cf64e1c3fdb318b689b8a14e2e9552bcf30fb133"},
    {111, "67d9492e628fd376e0b2efec8ca2b99b123e202cf620deb270728df979b2f73e",
     "68cffa6d0d76f309c9ce0d35280939f8e25990c43b7b086ccdf709be35b07d4ddba599541ff2b1c19d34ea49aeafb9659adb7ac3c0b078bb30a22d57fc6687ef"},
    {112, "96b928cff8528dbb99602c709a65b846cb6467acb8b722f0d758e4dc27bfc508",
     "d0865c524d1dddf7c23b799c413f5adcd7caefd3f66a9b49750ec81066012c25a8bcf94ddea6dc525691673097ca40e0101e897fc97218cfdb0704084e2bef4b"},
    {127, "a8d23e75d936f303d248888d9b165ee543f4cbafcad3c9dd2a79bd84faa11d07",
     "e0b6a20f1c0c88970a9340152cd5a1c1ecf3d3b8de55102741879438079473540133b812706e5dbec322c8c9523b6fc8c6d16ee626e87ad5fe3d2916afedc369"},
    {128, "d2742f1f4ac6bb7ca2b239ee18402ba8b3f9f8e652d2a72973c2b9ba11c08cf6",
     "99b16f17aa0b969a5b8f08f367719d516e330ccd2660b6f0688ec031dbc783de50a1cd185a2568dba75070a2403d17d4741d163578515dfd2ff756ddfe4d47b1"},
    {1000, "1e9bc38cbf860b9ec31918b065f9b52476c549a782e0e7990bed8ce3868d2371",
     "00e36fccf193e59697a92b5ab24666ce6326d7fa16bf10832d0991ddc591112e9dfa6a636950ed9c4d67344a760654c2ff7785e1d60094d651038735b5dccabd"},
  };
  for (const Vector& v : vectors) {
    std::string m(v.n, '\0');
    for (std::size_t i = 0; i < v.n; ++i) m[i] = static_cast<char>((i * 7 + 3) % 256);
    INFO("length " << v.n);
    CHECK(sha256Hex(m) == v.sha256);
    CHECK(sha512Hex(m) == v.sha512);
  }
}

TEST_CASE("fed in random pieces, the streaming digests are the one-shot ones", "[firmware][sha2]") {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> m(std::uniform_int_distribution<std::size_t>(0, 700)(rng));
    for (auto& b : m) b = static_cast<std::uint8_t>(rng());
    std::uint8_t one256[32], one512[64], s256[32], s512[64];
    ssl_fw::sha256(m.data(), m.size(), one256);
    ssl_fw::sha512(m.data(), m.size(), one512);
    ssl_fw::Sha256 h256;
    ssl_fw::Sha512 h512;
    std::size_t at = 0;
    while (at < m.size()) {
      const std::size_t piece = std::min(m.size() - at, std::uniform_int_distribution<std::size_t>(0, 200)(rng));
      h256.update(m.data() + at, piece);
      h512.update(m.data() + at, piece);
      at += piece;
    }
    h256.finish(s256);
    h512.finish(s512);
    CHECK(hex(s256) == hex(one256));
    CHECK(hex(s512) == hex(one512));
    h256.reset();  // reusable after reset
    h256.update(m.data(), m.size());
    h256.finish(s256);
    CHECK(hex(s256) == hex(one256));
  }
}

}  // namespace
