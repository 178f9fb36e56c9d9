// Emulated time. Everything in the emulated board runs on one picosecond counter: a CPU cycle
// at 100 MHz is 10'000 ps, at the 4 MHz IRC 250'000 ps, and 2^64 ps is 213 days, so no
// peripheral needs its own rounding rules. Time moves only when the CPU executes instructions
// (see board.hpp for the cycles-per-instruction assumption) or when it sleeps in WFI, where it
// jumps to the next peripheral event.
#pragma once

#include <cstdint>

namespace wimu::lpc1768emu {

using Picoseconds = std::uint64_t;
inline constexpr Picoseconds kNever = ~Picoseconds{0};
inline constexpr Picoseconds kPsPerSecond = 1'000'000'000'000ull;
inline constexpr Picoseconds kPsPerMicrosecond = 1'000'000ull;

// `cycles` of a clock at `hz` as picoseconds (rounded down).
[[nodiscard]] constexpr Picoseconds cycles_to_ps(std::uint64_t cycles, std::uint64_t hz) {
  return static_cast<Picoseconds>(static_cast<unsigned __int128>(cycles) * kPsPerSecond / hz);
}

// Whole cycles of a clock at `hz` in `ps` (rounded down).
[[nodiscard]] constexpr std::uint64_t ps_to_cycles(Picoseconds ps, std::uint64_t hz) {
  return static_cast<std::uint64_t>(static_cast<unsigned __int128>(ps) * hz / kPsPerSecond);
}

[[nodiscard]] constexpr double ps_to_seconds(Picoseconds ps) {
  return static_cast<double>(ps) * 1e-12;
}

}  // namespace wimu::lpc1768emu
