#include "tests/drivers/bmp085/bmp085_reference_models.hpp"

namespace wimu::drivers::test {
namespace {

using i128 = __int128;

// floor(v / 2^n), written without `>>` on a negative value.
i128 floor_shift(i128 v, unsigned n) {
  const i128 d = static_cast<i128>(1) << n;
  i128 q = v / d;
  if (v % d != 0 && v < 0) q -= 1;
  return q;
}

// C's truncating division, written out.
i128 c_div(i128 a, i128 b) {
  const i128 ua = a < 0 ? -a : a;
  const i128 ub = b < 0 ? -b : b;
  const i128 q = ua / ub;
  return (a < 0) == (b < 0) ? q : -q;
}

// The value an `unsigned long` (32 bits) holds: v modulo 2^32, in 0..2^32-1.
i128 mod32(i128 v) {
  const i128 m = static_cast<i128>(1) << 32;
  i128 r = v % m;
  if (r < 0) r += m;
  return r;
}

}  // namespace

ExactResult reference_exact(const Bmp085Calibration& c, std::uint32_t ut, std::uint32_t up,
                            unsigned oss) {
  ExactResult out;
  i128 x1 = floor_shift((i128{ut} - c.ac6) * c.ac5, 15);
  if (x1 + c.md == 0) {
    out.status = ExactStatus::temperature_divisor_zero;
    return out;
  }
  i128 x2 = c_div(i128{c.mc} * 2048, x1 + c.md);
  const i128 b5 = x1 + x2;
  out.b5 = b5;
  out.temperature_dc = floor_shift(b5 + 8, 4);

  const i128 b6 = b5 - 4000;
  x1 = floor_shift(c.b2 * floor_shift(b6 * b6, 12), 11);
  x2 = floor_shift(c.ac2 * b6, 11);
  i128 x3 = x1 + x2;
  const i128 b3 = c_div((c.ac1 * i128{4} + x3) * (i128{1} << oss) + 2, 4);
  x1 = floor_shift(c.ac3 * b6, 13);
  x2 = floor_shift(c.b1 * floor_shift(b6 * b6, 12), 16);
  x3 = floor_shift(x1 + x2 + 2, 2);
  const i128 b4 = mod32(c.ac4 * mod32(x3 + 32768)) / 32768;  // unsigned: >> 15 is / 2^15
  if (b4 == 0) {
    out.status = ExactStatus::pressure_divisor_zero;
    return out;
  }
  const i128 b7 = mod32(mod32(i128{up} - b3) * (50000 / (i128{1} << oss)));
  const i128 two31 = i128{1} << 31;
  i128 p = b7 < two31 ? (b7 * 2) / b4 : mod32((b7 / b4) * 2);
  x1 = floor_shift(p, 8) * floor_shift(p, 8);
  x1 = floor_shift(x1 * 3038, 16);
  x2 = floor_shift(-7357 * p, 16);
  p = p + floor_shift(x1 + x2 + 3791, 4);
  out.pressure_pa = p;
  return out;
}

DoubleResult reference_double(const Bmp085Calibration& c, double ut, double up, unsigned oss) {
  DoubleResult out;
  const double x1t = (ut - c.ac6) * c.ac5 / 32768.0;
  const double x2t = c.mc * 2048.0 / (x1t + c.md);
  const double b5 = x1t + x2t;
  out.b5 = b5;
  out.temperature_dc = b5 / 16.0;

  const double b6 = b5 - 4000.0;
  const double b6_sq = b6 * b6 / 4096.0;
  const double x3b = c.b2 * b6_sq / 2048.0 + c.ac2 * b6 / 2048.0;
  const double scale = static_cast<double>(1u << oss);
  const double b3 = (c.ac1 * 4.0 + x3b) * scale / 4.0;
  const double x3 = (c.ac3 * b6 / 8192.0 + c.b1 * b6_sq / 65536.0) / 4.0;
  const double b4 = c.ac4 * (x3 + 32768.0) / 32768.0;
  const double b7 = (up - b3) * (50000.0 / scale);
  double p = b7 * 2.0 / b4;
  p += (3038.0 * p * p / 4294967296.0 - 7357.0 * p / 65536.0 + 3791.0) / 16.0;
  out.pressure_pa = p;
  return out;
}

}  // namespace wimu::drivers::test
