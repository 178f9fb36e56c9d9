// Double-precision reference of the ISA pressure altitude (tests and tools only):
//   h = T0/L * (1 - (p/p0)^(R L / g)), with the constants named in dsp/isa_altitude.hpp.
#pragma once

#include <cmath>

#include "dsp/isa_altitude.hpp"

namespace wimu::dsp::reference {

inline double isa_altitude_m(double pressure_pa, double p0_pa) {
  return kIsaScaleM * (1.0 - std::pow(pressure_pa / p0_pa, kIsaExponent));
}

}  // namespace wimu::dsp::reference
