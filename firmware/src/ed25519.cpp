#include "ssl_fw/ed25519.hpp"

#include "ssl_fw/sha2.hpp"

namespace ssl_fw {
namespace {

// -- GF(p), p = 2^255 − 19: 16 limbs of 16 bits, little-endian, in int64 so that sums, differences
// and the products of a multiplication need no carries between operations. 2^256 ≡ 38 (mod p).
struct Fe {
  std::int64_t v[16];
};

constexpr Fe kZero = {{0}};
constexpr Fe kOne = {{1}};

/// Brings every limb into [0, 2^16) but the top carry, which folds back into limb 0 times 38.
void carry(Fe& a) {
  for (int i = 0; i < 16; ++i) {
    const std::int64_t c = a.v[i] >> 16;  // floor division (C++20: arithmetic shift)
    a.v[i] -= c * 65536;
    if (i < 15) {
      a.v[i + 1] += c;
    } else {
      a.v[0] += 38 * c;
    }
  }
}

Fe add(const Fe& a, const Fe& b) {
  Fe r;
  for (int i = 0; i < 16; ++i) r.v[i] = a.v[i] + b.v[i];
  return r;
}

Fe sub(const Fe& a, const Fe& b) {
  Fe r;
  for (int i = 0; i < 16; ++i) r.v[i] = a.v[i] - b.v[i];
  return r;
}

Fe mul(const Fe& a, const Fe& b) {
  std::int64_t t[31] = {};
  for (int i = 0; i < 16; ++i) {
    for (int j = 0; j < 16; ++j) t[i + j] += a.v[i] * b.v[j];
  }
  for (int i = 0; i < 15; ++i) t[i] += 38 * t[i + 16];  // 2^256 ≡ 38
  Fe r;
  for (int i = 0; i < 16; ++i) r.v[i] = t[i];
  carry(r);
  carry(r);
  return r;
}

Fe square(const Fe& a) { return mul(a, a); }

/// a^e for an exponent given as 32 little-endian bytes.
Fe power(const Fe& a, const std::uint8_t (&e)[32]) {
  Fe r = kOne;
  for (int bit = 255; bit >= 0; --bit) {
    r = square(r);
    if ((e[bit / 8] >> (bit % 8)) & 1) r = mul(r, a);
  }
  return r;
}

/// The 32 bytes of p − 2, (p − 5)/8 and (p − 1)/4, little-endian.
void exponent(std::uint8_t (&e)[32], int which) {
  // p = 2^255 − 19: bytes ed ff .. ff 7f.
  for (int i = 0; i < 32; ++i) e[i] = 0xff;
  e[31] = 0x7f;
  if (which == 0) {  // p − 2 = ...eb
    e[0] = 0xeb;
  } else if (which == 1) {  // (p − 5)/8 = (2^255 − 24)/8 = 2^252 − 3
    for (int i = 0; i < 32; ++i) e[i] = 0xff;
    e[0] = 0xfd;
    e[31] = 0x0f;
  } else {  // (p − 1)/4 = (2^255 − 20)/4 = 2^253 − 5
    for (int i = 0; i < 32; ++i) e[i] = 0xff;
    e[0] = 0xfb;
    e[31] = 0x1f;
  }
}

Fe invert(const Fe& a) {
  std::uint8_t e[32];
  exponent(e, 0);
  return power(a, e);
}

/// The canonical 32 bytes (value < p).
void pack(std::uint8_t (&out)[32], const Fe& a) {
  Fe t = a;
  carry(t);
  carry(t);
  carry(t);
  // The last fold (38 × the top carry) may leave limb 0 outside [0, 2^16): carry until it is not;
  // each pass moves the value by a multiple of 2^256 − 38 towards [0, 2^256), and a few suffice.
  for (int pass = 0; pass < 4 && (t.v[0] < 0 || t.v[0] >= 65536); ++pass) carry(t);
  // Now 0 ≤ t < 2^256 with every limb in [0, 2^16); subtract p while t ≥ p (at most twice).
  for (int round = 0; round < 2; ++round) {
    Fe m;
    m.v[0] = t.v[0] - 0xffed;
    for (int i = 1; i < 15; ++i) {
      m.v[i] = t.v[i] - 0xffff - ((m.v[i - 1] >> 16) & 1);
      m.v[i - 1] &= 0xffff;
    }
    m.v[15] = t.v[15] - 0x7fff - ((m.v[14] >> 16) & 1);
    const bool borrow = ((m.v[15] >> 16) & 1) != 0;
    m.v[14] &= 0xffff;
    if (!borrow) t = m;
  }
  for (int i = 0; i < 16; ++i) {
    out[2 * i] = static_cast<std::uint8_t>(t.v[i] & 0xff);
    out[2 * i + 1] = static_cast<std::uint8_t>((t.v[i] >> 8) & 0xff);
  }
}

/// The 255 low bits of 32 bytes (the top bit is the caller's).
Fe unpack(const std::uint8_t (&in)[32]) {
  Fe r;
  for (int i = 0; i < 16; ++i) r.v[i] = in[2 * i] + (std::int64_t{in[2 * i + 1]} << 8);
  r.v[15] &= 0x7fff;
  return r;
}

bool equal(const Fe& a, const Fe& b) {
  std::uint8_t x[32], y[32];
  pack(x, a);
  pack(y, b);
  for (int i = 0; i < 32; ++i) {
    if (x[i] != y[i]) return false;
  }
  return true;
}

bool isOdd(const Fe& a) {
  std::uint8_t x[32];
  pack(x, a);
  return (x[0] & 1) != 0;
}

Fe fromInt(std::int64_t n) {
  Fe r = kZero;
  r.v[0] = n;
  carry(r);
  return r;
}

// -- The curve −x² + y² = 1 + d x² y², d = −121665/121666, in extended coordinates (X : Y : Z : T),
// x = X/Z, y = Y/Z, x y = T/Z (RFC 8032 §5.1.4).
struct Point {
  Fe x, y, z, t;
};

struct Curve {
  Fe d, d2, sqrt_m1;
  Point base;
};

Point pointAdd(const Curve& c, const Point& p, const Point& q) {
  const Fe a = mul(sub(p.y, p.x), sub(q.y, q.x));
  const Fe b = mul(add(p.y, p.x), add(q.y, q.x));
  const Fe cc = mul(mul(p.t, c.d2), q.t);
  const Fe dd = mul(add(p.z, p.z), q.z);
  const Fe e = sub(b, a), f = sub(dd, cc), g = add(dd, cc), h = add(b, a);
  return {mul(e, f), mul(g, h), mul(f, g), mul(e, h)};
}

Point identity() { return {kZero, kOne, kOne, kZero}; }

/// [k]P for a scalar of 32 little-endian bytes (double and add, from the top bit).
Point scalarMul(const Curve& c, const Point& p, const std::uint8_t (&k)[32]) {
  Point r = identity();
  for (int bit = 255; bit >= 0; --bit) {
    r = pointAdd(c, r, r);
    if ((k[bit / 8] >> (bit % 8)) & 1) r = pointAdd(c, r, p);
  }
  return r;
}

void encode(std::uint8_t (&out)[32], const Point& p) {
  const Fe zi = invert(p.z);
  const Fe x = mul(p.x, zi), y = mul(p.y, zi);
  pack(out, y);
  if (isOdd(x)) out[31] |= 0x80;
}

/// RFC 8032 §5.1.3. False for y ≥ p, no square root, or x = 0 with the sign bit set.
bool decode(const Curve& c, Point& out, const std::uint8_t (&in)[32]) {
  const bool sign = (in[31] >> 7) != 0;
  const Fe y = unpack(in);
  std::uint8_t canonical[32];
  pack(canonical, y);
  for (int i = 0; i < 31; ++i) {
    if (canonical[i] != in[i]) return false;  // y ≥ p
  }
  if (canonical[31] != (in[31] & 0x7f)) return false;
  const Fe y2 = square(y);
  const Fe u = sub(y2, kOne), v = add(mul(c.d, y2), kOne);
  const Fe v3 = mul(square(v), v), v7 = mul(square(v3), v);
  std::uint8_t e[32];
  exponent(e, 1);
  Fe x = mul(mul(u, v3), power(mul(u, v7), e));
  const Fe vx2 = mul(v, square(x));
  if (!equal(vx2, u)) {
    if (!equal(vx2, sub(kZero, u))) return false;
    x = mul(x, c.sqrt_m1);
  }
  std::uint8_t xb[32];
  pack(xb, x);
  const bool x_zero = [&] {
    for (std::uint8_t b : xb) {
      if (b != 0) return false;
    }
    return true;
  }();
  if (x_zero && sign) return false;
  if (isOdd(x) != sign) x = sub(kZero, x);
  out = {x, y, kOne, mul(x, y)};
  return true;
}

Curve makeCurve() {
  Curve c;
  c.d = mul(sub(kZero, fromInt(121665)), invert(fromInt(121666)));
  c.d2 = add(c.d, c.d);
  std::uint8_t e[32];
  exponent(e, 2);
  c.sqrt_m1 = power(fromInt(2), e);
  // The base point: y = 4/5, x even (its encoding 0x58 0x66 ... 0x66).
  std::uint8_t b[32];
  b[0] = 0x58;
  for (int i = 1; i < 32; ++i) b[i] = 0x66;
  decode(c, c.base, b);
  return c;
}

// -- Scalars modulo L = 2^252 + 27742317777372353535851937790883648493, as 9 little-endian 32-bit
// words (a value below 2L fits).
constexpr std::uint32_t kL[8] = {0x5cf5d3ed, 0x5812631a, 0xa2f79cd6, 0x14def9de, 0, 0, 0, 0x10000000};

bool atLeastL(const std::uint32_t (&r)[9]) {
  if (r[8] != 0) return true;
  for (int i = 7; i >= 0; --i) {
    if (r[i] != kL[i]) return r[i] > kL[i];
  }
  return true;
}

void subtractL(std::uint32_t (&r)[9]) {
  std::int64_t borrow = 0;
  for (int i = 0; i < 9; ++i) {
    const std::int64_t d = std::int64_t{r[i]} - (i < 8 ? kL[i] : 0) - borrow;
    borrow = d < 0 ? 1 : 0;
    r[i] = static_cast<std::uint32_t>(d + (borrow << 32));
  }
}

/// `bytes` (little-endian, any length) mod L into 32 bytes: bit by bit from the top, r = 2r + bit,
/// less L when it reaches it (r < L before the step keeps 2r + 1 < 2L).
template <std::size_t N>
void reduceModL(std::uint8_t (&out)[32], const std::uint8_t (&bytes)[N]) {
  std::uint32_t r[9] = {};
  for (int bit = static_cast<int>(8 * N) - 1; bit >= 0; --bit) {
    std::uint32_t in = (bytes[bit / 8] >> (bit % 8)) & 1;
    for (int i = 0; i < 9; ++i) {
      const std::uint32_t next = r[i] >> 31;
      r[i] = (r[i] << 1) | in;
      in = next;
    }
    if (atLeastL(r)) subtractL(r);
  }
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 4; ++j) out[4 * i + j] = static_cast<std::uint8_t>(r[i] >> (8 * j));
  }
}

bool belowL(const std::uint8_t* s) {
  std::uint32_t r[9] = {};
  for (int i = 0; i < 8; ++i) {
    r[i] = std::uint32_t{s[4 * i]} | (std::uint32_t{s[4 * i + 1]} << 8) | (std::uint32_t{s[4 * i + 2]} << 16) |
           (std::uint32_t{s[4 * i + 3]} << 24);
  }
  return !atLeastL(r);
}

}  // namespace

bool ed25519Verify(const std::uint8_t (&public_key)[kEd25519PublicKeyBytes], const std::uint8_t* message,
                   std::size_t message_size, const std::uint8_t (&signature)[kEd25519SignatureBytes]) {
  if (!belowL(signature + 32)) return false;  // S ≥ L: refused (§5.1.7 step 1)
  const Curve c = makeCurve();
  Point a, r;
  std::uint8_t r_bytes[32], s_bytes[32];
  for (int i = 0; i < 32; ++i) {
    r_bytes[i] = signature[i];
    s_bytes[i] = signature[32 + i];
  }
  if (!decode(c, a, public_key) || !decode(c, r, r_bytes)) return false;
  // k = SHA-512(R ‖ A ‖ M) mod L.
  Sha512 h;
  h.update(r_bytes, 32);
  h.update(public_key, 32);
  h.update(message, message_size);
  std::uint8_t digest[kSha512DigestBytes];
  h.finish(digest);
  std::uint8_t k[32];
  reduceModL(k, digest);
  // [S]B = R + [k]A, compared as encodings.
  std::uint8_t left[32], right[32];
  encode(left, scalarMul(c, c.base, s_bytes));
  encode(right, pointAdd(c, r, scalarMul(c, a, k)));
  for (int i = 0; i < 32; ++i) {
    if (left[i] != right[i]) return false;
  }
  return true;
}

}  // namespace ssl_fw
