// ISA pressure altitude, integer only:
//   x = log2(p) - log2(p0)        (table of reciprocals + cubic series, Q2.29)
//   y = x * R L / g                (Q1.30)
//   h = T0/L * (1 - 2^y)           (2^y = 2^(k/64) * 2^r: table + cubic series of e^t - 1)
// No loop, no division: 32x32->64 multiplies whose high word is used directly (SMULL/UMULL on
// the Cortex-M3), so the result is the same on the board and on the PC.
//
// Error budget (each term against the exact formula, as altitude):
//   log2 series truncation u^4/(4 ln2) <= 8e-11 and Q31 rounding -> < 0.01 mm each log,
//   x and y truncated to Q29/Q30 -> < 0.03 mm, 2^r series t^4/24 <= 6e-10 -> < 0.03 mm,
//   table rounding 1/2 LSB Q16 -> 0.008 mm. The test measures the total (about 0.05 mm).
#include "dsp/isa_altitude.hpp"

#include "dsp/isa_altitude_tables.hpp"

namespace wimu::dsp {
namespace {

using namespace isa_detail;

// High word of the signed 64-bit product: one SMULL on the Cortex-M3.
inline std::int32_t mul_hi(std::int32_t a, std::int32_t b) {
  return static_cast<std::int32_t>((static_cast<std::int64_t>(a) * b) >> 32);
}

inline int leading_zeros(std::uint32_t value) {  // value != 0
  return __builtin_clz(value);
}

// log2 of the mantissa of `value` (value > 0), in Q1.31 in [0, 1), and its exponent.
struct Log2Parts {
  std::int32_t mantissa_log2_q31;
  int exponent;
};

// Forced inline: -Os would keep it out of line, and the call and the struct return cost about
// 15 instructions per altitude on the Cortex-M3.
__attribute__((always_inline)) inline Log2Parts log2_parts(std::uint32_t value) {
  const int zeros = leading_zeros(value);
  // Mantissa in [1, 2) as Q1.31 (exact: the value has at most 17 significant bits).
  const std::uint32_t mantissa_q31 = value << zeros;
  const std::uint32_t bin = (mantissa_q31 >> (31 - kLog2TableBits)) & ((1u << kLog2TableBits) - 1u);
  // mantissa * reciprocal = 1 + u, |u| <= 2^-8, as Q1.31 from the high word.
  const std::uint32_t product_q31 = static_cast<std::uint32_t>(
      (static_cast<std::uint64_t>(mantissa_q31) * kReciprocalQ32[bin]) >> 32);
  const auto u_q31 = static_cast<std::int32_t>(product_q31 - 0x80000000u);
  // log2(1 + u) = u (c1 + u (c2 + u c3)); the u^4 term is below 2^-34.
  const std::int32_t a_q31 = kLog2C2Q31 + mul_hi(u_q31, kLog2C3Q32);
  const std::int32_t b_q30 = kLog2C1Q30 + mul_hi(u_q31, a_q31);
  const std::int32_t series_q31 = mul_hi(u_q31 * 4, b_q30);
  return {kLog2ReciprocalQ31[bin] + series_q31, 31 - zeros};
}

}  // namespace

bool isa_altitude_q16_m(std::int32_t pressure_pa, std::int32_t p0_pa,
                        std::int32_t& altitude_q16_m) {
  if (pressure_pa < kIsaMinPressurePa || pressure_pa > kIsaMaxPressurePa ||
      p0_pa < kIsaMinP0Pa || p0_pa > kIsaMaxP0Pa) {
    return false;
  }
  const Log2Parts lp = log2_parts(static_cast<std::uint32_t>(pressure_pa));
  const Log2Parts lp0 = log2_parts(static_cast<std::uint32_t>(p0_pa));
  // x = log2(p / p0) in Q2.29, in [-1.88, 0.29] over the domain. The mantissa logs are in
  // [0, 1) so their difference fits; the exponent difference is -2..0 (multiplied, not
  // shifted: a negative value must not be shifted left).
  const std::int32_t x_q29 =
      (lp.exponent - lp0.exponent) * (1 << 29) + ((lp.mantissa_log2_q31 - lp0.mantissa_log2_q31) >> 2);
  // y = x R L / g in Q1.30, in [-0.36, 0.06].
  const std::int32_t y_q30 = mul_hi(x_q29, kExponentQ33);
  // 2^y = 2^(k/64) 2^r, k = floor(64 y) (arithmetic shift), r in [0, 1/64).
  const std::int32_t bin = (y_q30 >> (30 - kExp2TableBits)) + (1 << (kExp2TableBits - 1));
  const std::int32_t r_q36 = (y_q30 & ((1 << (30 - kExp2TableBits)) - 1)) << 6;
  // 2^r - 1 = e^t - 1, t = r ln 2 <= 0.011: t (1 + t (1/2 + t/6)); the t^4 term is < 6e-10.
  const std::int32_t t_q35 = mul_hi(r_q36, kLn2Q31);
  const std::int32_t s_q31 = (1 << 30) + mul_hi(t_q35, kSixthQ28);
  const std::int32_t ts_q34 = mul_hi(t_q35, s_q31);
  const std::int32_t g_q30 = (1 << 30) + (ts_q34 >> 4);
  const std::int32_t expm1_q33 = mul_hi(t_q35, g_q30);
  // h = T0/L (1 - 2^(k/64)) - T0/L 2^(k/64) (2^r - 1).
  const auto index = static_cast<std::uint32_t>(bin);
  altitude_q16_m = kAltitudeOffsetQ16[index] - mul_hi(kAltitudeSlopeQ15[index], expm1_q33);
  return true;
}

}  // namespace wimu::dsp
