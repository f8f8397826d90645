// Shared by the property tests: seeded sweep sizes from the environment and absolute tolerances.
//
// SSL_PROPERTY_COUNT and SSL_PROPERTY_SEED override each sweep's count and seed (ctest uses the
// small defaults; a long run sets a large count).
#pragma once

#include <cstdint>
#include <cstdlib>

#include <catch2/catch.hpp>

namespace ssl::test {

/// Approx with an absolute tolerance only (Catch's default relative epsilon switched off).
inline Approx approx(double expected, double margin) { return Approx(expected).epsilon(0.0).margin(margin); }

/// An unsigned integer from the environment, or `fallback` when the variable is unset or empty.
inline std::uint64_t envOr(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (end == nullptr || *end != '\0') FAIL(name << " must be an unsigned integer, got '" << text << "'");
  return static_cast<std::uint64_t>(value);
}

inline std::uint64_t propertyCount(std::uint64_t fallback) { return envOr("SSL_PROPERTY_COUNT", fallback); }
inline std::uint64_t propertySeed(std::uint64_t fallback = 20240613) { return envOr("SSL_PROPERTY_SEED", fallback); }

}  // namespace ssl::test
