// mps2-an385 reset path, vector table and fault reporting.
//
// Reset_Handler copies .data, zeroes .bss, runs static constructors and calls main(). Unlike
// the LPC1768, where a fault parks the unit for the watchdog, the emulated board reports any
// fault on QEMU's stderr (the stacked PC, LR and the fault status registers) and exits with
// kExitFault, so a run that goes wrong fails at once instead of hanging until its timeout.
#include <cstdint>

#include "bsp/mps2-an385/semihosting.hpp"

extern "C" {
extern std::uint32_t __data_start;
extern std::uint32_t __data_end;
extern const std::uint32_t __data_load;
extern std::uint32_t __bss_start;
extern std::uint32_t __bss_end;
extern std::uint32_t __stack_top;
using InitFunction = void (*)();
extern const InitFunction __preinit_array_start[];
extern const InitFunction __preinit_array_end[];
extern const InitFunction __init_array_start[];
extern const InitFunction __init_array_end[];

int main();
void Reset_Handler();
void Fault_Handler();
void wimu_mps2_fault_report(const std::uint32_t* stacked) noexcept;
}

namespace {

void append_text(char*& out, const char* text) {
  while (*text != '\0') {
    *out++ = *text++;
  }
}

void append_hex(char*& out, std::uint32_t value) {
  static constexpr char kDigits[] = "0123456789abcdef";
  *out++ = '0';
  *out++ = 'x';
  for (int shift = 28; shift >= 0; shift -= 4) {
    *out++ = kDigits[(value >> static_cast<unsigned>(shift)) & 0xFu];
  }
}

}  // namespace

extern "C" __attribute__((section(".text.Reset_Handler"), noreturn)) void Reset_Handler() {
  const std::uint32_t* load = &__data_load;
  for (std::uint32_t* p = &__data_start; p < &__data_end; ++p) {
    *p = *load++;
  }
  for (std::uint32_t* p = &__bss_start; p < &__bss_end; ++p) {
    *p = 0;
  }
  for (const InitFunction* f = __preinit_array_start; f < __preinit_array_end; ++f) {
    (*f)();
  }
  for (const InitFunction* f = __init_array_start; f < __init_array_end; ++f) {
    (*f)();
  }
  const int status = main();
  wimu::bsp::mps2::semihosting_exit(status);
}

// The exception frame is on the stack the faulting code used (bit 2 of EXC_RETURN says which);
// r0 points at it: r0, r1, r2, r3, r12, lr, pc, xpsr.
extern "C" __attribute__((naked)) void Fault_Handler() {
  __asm volatile(
      "tst lr, #4\n"
      "ite eq\n"
      "mrseq r0, msp\n"
      "mrsne r0, psp\n"
      "b wimu_mps2_fault_report\n");
}

extern "C" __attribute__((noreturn)) void wimu_mps2_fault_report(
    const std::uint32_t* stacked) noexcept {
  const auto reg = [](std::uintptr_t address) {
    return *reinterpret_cast<const volatile std::uint32_t*>(address);
  };
  char line[160];
  char* out = line;
  append_text(out, "mps2-an385: fault, ipsr=");
  std::uint32_t ipsr = 0;
  __asm volatile("mrs %0, ipsr" : "=r"(ipsr));
  append_hex(out, ipsr);
  append_text(out, " pc=");
  append_hex(out, stacked[6]);
  append_text(out, " lr=");
  append_hex(out, stacked[5]);
  append_text(out, " cfsr=");
  append_hex(out, reg(0xE000ED28u));
  append_text(out, " hfsr=");
  append_hex(out, reg(0xE000ED2Cu));
  append_text(out, "\n");
  *out = '\0';
  wimu::bsp::mps2::semihosting_write0(line);
  wimu::bsp::mps2::semihosting_exit(wimu::bsp::mps2::kExitFault);
}

// Interrupts the board code does not handle are faults too: nothing enables them.
#define WIMU_WEAK_HANDLER(name) \
  extern "C" void name() noexcept __attribute__((weak, alias("Fault_Handler")))

WIMU_WEAK_HANDLER(NMI_Handler);
WIMU_WEAK_HANDLER(HardFault_Handler);
WIMU_WEAK_HANDLER(MemManage_Handler);
WIMU_WEAK_HANDLER(BusFault_Handler);
WIMU_WEAK_HANDLER(UsageFault_Handler);
WIMU_WEAK_HANDLER(SVC_Handler);
WIMU_WEAK_HANDLER(DebugMon_Handler);
WIMU_WEAK_HANDLER(PendSV_Handler);
WIMU_WEAK_HANDLER(SysTick_Handler);
WIMU_WEAK_HANDLER(UART0RX_IRQHandler);
WIMU_WEAK_HANDLER(UART0TX_IRQHandler);
WIMU_WEAK_HANDLER(TIMER0_IRQHandler);
WIMU_WEAK_HANDLER(Unused_IRQHandler);

namespace {
using Vector = void (*)();
}  // namespace

// 16 system vectors + the 32 external interrupts QEMU's AN385 model wires (num-irq 32):
// UART0 RX/TX are IRQ 0/1, CMSDK timer 0 is IRQ 8.
extern "C" __attribute__((section(".isr_vector"), used)) const Vector wimu_vector_table[48] = {
    reinterpret_cast<Vector>(&__stack_top),
    Reset_Handler,
    NMI_Handler,
    HardFault_Handler,
    MemManage_Handler,
    BusFault_Handler,
    UsageFault_Handler,
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    SVC_Handler,
    DebugMon_Handler,
    nullptr,
    PendSV_Handler,
    SysTick_Handler,
    UART0RX_IRQHandler,  // IRQ 0
    UART0TX_IRQHandler,  // IRQ 1
    Unused_IRQHandler,   // 2..7: UART1, UART2, GPIO0, GPIO1
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    TIMER0_IRQHandler,   // IRQ 8
    Unused_IRQHandler,   // 9..31
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
    Unused_IRQHandler,
};
