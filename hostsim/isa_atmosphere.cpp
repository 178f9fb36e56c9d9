#include "hostsim/isa_atmosphere.hpp"

#include <cmath>

namespace wimu::hostsim::isa {

double altitude_m(double pressure_pa, double p0_pa) {
  return (kT0K / kLapseKPerM) * (1.0 - std::pow(pressure_pa / p0_pa, kExponent));
}

double pressure_pa(double altitude_m, double p0_pa) {
  return p0_pa * std::pow(1.0 - kLapseKPerM * altitude_m / kT0K, 1.0 / kExponent);
}

double pressure_above_pa(double base_pressure_pa, double height_m) {
  return pressure_pa(altitude_m(base_pressure_pa) + height_m);
}

double pa_per_metre(double pressure_pa) {
  // Temperature of the standard atmosphere at that pressure.
  const double t_k = kT0K * std::pow(pressure_pa / kSeaLevelPa, kExponent);
  return pressure_pa * kGravityMPerS2 / (kGasConstantJPerKgK * t_k);
}

}  // namespace wimu::hostsim::isa
