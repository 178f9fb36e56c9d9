#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "hostsim/sim_flash.hpp"

namespace wimu::hostsim {
namespace {

TEST(SimFlash, StartsErasedAndReportsGeometry) {
  SimFlash flash({1024, 3, 64});
  EXPECT_EQ(flash.size_bytes(), 3072u);
  EXPECT_EQ(flash.sector_size_bytes(), 1024u);
  EXPECT_EQ(flash.program_unit_bytes(), 64u);
  for (const std::uint8_t b : flash.contents()) ASSERT_EQ(b, 0xFF);
}

TEST(SimFlash, ProgramOnlyWholeErasedUnits) {
  SimFlash flash({1024, 2, 64});
  std::vector<std::uint8_t> unit(64, 0x5A);
  EXPECT_TRUE(flash.program(64, unit.data(), 64));
  EXPECT_EQ(flash.contents()[64], 0x5A);
  EXPECT_FALSE(flash.program(64, unit.data(), 64));     // not erased
  EXPECT_FALSE(flash.program(32, unit.data(), 64));     // misaligned offset
  EXPECT_FALSE(flash.program(128, unit.data(), 32));    // partial unit
  EXPECT_FALSE(flash.program(2048, unit.data(), 64));   // out of bounds
  EXPECT_FALSE(flash.erase_sector(100));                // not sector-aligned
  EXPECT_EQ(flash.counters().refused, 5u);
  EXPECT_EQ(flash.contents()[128], 0xFF);
  EXPECT_TRUE(flash.erase_sector(0));
  EXPECT_EQ(flash.contents()[64], 0xFF);
  EXPECT_TRUE(flash.program(64, unit.data(), 64));
  std::uint8_t back[64];
  EXPECT_TRUE(flash.read(64, back, 64));
  EXPECT_EQ(back[63], 0x5A);
  EXPECT_FALSE(flash.read(2040, back, 64));
}

TEST(SimFlash, CleanCutStopsAfterExactlyNBytes) {
  SimFlash flash({256, 2, 16});
  std::vector<std::uint8_t> data(32, 0x00);
  flash.cut_power_after(20);
  EXPECT_FALSE(flash.program(0, data.data(), 32));
  EXPECT_FALSE(flash.powered());
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(flash.contents()[i], 0x00) << i;
  for (std::size_t i = 20; i < 32; ++i) EXPECT_EQ(flash.contents()[i], 0xFF) << i;
  std::uint8_t b;
  EXPECT_FALSE(flash.read(0, &b, 1));  // no power, nothing works
  EXPECT_FALSE(flash.erase_sector(0));
  flash.restore_power();
  EXPECT_TRUE(flash.read(0, &b, 1));
  EXPECT_EQ(flash.counters().power_cuts, 1u);
}

TEST(SimFlash, TornCutMixesTheInterruptedByte) {
  SimFlash flash({256, 2, 16});
  std::vector<std::uint8_t> data(16, 0x00);
  flash.cut_power_after(3, CutEffect::torn);
  EXPECT_FALSE(flash.program(16, data.data(), 16));
  EXPECT_EQ(flash.contents()[16 + 2], 0x00);
  EXPECT_EQ(flash.contents()[16 + 3], 0xAA);  // even bits programmed, odd still erased
  EXPECT_EQ(flash.contents()[16 + 4], 0xFF);
  flash.restore_power();
  // An erase cut the same way leaves the sector partly erased.
  flash.cut_power_after(18, CutEffect::torn);
  EXPECT_FALSE(flash.erase_sector(0));
  EXPECT_EQ(flash.contents()[16 + 1], 0xFF);
  EXPECT_EQ(flash.contents()[16 + 2], 0x55);
  EXPECT_EQ(flash.contents()[16 + 3], 0xAA);
}

TEST(SimFlash, CountsBytesWritten) {
  SimFlash flash({256, 2, 16});
  std::vector<std::uint8_t> data(16, 0x12);
  EXPECT_TRUE(flash.erase_sector(256));
  EXPECT_TRUE(flash.program(256, data.data(), 16));
  EXPECT_EQ(flash.bytes_written(), 256u + 16u);
}

TEST(SimFlash, WithAClockEraseAndProgramStallItForTheDatasheetTimes) {
  SimFlash flash;
  std::vector<std::uint8_t> unit(256, 0x5A);
  EXPECT_TRUE(flash.erase_sector(0));  // no clock: no stall
  EXPECT_EQ(flash.stalled_us(), 0u);
  VirtualClock clock(1000);
  flash.attach_clock(&clock);
  EXPECT_TRUE(flash.erase_sector(4096));
  EXPECT_EQ(clock.now_us64(), 1000u + 105000u);  // t_er, 105 ms maximum
  EXPECT_TRUE(flash.program(4096, unit.data(), unit.size()));
  EXPECT_EQ(clock.now_us64(), 1000u + 105000u + 1050u);  // t_prog per 256 bytes, maximum
  EXPECT_EQ(flash.stalled_us(), 106050u);
  // A refused operation does nothing, so it takes no time.
  EXPECT_FALSE(flash.program(4096, unit.data(), unit.size()));
  EXPECT_EQ(flash.stalled_us(), 106050u);
}

}  // namespace
}  // namespace wimu::hostsim
