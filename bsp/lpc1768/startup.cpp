// LPC1768 reset path and vector table.
//
// Reset_Handler copies .data from flash, zeroes .bss, runs static constructors and calls
// main(). Every exception without a handler of its own lands in Default_Handler, which traps
// (the watchdog, once running, then resets the unit). Weak aliases let the board drivers
// provide real handlers by defining a function of the same name.
#include <cstdint>

extern "C" {
// Linker-script symbols (bsp/lpc1768/lpc1768.ld).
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
void Default_Handler() noexcept;
}

// The board's clock set-up runs before static constructors, so they already see 100 MHz.
// Weak: an image without a clock driver keeps the 4 MHz internal RC oscillator.
extern "C" __attribute__((weak)) void wimu_board_early_init() {}

extern "C" __attribute__((section(".text.Reset_Handler"), noreturn)) void Reset_Handler() {
  const std::uint32_t* load = &__data_load;
  for (std::uint32_t* p = &__data_start; p < &__data_end; ++p) {
    *p = *load++;
  }
  for (std::uint32_t* p = &__bss_start; p < &__bss_end; ++p) {
    *p = 0;
  }
  wimu_board_early_init();
  for (const InitFunction* f = __preinit_array_start; f < __preinit_array_end; ++f) {
    (*f)();
  }
  for (const InitFunction* f = __init_array_start; f < __init_array_end; ++f) {
    (*f)();
  }
  main();
  // main() never returns on the board; if it does, trap like any unexpected event.
  Default_Handler();
  for (;;) {
  }
}

// Not declared noreturn: the weak aliases below share its attributes, and real handlers return.
extern "C" __attribute__((section(".text.Default_Handler"))) void Default_Handler() noexcept {
  for (;;) {
    __asm volatile("" ::: "memory");  // keep the loop: a debugger finds the unit parked here
  }
}

#define WIMU_WEAK_HANDLER(name) \
  extern "C" void name() noexcept __attribute__((weak, alias("Default_Handler")))

WIMU_WEAK_HANDLER(NMI_Handler);
WIMU_WEAK_HANDLER(HardFault_Handler);
WIMU_WEAK_HANDLER(MemManage_Handler);
WIMU_WEAK_HANDLER(BusFault_Handler);
WIMU_WEAK_HANDLER(UsageFault_Handler);
WIMU_WEAK_HANDLER(SVC_Handler);
WIMU_WEAK_HANDLER(DebugMon_Handler);
WIMU_WEAK_HANDLER(PendSV_Handler);
WIMU_WEAK_HANDLER(SysTick_Handler);
WIMU_WEAK_HANDLER(WDT_IRQHandler);
WIMU_WEAK_HANDLER(TIMER0_IRQHandler);
WIMU_WEAK_HANDLER(TIMER1_IRQHandler);
WIMU_WEAK_HANDLER(TIMER2_IRQHandler);
WIMU_WEAK_HANDLER(TIMER3_IRQHandler);
WIMU_WEAK_HANDLER(UART0_IRQHandler);
WIMU_WEAK_HANDLER(UART1_IRQHandler);
WIMU_WEAK_HANDLER(UART2_IRQHandler);
WIMU_WEAK_HANDLER(UART3_IRQHandler);
WIMU_WEAK_HANDLER(PWM1_IRQHandler);
WIMU_WEAK_HANDLER(I2C0_IRQHandler);
WIMU_WEAK_HANDLER(I2C1_IRQHandler);
WIMU_WEAK_HANDLER(I2C2_IRQHandler);
WIMU_WEAK_HANDLER(SPI_IRQHandler);
WIMU_WEAK_HANDLER(SSP0_IRQHandler);
WIMU_WEAK_HANDLER(SSP1_IRQHandler);
WIMU_WEAK_HANDLER(PLL0_IRQHandler);
WIMU_WEAK_HANDLER(RTC_IRQHandler);
WIMU_WEAK_HANDLER(EINT0_IRQHandler);
WIMU_WEAK_HANDLER(EINT1_IRQHandler);
WIMU_WEAK_HANDLER(EINT2_IRQHandler);
WIMU_WEAK_HANDLER(EINT3_IRQHandler);
WIMU_WEAK_HANDLER(ADC_IRQHandler);
WIMU_WEAK_HANDLER(BOD_IRQHandler);
WIMU_WEAK_HANDLER(USB_IRQHandler);
WIMU_WEAK_HANDLER(CAN_IRQHandler);
WIMU_WEAK_HANDLER(DMA_IRQHandler);
WIMU_WEAK_HANDLER(I2S_IRQHandler);
WIMU_WEAK_HANDLER(ENET_IRQHandler);
WIMU_WEAK_HANDLER(RIT_IRQHandler);
WIMU_WEAK_HANDLER(MCPWM_IRQHandler);
WIMU_WEAK_HANDLER(QEI_IRQHandler);
WIMU_WEAK_HANDLER(PLL1_IRQHandler);
WIMU_WEAK_HANDLER(USBActivity_IRQHandler);
WIMU_WEAK_HANDLER(CANActivity_IRQHandler);

namespace {
using Vector = void (*)();
// Entry 7 is the valid-user-code checksum. It is left 0 here and written after the link by
// cmake/scripts/lpc17xx_image.py (two's complement of the sum of entries 0..6), into the .elf
// as well as the .bin/.hex, so an image flashed by any tool boots.
constexpr Vector kChecksumPlaceholder = nullptr;
}  // namespace

// 16 Cortex-M3 system vectors + 35 LPC17xx interrupts (UM10360 table 50).
extern "C" __attribute__((section(".isr_vector"), used)) const Vector wimu_vector_table[51] = {
    reinterpret_cast<Vector>(&__stack_top),
    Reset_Handler,
    NMI_Handler,
    HardFault_Handler,
    MemManage_Handler,
    BusFault_Handler,
    UsageFault_Handler,
    kChecksumPlaceholder,
    nullptr,
    nullptr,
    nullptr,
    SVC_Handler,
    DebugMon_Handler,
    nullptr,
    PendSV_Handler,
    SysTick_Handler,
    WDT_IRQHandler,
    TIMER0_IRQHandler,
    TIMER1_IRQHandler,
    TIMER2_IRQHandler,
    TIMER3_IRQHandler,
    UART0_IRQHandler,
    UART1_IRQHandler,
    UART2_IRQHandler,
    UART3_IRQHandler,
    PWM1_IRQHandler,
    I2C0_IRQHandler,
    I2C1_IRQHandler,
    I2C2_IRQHandler,
    SPI_IRQHandler,
    SSP0_IRQHandler,
    SSP1_IRQHandler,
    PLL0_IRQHandler,
    RTC_IRQHandler,
    EINT0_IRQHandler,
    EINT1_IRQHandler,
    EINT2_IRQHandler,
    EINT3_IRQHandler,
    ADC_IRQHandler,
    BOD_IRQHandler,
    USB_IRQHandler,
    CAN_IRQHandler,
    DMA_IRQHandler,
    I2S_IRQHandler,
    ENET_IRQHandler,
    RIT_IRQHandler,
    MCPWM_IRQHandler,
    QEI_IRQHandler,
    PLL1_IRQHandler,
    USBActivity_IRQHandler,
    CANActivity_IRQHandler,
};

// 0xFFFFFFFF is "no code read protection": ISP and SWD stay usable. The locking values
// (CRP1 0x12345678, CRP2 0x87654321, CRP3 0x43218765, NO_ISP 0x4E697370) are never written;
// tests/bsp/test_image.py rejects an image that carries one.
extern "C" __attribute__((section(".crp"), used)) const std::uint32_t wimu_crp_word = 0xFFFFFFFFu;
