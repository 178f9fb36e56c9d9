// HardFault, MemManage, BusFault and UsageFault: record where the fault happened (stacked PC
// and LR, and CFSR) in no-init RAM with a check word, then reset the chip (SYSRESETREQ). The
// next boot reports it (reset_cause.hpp: ResetSource::fault with the values).
//
// The entry is naked: it picks the stack the exception frame was pushed on (EXC_RETURN bit 2:
// 0 = MSP, 1 = PSP) without touching the stack itself. If the fault was a stack overflow the
// frame read may fault again; the core then locks up and the watchdog resets it (reported as
// a watchdog reset).
#include <cstdint>

#include "bsp/lpc1768/drivers/reset_cause.hpp"

namespace wimu::bsp::lpc1768 {
__attribute__((noinit)) volatile std::uint32_t g_fault_record_words[5];
}  // namespace wimu::bsp::lpc1768

using namespace wimu::bsp::lpc1768;

extern "C" [[noreturn]] __attribute__((used)) void wimu_fault_record_and_reset(
    const std::uint32_t* frame) {
  // Exception frame: r0, r1, r2, r3, r12, lr, pc, xpsr.
  const std::uint32_t cfsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED28u);
  const FaultRecord r = make_fault_record(frame[6], frame[5], cfsr);
  g_fault_record_words[1] = r.pc;
  g_fault_record_words[2] = r.lr;
  g_fault_record_words[3] = r.cfsr;
  g_fault_record_words[4] = r.check;
  g_fault_record_words[0] = r.magic;
  __asm volatile("dsb" ::: "memory");
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED0Cu) = 0x05FA0004u;  // AIRCR: SYSRESETREQ
  __asm volatile("dsb" ::: "memory");
  for (;;) {
  }
}

extern "C" __attribute__((naked)) void wimu_fault_entry() noexcept {
  __asm volatile(
      "tst lr, #4\n\t"
      "ite eq\n\t"
      "mrseq r0, msp\n\t"
      "mrsne r0, psp\n\t"
      "b wimu_fault_record_and_reset\n\t");
}

extern "C" void HardFault_Handler() noexcept __attribute__((alias("wimu_fault_entry")));
extern "C" void MemManage_Handler() noexcept __attribute__((alias("wimu_fault_entry")));
extern "C" void BusFault_Handler() noexcept __attribute__((alias("wimu_fault_entry")));
extern "C" void UsageFault_Handler() noexcept __attribute__((alias("wimu_fault_entry")));
