// Masks every maskable interrupt for the lifetime of the object and restores the previous
// state (PRIMASK) afterwards, so locks nest. Used where the main loop and an interrupt handler
// share state that a single store cannot update (I2C transfer state, the UART transmit kick)
// and around IAP flash operations, during which code in flash must not run.
//
// On the host there are no interrupts: the lock counts its depth instead, so a test can check
// that an operation ran with interrupts masked (the simulated IAP flash asserts it).
#pragma once

#include <cstdint>

namespace wimu::bsp::lpc1768 {

#if defined(__arm__)
class InterruptLock {
 public:
  InterruptLock() {
    __asm volatile("mrs %0, primask\n\tcpsid i" : "=r"(saved_primask_)::"memory");
  }
  ~InterruptLock() { __asm volatile("msr primask, %0" ::"r"(saved_primask_) : "memory"); }
  InterruptLock(const InterruptLock&) = delete;
  InterruptLock& operator=(const InterruptLock&) = delete;

 private:
  std::uint32_t saved_primask_ = 0;
};
#else
class InterruptLock {
 public:
  InterruptLock() { ++depth_; }
  ~InterruptLock() { --depth_; }
  InterruptLock(const InterruptLock&) = delete;
  InterruptLock& operator=(const InterruptLock&) = delete;
  // Host only: how many locks are held right now (0 = "interrupts enabled").
  [[nodiscard]] static int depth() { return depth_; }

 private:
  static inline int depth_ = 0;
};
#endif

}  // namespace wimu::bsp::lpc1768
