// The Cortex-M3 system control space at 0xE000E000 (ARMv7-M ARM B3.2-B3.4; UM10360 chapter 6
// for the LPC17xx's 35 interrupts and 32 priority levels): the NVIC (ISER, ICER, ISPR, ICPR,
// IABR, IPR, STIR), the SCB (CPUID, ICSR, VTOR, AIRCR with SYSRESETREQ, SCR, CCR, SHPR1-3,
// SHCSR, CFSR, HFSR, MMFAR, BFAR) and SysTick (system_tick.hpp).
//
// Exception state lives here: pending, enabled, active, priorities. The core model (board.cpp)
// asks which exception to take, stacks the frame and tells this block when one starts and
// ends. Interrupt lines from the peripherals are levels: an asserted line keeps its interrupt
// pending, so it pends again after its handler returns if the source still requests it.
#pragma once

#include <array>
#include <cstdint>

#include "bsp/lpc1768/emulator/peripheral.hpp"
#include "bsp/lpc1768/emulator/system_tick.hpp"

namespace wimu::lpc1768emu {

namespace exception {
inline constexpr int kNmi = 2;
inline constexpr int kHardFault = 3;
inline constexpr int kMemManage = 4;
inline constexpr int kBusFault = 5;
inline constexpr int kUsageFault = 6;
inline constexpr int kSvCall = 11;
inline constexpr int kPendSv = 14;
inline constexpr int kSysTick = 15;
inline constexpr int kFirstIrq = 16;
inline constexpr int kIrqCount = 35;  // UM10360 table 50
inline constexpr int kCount = kFirstIrq + kIrqCount;
}  // namespace exception

class NestedInterrupts final : public Peripheral {
 public:
  static constexpr std::uint32_t kBase = 0xE000E000u;
  static constexpr int kNoException = 0;
  // Lower than any priority an exception can have: thread mode without masking.
  static constexpr int kThreadPriority = 256;

  explicit NestedInterrupts(ChipContext& chip) : chip_(chip), tick_(chip) { reset(); }

  [[nodiscard]] const char* name() const override { return "SCS"; }
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;
  void write_byte(std::uint32_t offset, std::uint8_t value);  // IPR and SHPR are byte-accessible
  void reset() override;
  [[nodiscard]] Picoseconds next_event_ps() const override { return tick_.next_event_ps(); }
  void advance_to(Picoseconds now_ps) override;
  void on_clock_change() override { tick_.on_clock_change(); }

  void set_irq_line(int irq, bool asserted);
  void set_pending(int exception_number);
  // The pending, enabled exception of highest priority that would preempt at
  // `execution_priority`, or kNoException.
  [[nodiscard]] int takeable(int execution_priority) const;
  // Execution priority: the active exceptions' and PRIMASK's (ARMv7-M B1.5.4).
  [[nodiscard]] int execution_priority(bool primask) const;
  [[nodiscard]] int priority_of(int exception_number) const;
  [[nodiscard]] bool enabled(int exception_number) const;
  void activate(int exception_number);
  // False when `exception_number` is not the innermost active one (an illegal return).
  bool deactivate(int exception_number);
  [[nodiscard]] int active_depth() const { return depth_; }
  [[nodiscard]] int current_exception() const { return depth_ > 0 ? active_[static_cast<std::size_t>(depth_ - 1)] : 0; }
  [[nodiscard]] std::uint32_t vtor() const { return vtor_; }
  // A fault the core raises: syndrome bits into CFSR (and BFAR when `bfar_valid`).
  void record_fault(std::uint32_t cfsr_bits, std::uint32_t bfar);
  void record_forced_hard_fault() { hfsr_ |= 1u << 30; }
  [[nodiscard]] bool sleep_deep() const { return (scr_ & 4u) != 0; }

 private:
  [[nodiscard]] int group_priority(int raw) const;

  ChipContext& chip_;
  SystemTick tick_;
  std::array<bool, exception::kCount> pending_{};
  std::array<bool, exception::kCount> line_{};
  std::array<bool, exception::kCount> is_active_{};
  std::array<std::uint8_t, exception::kCount> priority_{};  // raw 8-bit fields
  std::uint64_t irq_enabled_ = 0;
  std::array<int, exception::kCount> active_{};
  int depth_ = 0;
  std::uint32_t vtor_ = 0;
  std::uint32_t aircr_prigroup_ = 0;
  std::uint32_t scr_ = 0;
  std::uint32_t ccr_ = 0;
  std::uint32_t shcsr_enables_ = 0;
  std::uint32_t cfsr_ = 0;
  std::uint32_t hfsr_ = 0;
  std::uint32_t mmfar_ = 0;
  std::uint32_t bfar_ = 0;
};

}  // namespace wimu::lpc1768emu
