// The emulated WIMU LPC1768 board: a Cortex-M3 core on Unicorn (QEMU's Thumb-2 translator)
// with the LPC1768 memory map and the peripherals the board uses, the BMP085 on I2C2 and the
// host on UART1.
//
// Core model. Unicorn executes instructions and nothing else: this class models what the
// Cortex-M3 does around them (ARMv7-M ARM B1.5): exception entry (the 8-word frame on the main
// stack, 8-byte aligned with xPSR bit 9, LR = EXC_RETURN 0xFFFFFFF9 from thread mode or
// 0xFFFFFFF1 nested, PC from the vector table at VTOR), exception return (a branch to
// 0xFFFFFFF1/F9 unstacks the frame; 0xFFFFFFFD, the process stack, is not modelled and fails),
// priorities and preemption with PRIMASK (nested_interrupts.hpp), no tail-chaining (a second
// pending exception is entered after the return, with a new frame), interrupts taken at the
// first basic-block boundary after they become pending and unmasked (on silicon: after the
// current instruction; here a few instructions later at most, and never inside a PRIMASK
// section, since CPSIE ends a block), WFI (the CPU sleeps until an
// exception would be taken with PRIMASK clear; emulated time jumps to the next event) and the
// resets (power-on, watchdog, SYSRESETREQ).
//
// Time. Every executed instruction costs `cycles_per_instruction` CPU cycles at the current
// CCLK (default 1: the Cortex-M3 issues most instructions in one cycle and the flash
// accelerator hides the wait states of sequential code; loads, taken branches, divisions and
// flash-line misses take more on silicon, so emulated time and CPU load are a lower bound, by
// about 1.2x to 1.5x on code like this). Exception entry costs 12 cycles and return 10
// (Cortex-M3 TRM 5.5.1). Flash wait states (FLASHCFG) are checked, not timed.
//
// Failures. Anything the model does not know or the manual forbids ends the run with a
// Failure naming the PC (and its function) and the address: an unmapped address, a register a
// block does not have, a peripheral used with its PCONP bit off, a write to flash, the rules of
// each block (see its header).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "bsp/lpc1768/emulator/elf_image.hpp"
#include "bsp/lpc1768/emulator/gpio_ports.hpp"
#include "bsp/lpc1768/emulator/i2c2.hpp"
#include "bsp/lpc1768/emulator/iap_rom.hpp"
#include "bsp/lpc1768/emulator/nested_interrupts.hpp"
#include "bsp/lpc1768/emulator/peripheral.hpp"
#include "bsp/lpc1768/emulator/pin_connect.hpp"
#include "bsp/lpc1768/emulator/system_control.hpp"
#include "bsp/lpc1768/emulator/timer0.hpp"
#include "bsp/lpc1768/emulator/uart1.hpp"
#include "bsp/lpc1768/emulator/watchdog_timer.hpp"
#include "hostsim/virtual_clock.hpp"

struct uc_struct;

namespace wimu::lpc1768emu {

struct BoardConfig {
  double cycles_per_instruction = 1.0;
  SystemControlConfig clocks{};
  UartLinkConfig link{};
  IapTimings iap{};
  std::uint32_t ram_power_on_seed = 0x1768u;  // SRAM content after power-on (not zero on silicon)
};

class Failure : public std::runtime_error {
 public:
  Failure(const std::string& what, std::uint32_t pc, std::uint32_t address, Picoseconds at_ps)
      : std::runtime_error(what), pc_(pc), address_(address), at_ps_(at_ps) {}
  [[nodiscard]] std::uint32_t pc() const { return pc_; }
  [[nodiscard]] std::uint32_t address() const { return address_; }
  [[nodiscard]] Picoseconds at_ps() const { return at_ps_; }

 private:
  std::uint32_t pc_;
  std::uint32_t address_;
  Picoseconds at_ps_;
};

struct ResetRecord {
  Picoseconds at_ps = 0;
  ResetKind kind = ResetKind::power_on;
};

// An injected event as it happened: when, and the PC it interrupted (the stacked PC).
struct InjectionRecord {
  Picoseconds at_ps = 0;
  bool nmi = false;
  std::uint32_t pc = 0;
};

struct CoreCounters {
  std::uint64_t instructions = 0;
  std::uint64_t exceptions_taken = 0;
  Picoseconds sleeping_ps = 0;
  Picoseconds stalled_ps = 0;  // IAP erase/program
};

class Board final : public ChipContext, private MemoryBus {
 public:
  explicit Board(const BoardConfig& config);
  ~Board() override;
  Board(const Board&) = delete;
  Board& operator=(const Board&) = delete;

  // Writes the image's segments into flash (over whatever `flash` held before) and keeps its
  // symbols. Throws Failure when a segment is not in flash.
  void load(const ElfImage& image);
  // The whole 512 KiB flash (a unit's flash survives power cycles: settings sectors).
  void set_flash(const std::vector<std::uint8_t>& bytes);
  [[nodiscard]] std::vector<std::uint8_t> flash() const;

  void power_on();
  // Runs until emulated time `t_ps`. Throws Failure.
  void run_until(Picoseconds t_ps);

  // Events injected from outside the chip, at an emulated instant:
  // the NMI input (P2.10 as EINT0/NMI): its handler is the image's Default_Handler, which
  // spins, so the watchdog must reset the unit;
  void inject_nmi(Picoseconds at_ps);
  // a precise bus error on the data access the CPU makes at that instant (CFSR PRECISERR and
  // BFARVALID, BFAR = `address`): BusFault, or HardFault when it cannot be taken.
  void inject_bus_fault(Picoseconds at_ps, std::uint32_t address);

  // ChipContext
  [[nodiscard]] Picoseconds now_ps() const override { return now_ps_; }
  [[nodiscard]] std::uint32_t cclk_hz() const override { return syscon_.cclk_hz(); }
  [[nodiscard]] std::uint32_t pclk_hz(std::uint8_t reg, std::uint8_t shift) const override {
    return syscon_.pclk_hz(reg, shift);
  }
  [[nodiscard]] bool powered(std::uint32_t mask) const override { return (syscon_.pconp() & mask) == mask; }
  void fail(const std::string& what, std::uint32_t address) override;
  void peripheral_changed() override;
  void request_reset(ResetKind kind) override;
  void clocks_changing() override;
  [[nodiscard]] bool interrupts_masked() const override;

  [[nodiscard]] SystemControl& syscon() { return syscon_; }
  [[nodiscard]] Uart1& uart() { return uart_; }
  [[nodiscard]] I2c2& i2c() { return i2c_; }
  [[nodiscard]] WatchdogTimer& watchdog() { return watchdog_; }
  [[nodiscard]] const IapRom& iap() const { return iap_; }
  [[nodiscard]] hostsim::VirtualClock& device_clock() { return device_clock_; }
  [[nodiscard]] const CoreCounters& counters() const { return counters_; }
  [[nodiscard]] const std::vector<ResetRecord>& resets() const { return resets_; }
  [[nodiscard]] const std::vector<InjectionRecord>& injected() const { return injected_; }
  [[nodiscard]] const ElfImage& image() const { return image_; }
  [[nodiscard]] std::uint32_t pc() const;
  // A word of emulated memory (flash, ROM or SRAM), for tests and reports.
  [[nodiscard]] std::uint32_t peek32(std::uint32_t address) { return read32(address); }
  // Called for every executed basic block with its start address and instruction count (the
  // profile); nullptr = none.
  void set_block_observer(std::function<void(std::uint32_t, std::uint32_t)> observer) {
    block_observer_ = std::move(observer);
  }
  // Called when GPIO outputs change (e.g. the LED).
  GpioPorts& gpio() { return gpio_; }

  // Unicorn callbacks (public for the C trampolines in board.cpp).
  void on_block(std::uint64_t address, std::uint32_t size);
  void on_wfi(std::uint64_t address);
  void on_rom(std::uint64_t address);
  bool on_unmapped(int type, std::uint64_t address, int size);
  void on_flash_write(std::uint64_t address);
  void on_cpu_exception(std::uint32_t number);
  std::uint64_t mmio_read(std::uint32_t address, unsigned size);
  void mmio_write(std::uint32_t address, unsigned size, std::uint64_t value);

 private:
  struct Region {
    std::uint32_t base;
    std::uint32_t size;
    Peripheral* block;
    std::uint32_t pconp_mask;
  };
  struct Injection {
    Picoseconds at_ps;
    bool nmi;
    std::uint32_t address;
  };

  bool read(std::uint32_t address, std::uint8_t* out, std::size_t length) override;
  bool write(std::uint32_t address, const std::uint8_t* data, std::size_t length) override;
  [[nodiscard]] std::uint32_t reg(int id) const;
  void set_reg(int id, std::uint32_t value);
  [[nodiscard]] std::uint32_t read32(std::uint32_t address);
  void write32(std::uint32_t address, std::uint32_t value);
  Region* region_for(std::uint32_t address);
  void service();
  [[nodiscard]] Picoseconds next_event() const;
  void refresh_lines();
  void refresh_stop();
  void perform_reset(ResetKind kind);
  void enter_exception(int number);
  void return_from_exception(std::uint32_t exc_return);
  void raise_fault(int number, std::uint32_t cfsr_bits, std::uint32_t bfar);
  std::uint32_t instructions_in_block(std::uint32_t address, std::uint32_t size);
  void update_instruction_time();
  void throw_if_failed();
  void scan_wfi(const ElfImage& image);

  // Host memory behind the two SRAM regions (uc_mem_map_ptr): exception frames are written here
  // directly, without Unicorn's per-write check for translated code (the image runs from flash).
  [[nodiscard]] std::uint8_t* ram_at(std::uint32_t address, std::size_t length);

  BoardConfig config_;
  std::vector<std::uint8_t> sram_;
  std::vector<std::uint8_t> ahb_sram_;
  uc_struct* uc_ = nullptr;
  Picoseconds now_ps_ = 0;
  Picoseconds instruction_ps_ = 250'000;
  Picoseconds stop_at_ps_ = kNever;
  bool check_interrupts_ = false;
  bool sleeping_ = false;
  bool spinning_ = false;  // in a branch-to-self loop: time jumps like in WFI
  bool spin_hit_ = false;
  bool wfi_hit_ = false;
  std::uint32_t wfi_address_ = 0;
  bool exception_return_ = false;
  std::uint32_t exception_return_value_ = 0;
  int cpu_exception_ = -1;
  std::uint32_t cpu_exception_pc_ = 0;
  bool reset_requested_ = false;
  ResetKind reset_kind_ = ResetKind::power_on;
  bool failed_ = false;
  std::string failure_;
  std::uint32_t failure_pc_ = 0;
  std::uint32_t failure_address_ = 0;
  bool stopped_at_block_ = false;
  std::uint32_t resume_pc_ = 0;
  std::unordered_map<std::uint32_t, std::uint32_t> block_instructions_;
  std::vector<Injection> injections_;
  std::vector<ResetRecord> resets_;
  std::vector<InjectionRecord> injected_;
  CoreCounters counters_{};
  ElfImage image_;
  std::function<void(std::uint32_t, std::uint32_t)> block_observer_;

  hostsim::VirtualClock device_clock_{0};
  SystemControl syscon_;
  NestedInterrupts scs_;
  PinConnect pins_;
  GpioPorts gpio_;
  Timer0 timer0_;
  Uart1 uart_;
  I2c2 i2c_;
  WatchdogTimer watchdog_;
  IapRom iap_;
  std::vector<Region> regions_;
  std::vector<Peripheral*> blocks_;
  struct MmioUser;
  std::vector<std::unique_ptr<MmioUser>> mmio_users_;  // user data of the Unicorn MMIO maps
};

}  // namespace wimu::lpc1768emu
