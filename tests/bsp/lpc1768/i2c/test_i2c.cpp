// The I2C master against a simulated controller: the test writes the status code the
// hardware would present, calls the interrupt handler and checks what the driver wrote to
// I2DAT / I2CONSET / I2CONCLR, exactly as the sequence tables of UM10360 (tables 399, 400)
// prescribe. The bus lines for recovery are a simulated slave that holds SDA low.
#include <gtest/gtest.h>

#include <cstdint>

#include "bsp/lpc1768/drivers/i2c_master.hpp"
#include "bsp/lpc1768/drivers/i2c_timing.hpp"

namespace lpc = wimu::bsp::lpc1768;
namespace i2c = wimu::bsp::lpc1768::i2c;
using wimu::bsp::I2cStatus;
using wimu::bsp::I2cTransfer;

namespace {

class FakeClock final : public wimu::bsp::Clock {
 public:
  [[nodiscard]] std::uint32_t now_us() const override { return now; }
  std::uint32_t now = 0xFFFFFF00u;  // close to the wrap on purpose
};

// A slave that holds SDA low until it has seen `hold_clocks` SCL pulses (or for ever).
class FakeLines final : public lpc::I2cBusLines {
 public:
  void to_gpio() override { gpio = true; }
  void to_peripheral() override { gpio = false; ++returned_to_peripheral; }
  void drive_scl_low(bool low) override {
    if (scl_low && !low && !sda_low && (hold_clocks > 0 || hold_forever)) {  // a recovery clock
      ++pulses_while_held;
      if (!hold_forever) --hold_clocks;
    }
    scl_low = low;
  }
  void drive_sda_low(bool low) override {
    if (sda_low && !low && scl_high()) ++stops;  // SDA rises while SCL is high
    sda_low = low;
  }
  [[nodiscard]] bool scl_high() const override { return !scl_low && !scl_stuck; }
  [[nodiscard]] bool sda_high() const override {
    return !sda_low && hold_clocks == 0 && !hold_forever;
  }
  void wait_half_clock() override {}

  bool gpio = false;
  bool scl_low = false;
  bool sda_low = false;
  bool scl_stuck = false;
  bool hold_forever = false;
  int hold_clocks = 0;
  int pulses_while_held = 0;
  int stops = 0;
  int returned_to_peripheral = 0;
};

class I2cMasterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(bus.init(lpc::I2cMasterConfig{25'000'000, 400'000, 1000, 100}));
    regs.conset = 0;
    regs.conclr = 0;
  }
  // The controller presents `code` with SI set; the driver handles one interrupt.
  void step(std::uint32_t code) {
    regs.conset = 0;
    regs.conclr = 0;
    regs.stat = code;
    bus.on_interrupt();
  }
  bool cleared(std::uint32_t bits) const { return (regs.conclr & bits) == bits; }
  bool set(std::uint32_t bits) const { return (regs.conset & bits) == bits; }

  lpc::I2cRegisters regs{};
  FakeClock clock;
  FakeLines lines;
  lpc::I2cMaster bus{regs, clock, lines};
};

}  // namespace

TEST_F(I2cMasterTest, InitProgramsSclForAtMost400kHzAndEnables) {
  EXPECT_EQ(regs.sclh + regs.scll, 63u);  // ceil(25 MHz / 400 kHz)
  EXPECT_EQ(bus.counters().recoveries, 1u);
  EXPECT_EQ(lines.returned_to_peripheral, 1);
}

TEST_F(I2cMasterTest, WriteSequence) {
  const std::uint8_t data[2] = {0xF4, 0x2E};
  I2cTransfer t;
  t.address7 = 0x77;
  t.write_data = data;
  t.write_length = 2;
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  EXPECT_TRUE(set(i2c::kSta));
  step(i2c::kStartSent);
  EXPECT_EQ(regs.dat, 0xEEu);  // SLA+W
  EXPECT_TRUE(cleared(i2c::kSi | i2c::kSta));
  step(i2c::kAddressWriteAck);
  EXPECT_EQ(regs.dat, 0xF4u);
  EXPECT_TRUE(cleared(i2c::kSi));
  step(i2c::kDataWriteAck);
  EXPECT_EQ(regs.dat, 0x2Eu);
  EXPECT_EQ(bus.status(), I2cStatus::pending);
  step(i2c::kDataWriteAck);
  EXPECT_TRUE(set(i2c::kSto));
  EXPECT_TRUE(cleared(i2c::kSi));
  EXPECT_EQ(bus.status(), I2cStatus::ok);
  EXPECT_EQ(bus.counters().transfers, 1u);
}

TEST_F(I2cMasterTest, WriteThenRepeatedStartRead) {
  const std::uint8_t reg = 0xF6;
  std::uint8_t out[2] = {0, 0};
  I2cTransfer t{0x77, &reg, 1, out, 2};
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  step(i2c::kStartSent);
  EXPECT_EQ(regs.dat, 0xEEu);
  step(i2c::kAddressWriteAck);
  EXPECT_EQ(regs.dat, 0xF6u);
  step(i2c::kDataWriteAck);
  EXPECT_TRUE(set(i2c::kSta));  // repeated START, no STOP
  EXPECT_FALSE(set(i2c::kSto));
  EXPECT_TRUE(cleared(i2c::kSi));
  step(i2c::kRepeatedStartSent);
  EXPECT_EQ(regs.dat, 0xEFu);  // SLA+R
  EXPECT_TRUE(cleared(i2c::kSi | i2c::kSta));
  step(i2c::kAddressReadAck);
  EXPECT_TRUE(set(i2c::kAa));  // two bytes: ACK the first
  regs.dat = 0x5A;
  step(i2c::kDataReadAck);
  EXPECT_EQ(out[0], 0x5A);
  EXPECT_TRUE(cleared(i2c::kAa | i2c::kSi));  // NACK the last
  regs.dat = 0xA5;
  step(i2c::kDataReadNack);
  EXPECT_EQ(out[1], 0xA5);
  EXPECT_TRUE(set(i2c::kSto));
  EXPECT_EQ(bus.status(), I2cStatus::ok);
}

TEST_F(I2cMasterTest, ReadOnlySingleByteIsNacked) {
  std::uint8_t out = 0;
  I2cTransfer t{0x77, nullptr, 0, &out, 1};
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  step(i2c::kStartSent);
  EXPECT_EQ(regs.dat, 0xEFu);
  step(i2c::kAddressReadAck);
  EXPECT_TRUE(cleared(i2c::kAa | i2c::kSi));
  regs.dat = 0x55;
  step(i2c::kDataReadNack);
  EXPECT_EQ(out, 0x55);
  EXPECT_EQ(bus.status(), I2cStatus::ok);
}

TEST_F(I2cMasterTest, ZeroLengthProbeSendsAddressThenStop) {
  I2cTransfer t{0x29, nullptr, 0, nullptr, 0};
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  step(i2c::kStartSent);
  EXPECT_EQ(regs.dat, 0x52u);
  step(i2c::kAddressWriteAck);
  EXPECT_TRUE(set(i2c::kSto));
  EXPECT_EQ(bus.status(), I2cStatus::ok);
}

TEST_F(I2cMasterTest, NackAtAddressWrite) {
  const std::uint8_t reg = 0xD0;
  I2cTransfer t{0x77, &reg, 1, nullptr, 0};
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  step(i2c::kStartSent);
  step(i2c::kAddressWriteNack);
  EXPECT_TRUE(set(i2c::kSto));
  EXPECT_EQ(bus.status(), I2cStatus::address_nack);
  EXPECT_EQ(bus.counters().address_nacks, 1u);
}

TEST_F(I2cMasterTest, NackAtAddressRead) {
  const std::uint8_t reg = 0xD0;
  std::uint8_t out = 0;
  I2cTransfer t{0x77, &reg, 1, &out, 1};
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  step(i2c::kStartSent);
  step(i2c::kAddressWriteAck);
  step(i2c::kDataWriteAck);
  step(i2c::kRepeatedStartSent);
  step(i2c::kAddressReadNack);
  EXPECT_TRUE(set(i2c::kSto));
  EXPECT_EQ(bus.status(), I2cStatus::address_nack);
}

TEST_F(I2cMasterTest, NackAtData) {
  const std::uint8_t data[3] = {1, 2, 3};
  I2cTransfer t{0x77, data, 3, nullptr, 0};
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  step(i2c::kStartSent);
  step(i2c::kAddressWriteAck);
  step(i2c::kDataWriteNack);
  EXPECT_TRUE(set(i2c::kSto));
  EXPECT_EQ(bus.status(), I2cStatus::data_nack);
  EXPECT_EQ(bus.counters().data_nacks, 1u);
}

TEST_F(I2cMasterTest, ArbitrationLossReleasesTheBusWithoutStop) {
  const std::uint8_t data = 1;
  I2cTransfer t{0x77, &data, 1, nullptr, 0};
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  step(i2c::kStartSent);
  step(i2c::kArbitrationLost);
  EXPECT_EQ(regs.conset, 0u);
  EXPECT_TRUE(cleared(i2c::kSi | i2c::kSta));
  EXPECT_EQ(bus.status(), I2cStatus::arbitration_lost);
  EXPECT_EQ(bus.counters().arbitration_lost, 1u);
}

TEST_F(I2cMasterTest, BusyWhileRunningAndInvalidRequestsRefused) {
  const std::uint8_t data = 1;
  I2cTransfer t{0x77, &data, 1, nullptr, 0};
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  EXPECT_EQ(bus.start(t), I2cStatus::busy);
  bus.abort();
  EXPECT_EQ(bus.counters().aborts, 1u);
  EXPECT_EQ(bus.status(), I2cStatus::timeout);

  regs.conset = 0;
  I2cTransfer bad{0x77, nullptr, 2, nullptr, 0};
  EXPECT_EQ(bus.start(bad), I2cStatus::bus_error);
  EXPECT_EQ(bus.counters().invalid_requests, 1u);
  I2cTransfer bad_address{0x80, &data, 1, nullptr, 0};
  EXPECT_EQ(bus.start(bad_address), I2cStatus::bus_error);
  EXPECT_EQ(regs.conset & i2c::kSta, 0u);  // nothing reached the bus
}

TEST_F(I2cMasterTest, TimeoutAcrossClockWrapThenStuckBusRecovery) {
  const std::uint8_t reg = 0xF6;
  std::uint8_t out[3] = {};
  I2cTransfer t{0x77, &reg, 1, out, 3};
  const std::uint32_t t0 = clock.now;
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  step(i2c::kStartSent);
  // Deadline = 1000 + 100 * (1 + 3 + 2) = 1600 us after start, past the 2^32 wrap.
  clock.now = t0 + 1599u;
  EXPECT_EQ(bus.status(), I2cStatus::pending);
  clock.now = t0 + 1600u;
  EXPECT_EQ(bus.status(), I2cStatus::timeout);
  EXPECT_EQ(regs.conclr & i2c::kEn, i2c::kEn);  // controller taken off the bus
  EXPECT_EQ(bus.counters().timeouts, 1u);

  // A late interrupt of the dead transfer only releases the bus.
  step(i2c::kAddressWriteAck);
  EXPECT_TRUE(set(i2c::kSto));
  EXPECT_EQ(bus.status(), I2cStatus::timeout);

  // The slave still holds SDA; it lets go after 3 clocks. The next start recovers first.
  lines.hold_clocks = 3;
  lines.stops = 0;
  regs.conset = 0;
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  EXPECT_EQ(lines.pulses_while_held, 3);
  EXPECT_EQ(lines.stops, 1);
  EXPECT_FALSE(lines.gpio);
  EXPECT_EQ(regs.conset & (i2c::kEn | i2c::kSta), i2c::kEn | i2c::kSta);
  EXPECT_EQ(bus.counters().recoveries, 2u);
  EXPECT_EQ(bus.counters().recovery_failures, 0u);
}

TEST_F(I2cMasterTest, BusHeldForEverIsABusErrorAfterNineClocks) {
  const std::uint8_t data = 1;
  I2cTransfer t{0x77, &data, 1, nullptr, 0};
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  step(i2c::kBusError);  // illegal START/STOP seen
  EXPECT_TRUE(set(i2c::kSto));
  EXPECT_EQ(bus.status(), I2cStatus::bus_error);
  lines.hold_forever = true;
  lines.pulses_while_held = 0;
  EXPECT_EQ(bus.start(t), I2cStatus::bus_error);
  EXPECT_EQ(lines.pulses_while_held, 9);
  EXPECT_EQ(bus.counters().recovery_failures, 1u);
  // Once the slave lets go, the next start recovers and runs.
  lines.hold_forever = false;
  EXPECT_EQ(bus.start(t), I2cStatus::pending);
}

TEST_F(I2cMasterTest, UnexpectedStatusCodesAreBusErrors) {
  std::uint8_t out[1] = {};
  I2cTransfer t{0x77, nullptr, 0, out, 1};
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  step(i2c::kStartSent);
  step(i2c::kAddressReadAck);
  step(0x60);  // own slave address received: not a master state
  EXPECT_EQ(bus.status(), I2cStatus::bus_error);
  // A read that gets more data than asked for also ends in bus_error.
  ASSERT_EQ(bus.start(t), I2cStatus::pending);
  step(i2c::kStartSent);
  step(i2c::kAddressReadAck);
  step(i2c::kDataReadAck);  // ACK on the last byte: we asked for NACK
  EXPECT_EQ(bus.status(), I2cStatus::bus_error);
}

TEST(I2cBusRecovery, SclHeldLowCannotBeClocked) {
  FakeLines lines;
  lines.scl_stuck = true;
  const lpc::I2cRecoveryReport r = lpc::recover_i2c_bus(lines);
  EXPECT_EQ(r.result, lpc::I2cRecoveryResult::scl_stuck);
  EXPECT_EQ(r.clocks, 0);
  EXPECT_FALSE(lines.gpio);
}

TEST(I2cBusRecovery, FreeBusGetsOnlyAStop) {
  FakeLines lines;
  const lpc::I2cRecoveryReport r = lpc::recover_i2c_bus(lines);
  EXPECT_EQ(r.result, lpc::I2cRecoveryResult::bus_free);
  EXPECT_EQ(r.clocks, 0);
  EXPECT_EQ(lines.stops, 1);
}

TEST(I2cSclTiming, MeetsSpecMinimaAndNeverExceedsTheRate) {
  for (const std::uint32_t pclk : {12'500'000u, 25'000'000u, 50'000'000u, 100'000'000u}) {
    for (const std::uint32_t rate : {100'000u, 400'000u}) {
      const lpc::I2cSclTiming t = lpc::compute_i2c_scl(pclk, rate);
      ASSERT_TRUE(t.ok);
      const double low_s = t.low_cycles / double(pclk);
      const double high_s = t.high_cycles / double(pclk);
      const double f = 1.0 / (low_s + high_s);
      EXPECT_LE(f, rate + 1e-6) << pclk << " " << rate;
      EXPECT_GE(f, 0.95 * rate) << pclk << " " << rate;
      EXPECT_GE(low_s, rate > 100'000u ? 1.3e-6 : 4.7e-6);
      EXPECT_GE(high_s, rate > 100'000u ? 0.6e-6 : 4.0e-6);
      EXPECT_GE(t.low_cycles, 4u);
      EXPECT_GE(t.high_cycles, 4u);
    }
  }
  EXPECT_FALSE(lpc::compute_i2c_scl(25'000'000, 0).ok);
  EXPECT_FALSE(lpc::compute_i2c_scl(100'000'000, 10).ok);  // needs > 16-bit counts
}
