// Raw BMP085 readings from a true temperature and pressure: the inverse of the driver's own
// integer compensation (drivers/bmp085/bmp085_compensation.hpp), found by search, so what the
// simulated chip reports compensates back to the target through exactly the code the firmware
// runs (the idea of ArduPilot's SITL MS5611, which inverts its driver's maths and checks the
// result by converting forward).
//
// Both directions are monotonic where real units operate: B5 rises with UT (MC < 0), and p
// does not decrease as UP rises from B3 (where B7 = 0) to the top of the range. The searches
// are bisections; every answer is checked with the driver's functions before it is returned:
//   temperature: |T(UT) - target| <= 0.1 C (one output count) and no other UT is closer in B5
//   pressure   : |p(UP) - target| <= one count, a count being the larger of 1 Pa (the output
//                resolution) and the local UP step: about 3 Pa at oss 0 (1.5, 0.75, 0.375 Pa at
//                oss 1..3) for typical calibrations. At oss >= 1 UP is interpolated within the
//                run of UPs that give floor(target), so it keeps the ADC's finer resolution.
// A target outside what the calibration can represent returns false, never a raw value.
#pragma once

#include <cstdint>

#include "drivers/bmp085/bmp085_calibration.hpp"

namespace wimu::hostsim {

// The UT whose B5 is nearest to temperature_c * 160 (B5 is in 1/16 of 0.1 C).
bool invert_temperature(const drivers::Bmp085Calibration& cal, double temperature_c,
                        std::uint16_t& ut);

// The UP that the ideal ADC would produce for `pressure_pa` at the temperature of `ut`:
// interpolated between the first UPs that compensate to floor(target) and floor(target) + 1,
// so UP keeps the ADC's resolution (finer than 1 Pa at oss >= 2).
bool invert_pressure(const drivers::Bmp085Calibration& cal, std::uint16_t ut, std::uint8_t oss,
                     double pressure_pa, std::uint32_t& up);

// Local UP step in Pa at `up` (half the pressure difference between up + 1 and up - 1), as the
// driver compensates it; 0 when it cannot be evaluated.
[[nodiscard]] double pressure_step_pa(const drivers::Bmp085Calibration& cal, std::uint16_t ut,
                                      std::uint8_t oss, std::uint32_t up);

}  // namespace wimu::hostsim
