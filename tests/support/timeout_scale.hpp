// Wall-clock bounds in tests scale with how slow the machine is. A test waits for a readiness
// signal (data arrived, a file appeared), never for a fixed delay; the bound on that wait is
// only there to turn a hang into a failure, and WIMU_TEST_TIMEOUT_SCALE (a positive number,
// default 1) multiplies it, so a loaded or emulated machine (the SocketCAN VM sets it from
// its measured slowness) meets the same test.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace wimu::test {

// The factor from WIMU_TEST_TIMEOUT_SCALE. Throws std::invalid_argument naming the value when
// it is not a number in (0, 1000]: a typo must not silently shrink or drop every bound.
inline double timeout_scale() {
  const char* text = std::getenv("WIMU_TEST_TIMEOUT_SCALE");
  if (text == nullptr || *text == '\0') return 1.0;
  char* end = nullptr;
  const double scale = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(scale) || !(scale > 0.0) || scale > 1000.0) {
    throw std::invalid_argument(std::string("WIMU_TEST_TIMEOUT_SCALE='") + text +
                                "' is not a number in (0, 1000]");
  }
  return scale;
}

// `bound_ms` on a machine of normal speed, scaled.
inline std::chrono::milliseconds scaled_bound(std::chrono::milliseconds bound_ms) {
  return std::chrono::milliseconds(
      std::llround(static_cast<double>(bound_ms.count()) * timeout_scale()));
}

}  // namespace wimu::test
