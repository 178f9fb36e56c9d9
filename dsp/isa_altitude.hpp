// ISA (troposphere) pressure altitude in fixed point, for a Cortex-M3 without an FPU:
//   h = (T0 / L) * (1 - (p / p0)^(R L / g)),  T0 = 288.15 K, L = 0.0065 K/m,
//   R = 287.058 J/(kg K), g = 9.80665 m/s^2  ->  h = 44330.77 m * (1 - (p/p0)^0.190266)
// Integer arithmetic only (log2/exp2 or tables with interpolation); altitude in Q16.16 metres.
// Bound (tests/dsp): |error| <= 1 mm against a double-precision evaluation of the same formula
// for every integer p in 30000..110000 Pa and p0 in 90000..110000 Pa; strictly decreasing in p.
#pragma once

#include <cstdint>

namespace wimu::dsp {

inline constexpr std::int32_t kStandardSeaLevelPa = 101325;
inline constexpr std::int32_t kIsaMinPressurePa = 30000;
inline constexpr std::int32_t kIsaMaxPressurePa = 110000;
inline constexpr std::int32_t kIsaMinP0Pa = 90000;
inline constexpr std::int32_t kIsaMaxP0Pa = 110000;

// The ISA constants (named here; dsp/design/generate_isa_tables.py derives the fixed-point
// tables from the same values, and dsp/reference/ evaluates the formula with them in double).
inline constexpr double kIsaSeaLevelTemperatureK = 288.15;  // T0
inline constexpr double kIsaLapseRateKPerM = 0.0065;       // L
inline constexpr double kIsaGasConstantJPerKgK = 287.058;  // R (dry air)
inline constexpr double kIsaGravityMPerS2 = 9.80665;       // g
inline constexpr double kIsaScaleM = kIsaSeaLevelTemperatureK / kIsaLapseRateKPerM;  // 44330.77
inline constexpr double kIsaExponent =
    kIsaGasConstantJPerKgK * kIsaLapseRateKPerM / kIsaGravityMPerS2;  // 0.190266

// The contract bound against dsp/reference/isa_altitude_reference.hpp, held by
// tests/dsp/isa_altitude over the whole domain; the measured maximum is 0.092 mm. About 74
// Cortex-M3 instructions, straight-line (no loop, no division).
inline constexpr double kIsaAltitudeErrorBoundM = 0.001;

// False (and `altitude_q16_m` untouched) outside the domain above.
bool isa_altitude_q16_m(std::int32_t pressure_pa, std::int32_t p0_pa,
                        std::int32_t& altitude_q16_m);

}  // namespace wimu::dsp
