// The PC board's time base: a microsecond counter that moves only when the simulation says so,
// so a run is as fast as the CPU allows and exactly repeatable. It keeps 64-bit time (a run may
// last longer than the 71.6 minutes after which the board's 32-bit counter wraps) and answers
// bsp::Clock with the low 32 bits, wrapping exactly as the LPC1768's timer does.
#pragma once

#include <cstdint>

#include "bsp/clock.hpp"

namespace wimu::hostsim {

class VirtualClock final : public bsp::Clock {
 public:
  explicit VirtualClock(std::uint64_t start_us = 0) : now_us64_(start_us) {}

  [[nodiscard]] std::uint32_t now_us() const override {
    return static_cast<std::uint32_t>(now_us64_ & 0xFFFFFFFFu);
  }
  [[nodiscard]] std::uint64_t now_us64() const { return now_us64_; }
  [[nodiscard]] double now_s() const { return static_cast<double>(now_us64_) * 1e-6; }

  // Moves time forward to `t_us`; a target in the past is ignored (time never runs backwards).
  // Returns false for a target in the past.
  bool advance_to(std::uint64_t t_us);
  void advance_by(std::uint64_t dt_us) { now_us64_ += dt_us; }

  // The 64-bit instant of a 32-bit board time `t32_us` that lies within +-2^31 us of now (what
  // the application returns from run()).
  [[nodiscard]] std::uint64_t unwrap(std::uint32_t t32_us) const;

 private:
  std::uint64_t now_us64_;
};

}  // namespace wimu::hostsim
