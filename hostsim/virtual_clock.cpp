#include "hostsim/virtual_clock.hpp"

namespace wimu::hostsim {

bool VirtualClock::advance_to(std::uint64_t t_us) {
  if (t_us < now_us64_) return false;
  now_us64_ = t_us;
  return true;
}

std::uint64_t VirtualClock::unwrap(std::uint32_t t32_us) const {
  const std::int64_t diff = bsp::time_diff_us(t32_us, now_us());
  const std::int64_t now = static_cast<std::int64_t>(now_us64_);
  const std::int64_t t = now + diff;
  return t < 0 ? 0u : static_cast<std::uint64_t>(t);
}

}  // namespace wimu::hostsim
