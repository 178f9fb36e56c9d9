// LPC1768 board glue: peripheral addresses, pin set-up, the driver instances, interrupt
// handlers and the sleep primitive. Everything with logic worth testing lives in drivers/.
#include "bsp/lpc1768/board.hpp"

#include <cstdint>
#include <initializer_list>

#include "bsp/lpc1768/board_runtime.hpp"
#include "bsp/lpc1768/drivers/i2c_master.hpp"
#include "bsp/lpc1768/drivers/iap_flash_store.hpp"
#include "bsp/lpc1768/drivers/microsecond_timer.hpp"
#include "bsp/lpc1768/drivers/pin_registers.hpp"
#include "bsp/lpc1768/drivers/uart.hpp"
#include "bsp/lpc1768/drivers/wake_gate.hpp"
#include "bsp/lpc1768/drivers/watchdog.hpp"

namespace wimu::bsp::lpc1768 {

// Captured by the fault handler (fault_handlers.cpp) before it resets; survives the reset.
extern volatile std::uint32_t g_fault_record_words[5];

namespace {

// UM10360 table 3 (APB0/APB1/AHB peripheral map) and the Cortex-M3 system control space.
template <typename T>
T& at(std::uintptr_t address) {
  return *reinterpret_cast<T*>(address);
}
SystemControlRegisters& system_control() { return at<SystemControlRegisters>(0x400FC000u); }
PinConnectRegisters& pincon() { return at<PinConnectRegisters>(0x4002C000u); }
GpioPortRegisters& gpio(std::uint32_t port) {
  return at<GpioPortRegisters>(0x2009C000u + 0x20u * port);
}
volatile std::uint32_t& nvic_iser0() { return at<volatile std::uint32_t>(0xE000E100u); }
volatile std::uint32_t& scb_shcsr() { return at<volatile std::uint32_t>(0xE000ED24u); }
volatile std::uint32_t& scb_ccr() { return at<volatile std::uint32_t>(0xE000ED14u); }

constexpr std::uint32_t kIrqWatchdog = 0;
constexpr std::uint32_t kIrqTimer0 = 1;
constexpr std::uint32_t kIrqUart1 = 6;
constexpr std::uint32_t kIrqI2c2 = 12;
static_assert(kIrqWatchdog == 0);

void set_pin_function(const board::Pin& p, std::uint32_t mode) {
  const std::uint32_t index = p.port * 2u + p.pin / 16u;
  const std::uint32_t shift = (p.pin % 16u) * 2u;
  pincon().pinsel[index] = (pincon().pinsel[index] & ~(3u << shift)) |
                           (static_cast<std::uint32_t>(p.function) << shift);
  pincon().pinmode[index] = (pincon().pinmode[index] & ~(3u << shift)) | (mode << shift);
}

void set_pin_gpio(const board::Pin& p) {
  const std::uint32_t index = p.port * 2u + p.pin / 16u;
  const std::uint32_t shift = (p.pin % 16u) * 2u;
  pincon().pinsel[index] = pincon().pinsel[index] & ~(3u << shift);
}

constexpr std::uint32_t pclksel_word(std::uint8_t reg) {
  std::uint32_t word = 0;
  const std::uint32_t field = pclksel_field(board::kPeripheralDivider);
  for (const PclkSelect s : {pclk::kTimer0, pclk::kUart1, pclk::kI2c2, pclk::kWatchdog,
                             pclk::kCan1, pclk::kCanFilter}) {
    if (s.reg == reg) word |= field << s.shift;
  }
  return word;
}

constexpr ClockSetup kClockSetup{
    plan_pll0(board::kCrystalHz, board::kPll0Multiplier, board::kPll0PreDivider,
              board::kCclkDivider),
    pclksel_word(0), pclksel_word(1),
    // Only what the board uses: the time base, the link, the sensor bus, GPIO (LED, bus
    // recovery). CAN1 is powered by the CAN driver's set-up when it is wired in.
    sc::kPconpTimer0 | sc::kPconpUart1 | sc::kPconpI2c2 | sc::kPconpGpio,
    board::kCrystalHz > 15'000'000u};

// The I2C pins as open-drain GPIO for bus recovery.
class I2cPins final : public I2cBusLines {
 public:
  explicit I2cPins(const bsp::Clock& clock) : clock_(clock) {}
  void to_gpio() override {
    auto& port = gpio(board::kI2cSda.port);
    port.fioclr = sda_mask() | scl_mask();      // when driven, drive low
    port.fiodir = port.fiodir & ~(sda_mask() | scl_mask());  // released
    set_pin_gpio(board::kI2cSda);
    set_pin_gpio(board::kI2cScl);
  }
  void to_peripheral() override {
    auto& port = gpio(board::kI2cSda.port);
    port.fiodir = port.fiodir & ~(sda_mask() | scl_mask());
    set_pin_function(board::kI2cSda, pin::kModeNeither);
    set_pin_function(board::kI2cScl, pin::kModeNeither);
  }
  void drive_scl_low(bool low) override { drive(scl_mask(), low); }
  void drive_sda_low(bool low) override { drive(sda_mask(), low); }
  [[nodiscard]] bool scl_high() const override {
    return (gpio(board::kI2cScl.port).fiopin & scl_mask()) != 0;
  }
  [[nodiscard]] bool sda_high() const override {
    return (gpio(board::kI2cSda.port).fiopin & sda_mask()) != 0;
  }
  void wait_half_clock() override {
    const std::uint32_t start = clock_.now_us();
    while (clock_.now_us() - start < 6u) {  // >= 5 us whatever the phase of the first tick
    }
  }

 private:
  static constexpr std::uint32_t sda_mask() { return 1u << board::kI2cSda.pin; }
  static constexpr std::uint32_t scl_mask() { return 1u << board::kI2cScl.pin; }
  static void drive(std::uint32_t mask, bool low) {
    auto& port = gpio(board::kI2cSda.port);
    port.fiodir = low ? (port.fiodir | mask) : (port.fiodir & ~mask);
  }
  const bsp::Clock& clock_;
};
static_assert(board::kI2cSda.port == board::kI2cScl.port);

std::uint8_t g_link_tx[board::kLinkTxBufferBytes];
std::uint8_t g_link_rx[board::kLinkRxBufferBytes];
static_assert(ByteRing::valid_capacity(board::kLinkTxBufferBytes) &&
              ByteRing::valid_capacity(board::kLinkRxBufferBytes));

MicrosecondTimer g_timer{at<TimerRegisters>(0x40004000u)};
I2cPins g_i2c_pins{g_timer};
I2cMaster g_i2c{at<I2cRegisters>(0x400A0000u), g_timer, g_i2c_pins};
Uart<UartRegisters> g_link{at<UartRegisters>(0x40010000u), g_link_tx, board::kLinkTxBufferBytes,
                           g_link_rx, board::kLinkRxBufferBytes};
Watchdog g_watchdog{at<WatchdogRegisters>(0x40000000u)};
IapFlashStore g_store{IapStoreConfig{
    reinterpret_cast<IapEntry>(kIapRomEntry),
    reinterpret_cast<const std::uint8_t*>(board::kSettingsBaseAddress),
    board::kSettingsBaseAddress, board::kSettingsFirstSector, board::kSettingsSectorCount,
    board::kCclkHz / 1000u}};
WakeGate g_wake;

ResetInfo g_reset_info;
ClockStatus g_clock_status = ClockStatus::invalid_plan;

}  // namespace

BoardRuntime board_start() {
  bool ok = g_timer.init(board::kPclkHz);

  set_pin_function(board::kLinkTx, pin::kModePullUp);
  set_pin_function(board::kLinkRx, pin::kModePullUp);
  if (board::kLinkFlowControl) {
    set_pin_function(board::kLinkCts, pin::kModePullUp);
    set_pin_function(board::kLinkRts, pin::kModePullUp);
  }
  ok = g_link.init(UartConfig{board::kPclkHz, board::kLinkBaud, board::kLinkFlowControl}) && ok;

  // I2C2's pads are ordinary ones: open drain, no internal pull resistor.
  pincon().pinmode_od[board::kI2cSda.port] =
      pincon().pinmode_od[board::kI2cSda.port] | (1u << board::kI2cSda.pin) |
      (1u << board::kI2cScl.pin);
  g_i2c_pins.to_peripheral();
  ok = g_i2c.init(I2cMasterConfig{board::kPclkHz, board::kI2cBusHz, 1000, 100}) && ok;

  set_pin_gpio(board::kLed);
  gpio(board::kLed.port).fiodir = gpio(board::kLed.port).fiodir | (1u << board::kLed.pin);
  board_set_led(false);

  // All three at the reset priority (0): none preempts another, so at most one interrupt
  // frame sits on the main stack (the stack check counts on it).
  nvic_iser0() = (1u << kIrqTimer0) | (1u << kIrqUart1) | (1u << kIrqI2c2);
  return BoardRuntime{g_i2c, g_link, g_timer, g_store, g_reset_info, g_clock_status, ok};
}

void board_begin_iteration() { g_wake.begin_iteration(); }

void board_sleep_until(std::uint32_t deadline_us) {
  g_timer.set_wakeup(deadline_us);
  __asm volatile("cpsid i" ::: "memory");
  if (g_wake.may_sleep(g_timer.now_us(), deadline_us, board::kMinSleepLeadUs)) {
    __asm volatile("dsb\n\twfi" ::: "memory");  // a pending interrupt wakes it, masked or not
  }
  __asm volatile("cpsie i" ::: "memory");  // the handler of what woke us runs here
}

void board_watchdog_start() { (void)g_watchdog.start(board::kWatchdogTimeoutUs); }
void board_watchdog_feed() { g_watchdog.feed(); }

void board_set_led(bool on) {
  auto& port = gpio(board::kLed.port);
  const std::uint32_t mask = 1u << board::kLed.pin;
  if (on == board::kLedActiveHigh) {
    port.fioset = mask;
  } else {
    port.fioclr = mask;
  }
}

}  // namespace wimu::bsp::lpc1768

using namespace wimu::bsp::lpc1768;

// Runs from Reset_Handler before static constructors (startup.cpp).
extern "C" void wimu_board_early_init() {
  // Why we are here, before anything changes it: RSID is cleared (write 1s) so the next boot
  // sees only its own cause, and the fault record is consumed.
  const std::uint32_t rsid = system_control().rsid;
  const FaultRecord record{g_fault_record_words[0], g_fault_record_words[1],
                           g_fault_record_words[2], g_fault_record_words[3],
                           g_fault_record_words[4]};
  g_reset_info = decode_reset(rsid, record);
  system_control().rsid = sc::kRsidPowerOn | sc::kRsidExternal | sc::kRsidWatchdog | sc::kRsidBrownOut;
  g_fault_record_words[0] = 0;

  // MemManage, BusFault and UsageFault get their own handlers instead of escalating to
  // HardFault (all record the same way); integer division by zero traps instead of giving 0.
  scb_shcsr() = scb_shcsr() | (1u << 16) | (1u << 17) | (1u << 18);
  scb_ccr() = scb_ccr() | (1u << 4);

  g_clock_status = apply_clock_setup(system_control(), kClockSetup);
}

extern "C" void TIMER0_IRQHandler() noexcept {
  g_timer.on_interrupt();
  g_wake.signal();
}

extern "C" void UART1_IRQHandler() noexcept {
  g_link.on_interrupt();
  g_wake.signal();
}

extern "C" void I2C2_IRQHandler() noexcept {
  g_i2c.on_interrupt();
  g_wake.signal();
}
