#include "hostsim/sim_i2c_bus.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace wimu::hostsim {
namespace {

class Echo final : public SimI2cDevice {
 public:
  bsp::I2cStatus on_transfer(const std::uint8_t* w, std::uint8_t wl, std::uint8_t* r,
                             std::uint8_t rl) override {
    written.assign(w, w + wl);
    for (std::uint8_t i = 0; i < rl; ++i) r[i] = static_cast<std::uint8_t>(0xA0 + i);
    return refuse ? bsp::I2cStatus::data_nack : bsp::I2cStatus::ok;
  }
  std::vector<std::uint8_t> written;
  bool refuse = false;
};

TEST(SimI2cBus, RoutesBySevenBitAddressAndCompletesSynchronously) {
  VirtualClock clock;
  SimI2cBus bus(clock);
  Echo a;
  Echo b;
  ASSERT_TRUE(bus.attach(0x10, a));
  ASSERT_TRUE(bus.attach(0x77, b));
  EXPECT_FALSE(bus.attach(0x77, a));
  EXPECT_FALSE(bus.attach(0x80, a));
  const std::uint8_t w[2] = {1, 2};
  std::uint8_t r[3] = {};
  bsp::I2cTransfer t;
  t.address7 = 0x77;
  t.write_data = w;
  t.write_length = 2;
  t.read_data = r;
  t.read_length = 3;
  EXPECT_EQ(bus.start(t), bsp::I2cStatus::ok);
  EXPECT_EQ(bus.status(), bsp::I2cStatus::ok);
  EXPECT_EQ(b.written, (std::vector<std::uint8_t>{1, 2}));
  EXPECT_TRUE(a.written.empty());
  EXPECT_EQ(r[2], 0xA2);
  t.address7 = 0x11;
  EXPECT_EQ(bus.start(t), bsp::I2cStatus::address_nack);
  EXPECT_EQ(bus.status(), bsp::I2cStatus::address_nack);
  b.refuse = true;
  t.address7 = 0x77;
  EXPECT_EQ(bus.start(t), bsp::I2cStatus::data_nack);
  t.write_data = nullptr;
  EXPECT_EQ(bus.start(t), bsp::I2cStatus::bus_error);
  EXPECT_EQ(bus.counters().transfers, 4u);
  EXPECT_EQ(bus.counters().completed, 1u);
  EXPECT_EQ(bus.counters().address_nacks, 1u);
  EXPECT_EQ(bus.counters().malformed, 1u);
}

}  // namespace
}  // namespace wimu::hostsim
