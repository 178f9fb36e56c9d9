// The board's free-running microsecond time base. It wraps every 2^32 us (about 71.6 minutes),
// so deadlines are compared with time_reached(), which is right across the wrap as long as the
// two instants are less than 2^31 us (about 35 minutes) apart.
#pragma once

#include <cstdint>

namespace wimu::bsp {

class Clock {
 public:
  [[nodiscard]] virtual std::uint32_t now_us() const = 0;

 protected:
  Clock() = default;
  ~Clock() = default;
  Clock(const Clock&) = default;
  Clock& operator=(const Clock&) = default;
};

// True once `now_us` is at or past `deadline_us`, modulo 2^32.
[[nodiscard]] constexpr bool time_reached(std::uint32_t now_us, std::uint32_t deadline_us) {
  return static_cast<std::uint32_t>(now_us - deadline_us) < 0x80000000u;
}

// Signed distance from `from_us` to `to_us`, modulo 2^32 (negative when `to_us` is earlier).
[[nodiscard]] constexpr std::int32_t time_diff_us(std::uint32_t to_us, std::uint32_t from_us) {
  const std::uint32_t d = to_us - from_us;
  return d < 0x80000000u ? static_cast<std::int32_t>(d)
                         : -static_cast<std::int32_t>(~d) - 1;
}

}  // namespace wimu::bsp
