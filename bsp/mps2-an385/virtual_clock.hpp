// A clock that only moves when told to. The recorded-data run on QEMU advances it straight to
// each instant the application asks to be woken at, so a 60 s trace runs as fast as the
// emulator executes it and every run sees exactly the same instants (QEMU's wall-clock timing
// is not what this board is for; the instruction stream is).
#pragma once

#include <cstdint>

#include "bsp/clock.hpp"

namespace wimu::bsp::mps2 {

class VirtualClock final : public Clock {
 public:
  explicit VirtualClock(std::uint32_t start_us = 0) : now_us_(start_us) {}
  [[nodiscard]] std::uint32_t now_us() const override { return now_us_; }
  // Moves to `instant_us` if it lies ahead (modulo 2^32); a past instant leaves time alone.
  void advance_to(std::uint32_t instant_us) {
    if (time_diff_us(instant_us, now_us_) > 0) {
      now_us_ = instant_us;
    }
  }

 private:
  std::uint32_t now_us_;
};

}  // namespace wimu::bsp::mps2
