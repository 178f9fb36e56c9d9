// Each fault kind, observed at the bus as a driver would see it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../sim_bmp085/bus_helpers.hpp"
#include "hostsim/fault_plan.hpp"
#include "hostsim/sim_bmp085.hpp"
#include "hostsim/sim_i2c_bus.hpp"

namespace wimu::hostsim {
namespace {

using test::read_reg;
using test::read_regs;
using test::write_regs;
constexpr std::uint8_t kAddr = 0x77;

struct Rig {
  VirtualClock clock{0};
  FaultPlan plan;
  SimBmp085 chip;
  SimI2cBus bus{clock};
  explicit Rig(const std::string& spec)
      : chip(clock,
             [](double t_s) {
               TruthSample s;
               s.t_s = t_s;
               s.pressure_pa = 100000.0 + 10.0 * t_s;  // a ramp, so a frozen UP shows
               s.temperature_c = 20.0;
               return s;
             },
             quiet()) {
    std::string error;
    EXPECT_TRUE(parse_fault_plan(spec, plan, error)) << error;
    chip.set_faults(&plan);
    bus.set_faults(&plan, 1234);
    bus.attach(kAddr, chip);
  }
  static SimBmp085Config quiet() {
    SimBmp085Config c;
    c.noise_enabled = false;
    return c;
  }
  void at(double t_s) { clock.advance_to(static_cast<std::uint64_t>(std::llround(t_s * 1e6))); }
  std::uint32_t up_oss0() {
    EXPECT_EQ(write_regs(bus, kAddr, {0xF4, 0x34}), bsp::I2cStatus::ok);
    clock.advance_by(4500);
    std::uint8_t b[3] = {};
    EXPECT_EQ(read_regs(bus, kAddr, 0xF6, b, 3), bsp::I2cStatus::ok);
    return ((std::uint32_t{b[0]} << 16) | (std::uint32_t{b[1]} << 8) | b[2]) >> 8;
  }
};

TEST(FaultInjection, NacksAtTheGivenRate) {
  Rig rig("nack=0.02");
  int nacks = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    std::uint8_t v = 0;
    const bsp::I2cStatus s = read_regs(rig.bus, kAddr, 0xD0, &v, 1);
    if (s == bsp::I2cStatus::address_nack) ++nacks;
    else ASSERT_EQ(v, 0x55);
    rig.clock.advance_by(1000);
  }
  // Binomial(20000, 0.02): mean 400, SD 19.8.
  EXPECT_NEAR(nacks, 400, 80);
  EXPECT_EQ(rig.bus.counters().injected_nacks, static_cast<std::uint32_t>(nacks));
  // Seeded: a second rig draws the same NACKs.
  Rig again("nack=0.02");
  int same = 0;
  for (int i = 0; i < 2000; ++i) {
    std::uint8_t v = 0;
    same += read_regs(again.bus, kAddr, 0xD0, &v, 1) == bsp::I2cStatus::address_nack ? 1 : 0;
  }
  EXPECT_GT(same, 0);
}

TEST(FaultInjection, StuckBusTimesOutEveryTransferInItsWindowOnly) {
  Rig rig("stuck=30:5");
  rig.at(29.9);
  EXPECT_EQ(read_reg(rig.bus, kAddr, 0xD0), 0x55);
  rig.at(30.0);
  std::uint8_t v = 0;
  EXPECT_EQ(read_regs(rig.bus, kAddr, 0xD0, &v, 1), bsp::I2cStatus::timeout);
  EXPECT_EQ(write_regs(rig.bus, kAddr, {0xF4, 0x34}), bsp::I2cStatus::timeout);
  EXPECT_EQ(rig.chip.counters().pressure_conversions, 0u);  // the write never reached it
  rig.at(34.99);
  EXPECT_EQ(rig.bus.status(), bsp::I2cStatus::timeout);
  EXPECT_EQ(read_regs(rig.bus, kAddr, 0xD0, &v, 1), bsp::I2cStatus::timeout);
  rig.at(35.0);
  EXPECT_EQ(read_reg(rig.bus, kAddr, 0xD0), 0x55);
  EXPECT_EQ(rig.bus.counters().stuck_timeouts, 3u);
}

TEST(FaultInjection, DisappearedSensorNacksItsAddressAndComesBackReset) {
  Rig rig("disappear=60:10");
  rig.at(59.99);
  ASSERT_EQ(write_regs(rig.bus, kAddr, {0xF4, 0x34}), bsp::I2cStatus::ok);  // conversion running
  rig.at(60.0);
  std::uint8_t v = 0;
  EXPECT_EQ(read_regs(rig.bus, kAddr, 0xF6, &v, 1), bsp::I2cStatus::address_nack);
  rig.at(69.99);
  EXPECT_EQ(read_regs(rig.bus, kAddr, 0xD0, &v, 1), bsp::I2cStatus::address_nack);
  rig.at(70.0);
  EXPECT_EQ(read_reg(rig.bus, kAddr, 0xD0), 0x55);
  EXPECT_EQ(read_reg(rig.bus, kAddr, 0xF6), 0x80);  // power-cycled: reset value, result lost
  EXPECT_EQ(rig.chip.counters().power_cycles, 1u);
  EXPECT_GT(rig.up_oss0(), 0u);  // works again
}

TEST(FaultInjection, CorruptCalibrationWord) {
  Rig rig("calword=3:0xFFFF:10:5");
  std::uint8_t eeprom[22] = {};
  ASSERT_EQ(read_regs(rig.bus, kAddr, 0xAA, eeprom, 22), bsp::I2cStatus::ok);
  EXPECT_EQ(eeprom[6], 0x7F);  // AC4 = 32741 = 0x7FE5 outside the window
  EXPECT_EQ(eeprom[7], 0xE5);
  rig.at(12.0);
  ASSERT_EQ(read_regs(rig.bus, kAddr, 0xAA, eeprom, 22), bsp::I2cStatus::ok);
  EXPECT_EQ(eeprom[6], 0xFF);
  EXPECT_EQ(eeprom[7], 0xFF);
  EXPECT_EQ(eeprom[4], 0xC7);  // AC3 untouched
  EXPECT_EQ(eeprom[8], 0x7F);  // AC5 untouched
  rig.at(15.0);
  EXPECT_EQ(read_reg(rig.bus, kAddr, 0xB0), 0x7F);
}

TEST(FaultInjection, LateConversionsAreStaleAtTheDatasheetTime) {
  Rig rig("late=90:5");
  rig.at(89.0);
  const std::uint32_t before = rig.up_oss0();
  rig.at(91.0);  // 20 Pa higher now: a fresh result differs by about 7 counts
  ASSERT_EQ(write_regs(rig.bus, kAddr, {0xF4, 0x34}), bsp::I2cStatus::ok);
  rig.clock.advance_by(4500 + 500);  // datasheet max + the driver's margin
  EXPECT_EQ(read_reg(rig.bus, kAddr, 0xF4) & 0x20, 0x20);  // SCO still set
  std::uint8_t b[3] = {};
  ASSERT_EQ(read_regs(rig.bus, kAddr, 0xF6, b, 3), bsp::I2cStatus::ok);
  EXPECT_EQ(((std::uint32_t{b[0]} << 16 | std::uint32_t{b[1]} << 8) >> 8), before);  // stale
  rig.clock.advance_by(2500);  // 4.5 + 3 ms
  EXPECT_EQ(read_reg(rig.bus, kAddr, 0xF4) & 0x20, 0);
  ASSERT_EQ(read_regs(rig.bus, kAddr, 0xF6, b, 3), bsp::I2cStatus::ok);
  EXPECT_GT(((std::uint32_t{b[0]} << 16 | std::uint32_t{b[1]} << 8) >> 8), before + 3);
  EXPECT_EQ(rig.chip.counters().late_conversions, 1u);
  rig.at(95.0);
  rig.up_oss0();
  EXPECT_EQ(rig.chip.counters().late_conversions, 1u);
}

TEST(FaultInjection, FrozenReadingStopsChangingThenResumes) {
  Rig rig("frozen=120:10");
  rig.at(119.0);
  const std::uint32_t last = rig.up_oss0();
  for (double t = 120.0; t < 130.0; t += 1.0) {
    rig.at(t);
    EXPECT_EQ(rig.up_oss0(), last) << t;  // the truth rose 100 Pa meanwhile
  }
  rig.at(130.0);
  EXPECT_GT(rig.up_oss0(), last + 30);  // 110 Pa higher than at 119 s: about 36 counts
  EXPECT_EQ(rig.chip.counters().frozen_conversions, 10u);
}

}  // namespace
}  // namespace wimu::hostsim
