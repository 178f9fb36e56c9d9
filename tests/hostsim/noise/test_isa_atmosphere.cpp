#include "hostsim/isa_atmosphere.hpp"

#include <gtest/gtest.h>

namespace wimu::hostsim::isa {
namespace {

TEST(IsaAtmosphere, MatchesTheStandardAtmosphereTable) {
  // U.S. Standard Atmosphere 1976 geopotential-altitude table values.
  EXPECT_NEAR(pressure_pa(0.0), 101325.0, 1e-9);
  EXPECT_NEAR(pressure_pa(1000.0), 89874.6, 0.5);
  EXPECT_NEAR(pressure_pa(5000.0), 54019.9, 1.0);
  EXPECT_NEAR(altitude_m(89874.6), 1000.0, 0.05);
  // The datasheet's rounded formula 44330 (1 - (p/p0)^(1/5.255)) gives 3016.7 m here; its
  // rounded constants differ by well under a metre at this height.
  EXPECT_NEAR(altitude_m(69964.0), 3016.7, 0.6);
}

TEST(IsaAtmosphere, HeightAboveABaseRoundTrips) {
  for (const double base : {70000.0, 95000.0, 101325.0, 108000.0}) {
    for (const double h : {-5.0, 0.0, 0.3, 1.7, 5.1, 100.0}) {
      const double p = pressure_above_pa(base, h);
      EXPECT_NEAR(altitude_m(p) - altitude_m(base), h, 1e-7);
    }
    EXPECT_NEAR(pressure_above_pa(base, 0.0), base, 1e-8);
  }
}

TEST(IsaAtmosphere, GradientIsRhoG) {
  // Sea-level standard density 1.2250 kg/m^3.
  EXPECT_NEAR(pa_per_metre(101325.0), 1.2250 * 9.80665, 0.002);
  // Central difference of the pressure profile itself elsewhere.
  for (const double h : {-500.0, 300.0, 3000.0, 8000.0}) {
    const double p = pressure_pa(h);
    const double numeric = (pressure_pa(h - 0.5) - pressure_pa(h + 0.5)) / 1.0;
    EXPECT_NEAR(pa_per_metre(p), numeric, 1e-5 * numeric);
  }
}

}  // namespace
}  // namespace wimu::hostsim::isa
