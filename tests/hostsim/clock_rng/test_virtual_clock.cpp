#include "hostsim/virtual_clock.hpp"

#include <gtest/gtest.h>

namespace wimu::hostsim {
namespace {

TEST(VirtualClock, StartsWhereToldAndOnlyMovesForward) {
  VirtualClock clock(1000);
  EXPECT_EQ(clock.now_us(), 1000u);
  EXPECT_TRUE(clock.advance_to(5000));
  EXPECT_EQ(clock.now_us64(), 5000u);
  EXPECT_FALSE(clock.advance_to(4999));
  EXPECT_EQ(clock.now_us64(), 5000u);
  EXPECT_TRUE(clock.advance_to(5000));
  clock.advance_by(20);
  EXPECT_EQ(clock.now_us64(), 5020u);
  EXPECT_DOUBLE_EQ(clock.now_s(), 0.00502);
}

TEST(VirtualClock, ThirtyTwoBitViewWrapsLikeTheBoardTimer) {
  VirtualClock clock(0xFFFFFFF0ull);
  EXPECT_EQ(clock.now_us(), 0xFFFFFFF0u);
  clock.advance_by(0x20);
  EXPECT_EQ(clock.now_us(), 0x10u);
  EXPECT_EQ(clock.now_us64(), 0x100000010ull);
  // A deadline the application computed just before the wrap is reached after it.
  EXPECT_TRUE(bsp::time_reached(clock.now_us(), 0xFFFFFFF8u));
}

TEST(VirtualClock, UnwrapFindsTheNearest64BitInstant) {
  VirtualClock clock(0x1FFFFFF00ull);  // low word 0xFFFFFF00
  EXPECT_EQ(clock.unwrap(0x00000100u), 0x200000100ull);  // just after the wrap
  EXPECT_EQ(clock.unwrap(0xFFFFFE00u), 0x1FFFFFE00ull);  // just before now
  EXPECT_EQ(clock.unwrap(clock.now_us()), clock.now_us64());
  VirtualClock early(10);
  EXPECT_EQ(early.unwrap(0xFFFFFFF0u), 0u);  // would be before time zero: clamped
}

}  // namespace
}  // namespace wimu::hostsim
