#include "bsp/lpc1768/emulator/board.hpp"

#include <unicorn/unicorn.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace wimu::lpc1768emu {

struct Board::MmioUser {
  Board* board;
  std::uint32_t base;
};

namespace {

constexpr std::uint32_t kFlashBase = 0x00000000u;
constexpr std::uint32_t kFlashBytes = 512u * 1024u;
constexpr std::uint32_t kSramBase = 0x10000000u;
constexpr std::uint32_t kSramBytes = 32u * 1024u;
constexpr std::uint32_t kAhbSramBase = 0x2007C000u;
constexpr std::uint32_t kAhbSramBytes = 32u * 1024u;
constexpr std::uint32_t kGpioBytes = 16u * 1024u;
constexpr std::uint32_t kApbBase = 0x40000000u;
constexpr std::uint32_t kApbBytes = 1024u * 1024u;  // APB0 and APB1 (UM10360 table 3)
constexpr std::uint32_t kScsBytes = 4096u;
constexpr std::uint64_t kUntilNever = 0x0FFFFFFEu;  // never a PC: unmapped
constexpr std::uint32_t kExcEntryCycles = 12;
constexpr std::uint32_t kExcReturnCycles = 10;
constexpr std::uint32_t kBranchToSelf = 0xE7FEu;
constexpr std::uint32_t kWfi = 0xBF30u;

// QEMU's exception numbers (target/arm/cpu.h), as Unicorn passes them to UC_HOOK_INTR.
constexpr std::uint32_t kExcpUdef = 1;
constexpr std::uint32_t kExcpSwi = 2;
constexpr std::uint32_t kExcpBkpt = 7;
constexpr std::uint32_t kExcpExceptionExit = 8;
constexpr std::uint32_t kExcpNocp = 17;
constexpr std::uint32_t kExcpInvstate = 18;
constexpr std::uint32_t kExcpUnaligned = 22;

void block_hook(uc_engine*, std::uint64_t address, std::uint32_t size, void* user) {
  static_cast<Board*>(user)->on_block(address, size);
}
void wfi_hook(uc_engine*, std::uint64_t address, std::uint32_t, void* user) {
  static_cast<Board*>(user)->on_wfi(address);
}
void rom_hook(uc_engine*, std::uint64_t address, std::uint32_t, void* user) {
  static_cast<Board*>(user)->on_rom(address);
}
bool unmapped_hook(uc_engine*, uc_mem_type type, std::uint64_t address, int size, std::int64_t,
                   void* user) {
  return static_cast<Board*>(user)->on_unmapped(static_cast<int>(type), address, size);
}
bool flash_write_hook(uc_engine*, uc_mem_type, std::uint64_t address, int, std::int64_t, void* user) {
  static_cast<Board*>(user)->on_flash_write(address);
  return false;
}
void intr_hook(uc_engine*, std::uint32_t number, void* user) {
  static_cast<Board*>(user)->on_cpu_exception(number);
}

void check(uc_err err, const char* what) {
  if (err != UC_ERR_OK) {
    throw Failure(std::string("Unicorn: ") + what + ": " + uc_strerror(err), 0, 0, 0);
  }
}

std::string hex(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08x", v);
  return b;
}

}  // namespace

Board::Board(const BoardConfig& config)
    : config_(config),
      syscon_(*this, config.clocks),
      scs_(*this),
      pins_(*this),
      gpio_(*this, pins_),
      timer0_(*this),
      uart_(*this, pins_, config.link),
      i2c_(*this, pins_, gpio_, device_clock_),
      watchdog_(*this),
      iap_(*this, *this, config.iap) {
  check(uc_open(UC_ARCH_ARM, static_cast<uc_mode>(UC_MODE_THUMB | UC_MODE_MCLASS), &uc_), "open");
  check(uc_ctl_set_cpu_model(uc_, UC_CPU_ARM_CORTEX_M3), "CPU model Cortex-M3");
  check(uc_mem_map(uc_, kFlashBase, kFlashBytes, UC_PROT_READ | UC_PROT_EXEC), "map flash");
  check(uc_mem_map(uc_, IapRom::kRomBase, IapRom::kRomBytes, UC_PROT_READ | UC_PROT_EXEC), "map boot ROM");
  sram_.assign(kSramBytes, 0);
  ahb_sram_.assign(kAhbSramBytes, 0);
  check(uc_mem_map_ptr(uc_, kSramBase, kSramBytes, UC_PROT_ALL, sram_.data()), "map SRAM");
  check(uc_mem_map_ptr(uc_, kAhbSramBase, kAhbSramBytes, UC_PROT_ALL, ahb_sram_.data()), "map AHB SRAM");
  // The IAP entry returns at once (bx lr); its work is done by the hook on its address.
  const std::uint8_t bx_lr[2] = {0x70, 0x47};
  check(uc_mem_write(uc_, IapRom::kEntry, bx_lr, sizeof bx_lr), "write boot ROM");

  regions_ = {
      {WatchdogTimer::kBase, 0x4000, &watchdog_, 0},
      {Timer0::kBase, 0x4000, &timer0_, Timer0::kPconpBit},
      {Uart1::kBase, 0x4000, &uart_, Uart1::kPconpBit},
      {PinConnect::kBase, 0x4000, &pins_, 0},
      {I2c2::kBase, 0x4000, &i2c_, I2c2::kPconpBit},
      {SystemControl::kBase, 0x4000, &syscon_, 0},
      {GpioPorts::kBase, kGpioBytes, &gpio_, GpioPorts::kPconpBit},
      {NestedInterrupts::kBase, kScsBytes, &scs_, 0},
  };
  blocks_ = {&syscon_, &scs_, &pins_, &gpio_, &timer0_, &uart_, &i2c_, &watchdog_};

  auto map_mmio = [this](std::uint32_t base, std::uint32_t size) {
    mmio_users_.push_back(std::make_unique<MmioUser>(MmioUser{this, base}));
    MmioUser* user = mmio_users_.back().get();
    check(uc_mmio_map(
              uc_, base, size,
              [](uc_engine*, std::uint64_t offset, unsigned sz, void* u) -> std::uint64_t {
                auto* m = static_cast<MmioUser*>(u);
                return m->board->mmio_read(m->base + static_cast<std::uint32_t>(offset), sz);
              },
              user,
              [](uc_engine*, std::uint64_t offset, unsigned sz, std::uint64_t value, void* u) {
                auto* m = static_cast<MmioUser*>(u);
                m->board->mmio_write(m->base + static_cast<std::uint32_t>(offset), sz, value);
              },
              user),
          "map peripherals");
  };
  map_mmio(GpioPorts::kBase, kGpioBytes);
  map_mmio(kApbBase, kApbBytes);
  map_mmio(NestedInterrupts::kBase, kScsBytes);

  uc_hook h;
  check(uc_hook_add(uc_, &h, UC_HOOK_BLOCK, reinterpret_cast<void*>(block_hook), this, 1, 0), "block hook");
  check(uc_hook_add(uc_, &h, UC_HOOK_CODE, reinterpret_cast<void*>(rom_hook), this,
                    IapRom::kRomBase, IapRom::kRomBase + IapRom::kRomBytes - 1),
        "ROM hook");
  check(uc_hook_add(uc_, &h, UC_HOOK_MEM_UNMAPPED, reinterpret_cast<void*>(unmapped_hook), this, 1, 0),
        "unmapped hook");
  check(uc_hook_add(uc_, &h, UC_HOOK_MEM_WRITE_PROT, reinterpret_cast<void*>(flash_write_hook), this, 1, 0),
        "write-protect hook");
  check(uc_hook_add(uc_, &h, UC_HOOK_INTR, reinterpret_cast<void*>(intr_hook), this, 1, 0), "interrupt hook");
  update_instruction_time();
}

Board::~Board() {
  if (uc_ != nullptr) uc_close(uc_);
}

std::uint32_t Board::reg(int id) const {
  std::uint32_t v = 0;
  uc_reg_read(uc_, id, &v);
  return v;
}

void Board::set_reg(int id, std::uint32_t value) { uc_reg_write(uc_, id, &value); }

std::uint32_t Board::pc() const { return reg(UC_ARM_REG_PC); }

bool Board::interrupts_masked() const { return (reg(UC_ARM_REG_PRIMASK) & 1u) != 0; }

bool Board::read(std::uint32_t address, std::uint8_t* out, std::size_t length) {
  return uc_mem_read(uc_, address, out, length) == UC_ERR_OK;
}

bool Board::write(std::uint32_t address, const std::uint8_t* data, std::size_t length) {
  const bool ok = uc_mem_write(uc_, address, data, length) == UC_ERR_OK;
  if (ok && address < kFlashBytes) {
    uc_ctl_remove_cache(uc_, address, address + length);  // flash may hold code
  }
  return ok;
}

std::uint8_t* Board::ram_at(std::uint32_t address, std::size_t length) {
  if (address >= kSramBase && address - kSramBase + length <= kSramBytes) return &sram_[address - kSramBase];
  if (address >= kAhbSramBase && address - kAhbSramBase + length <= kAhbSramBytes) {
    return &ahb_sram_[address - kAhbSramBase];
  }
  return nullptr;
}

std::uint32_t Board::read32(std::uint32_t address) {
  std::uint8_t b[4] = {};
  if (const std::uint8_t* p = ram_at(address, 4)) {
    std::memcpy(b, p, 4);
  } else if (!read(address, b, 4)) {
    fail("core: read of an address outside memory", address);
  }
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 | static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

void Board::write32(std::uint32_t address, std::uint32_t value) {
  const std::uint8_t b[4] = {static_cast<std::uint8_t>(value), static_cast<std::uint8_t>(value >> 8),
                             static_cast<std::uint8_t>(value >> 16), static_cast<std::uint8_t>(value >> 24)};
  std::uint8_t* p = ram_at(address, 4);
  if (p == nullptr) {
    fail("core: exception frame outside RAM (stack overflow?)", address);
    return;
  }
  std::memcpy(p, b, 4);
}

void Board::scan_wfi(const ElfImage& image) {
  for (const ElfSegment& seg : image.segments) {
    if (!seg.executable) continue;
    for (std::size_t i = 0; i + 1 < seg.bytes.size(); i += 2) {
      const std::uint32_t hw = static_cast<std::uint32_t>(seg.bytes[i]) | static_cast<std::uint32_t>(seg.bytes[i + 1]) << 8;
      if (hw != kWfi) continue;
      // Hooked only where an instruction starts there: a halfword inside a 32-bit instruction
      // or in literal data is never executed as one, so its hook never fires.
      const std::uint64_t address = seg.load_address + i;
      uc_hook h;
      check(uc_hook_add(uc_, &h, UC_HOOK_CODE, reinterpret_cast<void*>(wfi_hook), this, address, address),
            "WFI hook");
    }
  }
}

void Board::load(const ElfImage& image) {
  for (const ElfSegment& seg : image.segments) {
    if (seg.load_address + seg.bytes.size() > kFlashBytes) {
      throw Failure("image segment at " + hex(seg.load_address) + " is not in flash", 0,
                    seg.load_address, 0);
    }
    check(uc_mem_write(uc_, seg.load_address, seg.bytes.data(), seg.bytes.size()), "load image");
  }
  image_ = image;
  scan_wfi(image);
}

void Board::set_flash(const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() != kFlashBytes) throw Failure("a flash image must be 512 KiB", 0, 0, 0);
  check(uc_mem_write(uc_, kFlashBase, bytes.data(), bytes.size()), "write flash");
}

std::vector<std::uint8_t> Board::flash() const {
  std::vector<std::uint8_t> bytes(kFlashBytes);
  uc_mem_read(uc_, kFlashBase, bytes.data(), bytes.size());
  return bytes;
}

void Board::update_instruction_time() {
  instruction_ps_ = static_cast<Picoseconds>(std::llround(config_.cycles_per_instruction *
                                                          static_cast<double>(kPsPerSecond) / cclk_hz()));
}

void Board::fail(const std::string& what, std::uint32_t address) {
  if (!failed_) {
    failed_ = true;
    failure_ = what;
    failure_pc_ = pc();
    failure_address_ = address;
  }
  uc_emu_stop(uc_);
}

void Board::throw_if_failed() {
  if (!failed_) return;
  throw Failure(failure_ + " [address " + hex(failure_address_) + ", PC " +
                    image_.describe(failure_pc_) + ", t = " + std::to_string(ps_to_seconds(now_ps_)) + " s]",
                failure_pc_, failure_address_, now_ps_);
}

void Board::request_reset(ResetKind kind) {
  if (!reset_requested_ || kind == ResetKind::watchdog) reset_kind_ = kind;
  reset_requested_ = true;
  stop_at_ps_ = now_ps_;
  uc_emu_stop(uc_);
}

void Board::clocks_changing() {
  for (Peripheral* p : blocks_) p->on_clock_change();
}

Board::Region* Board::region_for(std::uint32_t address) {
  for (Region& r : regions_) {
    if (address >= r.base && address - r.base < r.size) return &r;
  }
  return nullptr;
}

std::uint64_t Board::mmio_read(std::uint32_t address, unsigned size) {
  if (failed_) return 0;
  Region* r = region_for(address);
  if (r == nullptr) {
    fail("read of an address no modelled LPC1768 block answers", address);
    return 0;
  }
  if (r->pconp_mask != 0 && !powered(r->pconp_mask)) {
    fail(std::string(r->block->name()) + " read while its PCONP bit is off (UM10360 table 46)", address);
    return 0;
  }
  const std::uint32_t aligned = address & ~3u;
  if ((size != 4 || aligned != address) && r->block != &gpio_ && r->block != &scs_) {
    fail(std::string(r->block->name()) + ": sub-word or unaligned register read", address);
    return 0;
  }
  if (r->block->next_event_ps() <= now_ps_) r->block->advance_to(now_ps_);
  const std::uint32_t word = r->block->read(aligned - r->base);
  const std::uint32_t shift = 8u * (address - aligned);
  const std::uint64_t mask = size >= 4 ? 0xFFFFFFFFull : (1ull << (8u * size)) - 1u;
  return (word >> shift) & mask;
}

void Board::mmio_write(std::uint32_t address, unsigned size, std::uint64_t value64) {
  if (failed_) return;
  const auto value = static_cast<std::uint32_t>(value64);
  Region* r = region_for(address);
  if (r == nullptr) {
    fail("write to an address no modelled LPC1768 block answers", address);
    return;
  }
  if (r->pconp_mask != 0 && !powered(r->pconp_mask)) {
    fail(std::string(r->block->name()) + " written while its PCONP bit is off (UM10360 table 46)",
         address);
    return;
  }
  if (r->block->next_event_ps() <= now_ps_) r->block->advance_to(now_ps_);
  const std::uint32_t aligned = address & ~3u;
  if (size == 4 && aligned == address) {
    r->block->write(address - r->base, value);
    return;
  }
  if (r->block == &scs_ && size == 1) {
    scs_.write_byte(address - r->base, static_cast<std::uint8_t>(value));
    return;
  }
  if (r->block == &gpio_ && size < 4) {
    const std::uint32_t shift = 8u * (address - aligned);
    const std::uint32_t lane = ((1u << (8u * size)) - 1u) << shift;
    const std::uint32_t reg = (aligned - r->base) % 0x20u;
    std::uint32_t word = (value << shift) & lane;
    if (reg != 0x18 && reg != 0x1C) word |= r->block->read(aligned - r->base) & ~lane;
    r->block->write(aligned - r->base, word);
    return;
  }
  fail(std::string(r->block->name()) + ": sub-word or unaligned register write", address);
}

void Board::refresh_lines() {
  scs_.set_irq_line(Timer0::kIrq, timer0_.irq_asserted());
  scs_.set_irq_line(Uart1::kIrq, uart_.irq_asserted());
  scs_.set_irq_line(I2c2::kIrq, i2c_.irq_asserted());
  check_interrupts_ = scs_.takeable(scs_.execution_priority(false)) != NestedInterrupts::kNoException;
}

Picoseconds Board::next_event() const {
  Picoseconds next = kNever;
  for (const Peripheral* p : blocks_) next = std::min(next, p->next_event_ps());
  for (const Injection& i : injections_) next = std::min(next, i.at_ps);
  return next;
}

void Board::refresh_stop() { stop_at_ps_ = std::min(stop_at_ps_, next_event()); }

void Board::peripheral_changed() {
  update_instruction_time();
  refresh_lines();
  refresh_stop();
}

void Board::inject_nmi(Picoseconds at_ps) {
  injections_.push_back({at_ps, true, 0});
  std::sort(injections_.begin(), injections_.end(),
            [](const Injection& a, const Injection& b) { return a.at_ps < b.at_ps; });
}

void Board::inject_bus_fault(Picoseconds at_ps, std::uint32_t address) {
  injections_.push_back({at_ps, false, address});
  std::sort(injections_.begin(), injections_.end(),
            [](const Injection& a, const Injection& b) { return a.at_ps < b.at_ps; });
}

void Board::service() {
  for (int round = 0; round < 16; ++round) {
    bool any = false;
    for (Peripheral* p : blocks_) {
      if (p->next_event_ps() <= now_ps_) {
        p->advance_to(now_ps_);
        any = true;
      }
    }
    if (!any) break;
  }
  while (!injections_.empty() && injections_.front().at_ps <= now_ps_ && !reset_requested_) {
    const Injection i = injections_.front();
    injections_.erase(injections_.begin());
    injected_.push_back({now_ps_, i.nmi, pc()});
    if (i.nmi) {
      scs_.set_pending(exception::kNmi);
    } else {
      spinning_ = sleeping_ = false;
      // Precise: the faulting access is the instruction at the PC; the frame returns to it.
      raise_fault(exception::kBusFault, (1u << 9) | (1u << 15), i.address);
    }
  }
  refresh_lines();
}

void Board::raise_fault(int number, std::uint32_t cfsr_bits, std::uint32_t bfar) {
  scs_.record_fault(cfsr_bits, bfar);
  const int priority = scs_.execution_priority(interrupts_masked());
  // A configurable fault that is disabled or cannot preempt escalates to HardFault (B1.5.10).
  if (!scs_.enabled(number) || scs_.priority_of(number) >= priority) {
    if (priority <= -1) {
      fail("fault while in HardFault or NMI: the core locks up (ARMv7-M B1.5.15)", bfar);
      return;
    }
    scs_.record_forced_hard_fault();
    number = exception::kHardFault;
  }
  enter_exception(number);
}

void Board::perform_reset(ResetKind kind) {
  reset_requested_ = false;
  resets_.push_back({now_ps_, kind});
  for (Peripheral* p : blocks_) p->reset();
  iap_.reset();
  syscon_.note_reset(kind);
  if (kind == ResetKind::watchdog) watchdog_.note_timed_out();
  update_instruction_time();
  if (kind == ResetKind::power_on) {
    // SRAM holds noise after power-on; only the startup code's initialisation makes it valid.
    std::uint32_t x = config_.ram_power_on_seed | 1u;
    std::vector<std::uint8_t> noise(kSramBytes);
    for (auto& b : noise) {
      x ^= x << 13;
      x ^= x >> 17;
      x ^= x << 5;
      b = static_cast<std::uint8_t>(x >> 11);
    }
    std::copy(noise.begin(), noise.end(), sram_.begin());  // in place: Unicorn holds the buffer
    std::copy(noise.begin(), noise.end(), ahb_sram_.begin());
  }
  sleeping_ = spinning_ = false;
  const std::uint32_t sp = read32(kFlashBase);
  const std::uint32_t entry = read32(kFlashBase + 4);
  for (int r = UC_ARM_REG_R0; r <= UC_ARM_REG_R12; ++r) set_reg(r, 0);
  set_reg(UC_ARM_REG_PRIMASK, 0);
  set_reg(UC_ARM_REG_BASEPRI, 0);
  set_reg(UC_ARM_REG_CONTROL, 0);
  set_reg(UC_ARM_REG_MSP, sp & ~3u);
  set_reg(UC_ARM_REG_SP, sp & ~3u);
  set_reg(UC_ARM_REG_LR, 0xFFFFFFFFu);
  set_reg(UC_ARM_REG_XPSR, 0x01000000u);
  if ((entry & 1u) == 0) fail("reset vector without the Thumb bit", kFlashBase + 4);
  set_reg(UC_ARM_REG_PC, entry & ~1u);
  refresh_lines();
}

void Board::power_on() { perform_reset(ResetKind::power_on); }

void Board::enter_exception(int number) {
  if ((reg(UC_ARM_REG_CONTROL) & 2u) != 0) {
    fail("exception entry from the process stack (CONTROL.SPSEL) is not modelled", 0);
    return;
  }
  const std::uint32_t sp = reg(UC_ARM_REG_SP);
  const std::uint32_t return_pc = pc();
  std::uint32_t xpsr = reg(UC_ARM_REG_XPSR) & ~0x1FFu;
  const bool realign = (sp & 4u) != 0;  // the frame is 8-byte aligned (CCR.STKALIGN)
  const std::uint32_t frame = (sp - 32u) & ~7u;
  if (realign) xpsr |= 1u << 9;
  const std::uint32_t words[8] = {reg(UC_ARM_REG_R0), reg(UC_ARM_REG_R1), reg(UC_ARM_REG_R2),
                                  reg(UC_ARM_REG_R3), reg(UC_ARM_REG_R12), reg(UC_ARM_REG_LR),
                                  return_pc,          xpsr};
  for (std::uint32_t i = 0; i < 8; ++i) write32(frame + 4u * i, words[i]);
  if (failed_) return;
  set_reg(UC_ARM_REG_SP, frame);
  set_reg(UC_ARM_REG_LR, scs_.active_depth() == 0 ? 0xFFFFFFF9u : 0xFFFFFFF1u);
  const std::uint32_t vector = read32(scs_.vtor() + 4u * static_cast<std::uint32_t>(number));
  if ((vector & 1u) == 0) {
    fail("vector " + std::to_string(number) + " without the Thumb bit (INVSTATE on entry)",
         scs_.vtor() + 4u * static_cast<std::uint32_t>(number));
    return;
  }
  set_reg(UC_ARM_REG_XPSR, 0x01000000u);
  set_reg(UC_ARM_REG_PC, vector & ~1u);
  scs_.activate(number);
  ++counters_.exceptions_taken;
  now_ps_ += kExcEntryCycles * instruction_ps_;
  refresh_lines();
}

void Board::return_from_exception(std::uint32_t exc_return) {
  const int number = scs_.current_exception();
  if (number == 0) {
    fail("EXC_RETURN " + hex(exc_return) + " in thread mode", exc_return);
    return;
  }
  if (exc_return == 0xFFFFFFFDu) {
    fail("return to the process stack (EXC_RETURN 0xFFFFFFFD) is not modelled", exc_return);
    return;
  }
  const bool to_thread = exc_return == 0xFFFFFFF9u;
  if (!to_thread && exc_return != 0xFFFFFFF1u) {
    fail("invalid EXC_RETURN " + hex(exc_return) + " (ARMv7-M B1.5.8)", exc_return);
    return;
  }
  if (to_thread != (scs_.active_depth() == 1)) {
    fail("EXC_RETURN " + hex(exc_return) + " does not match the nesting (INVPC)", exc_return);
    return;
  }
  scs_.deactivate(number);
  const std::uint32_t sp = reg(UC_ARM_REG_SP);
  std::uint32_t w[8];
  for (std::uint32_t i = 0; i < 8; ++i) w[i] = read32(sp + 4u * i);
  if (failed_) return;
  set_reg(UC_ARM_REG_R0, w[0]);
  set_reg(UC_ARM_REG_R1, w[1]);
  set_reg(UC_ARM_REG_R2, w[2]);
  set_reg(UC_ARM_REG_R3, w[3]);
  set_reg(UC_ARM_REG_R12, w[4]);
  set_reg(UC_ARM_REG_LR, w[5]);
  set_reg(UC_ARM_REG_SP, sp + 32u + (((w[7] >> 9) & 1u) != 0 ? 4u : 0u));
  set_reg(UC_ARM_REG_XPSR, (w[7] & ~0x3FFu) | 0x01000000u);
  set_reg(UC_ARM_REG_PC, w[6] & ~1u);
  now_ps_ += kExcReturnCycles * instruction_ps_;
  refresh_lines();
}

std::uint32_t Board::instructions_in_block(std::uint32_t address, std::uint32_t size) {
  auto it = block_instructions_.find(address);
  if (it != block_instructions_.end()) return it->second;
  std::vector<std::uint8_t> code(size);
  std::uint32_t n = 0;
  if (uc_mem_read(uc_, address, code.data(), size) == UC_ERR_OK) {
    for (std::uint32_t i = 0; i + 1 < size;) {
      const std::uint32_t hw = code[i] | static_cast<std::uint32_t>(code[i + 1]) << 8;
      i += (hw & 0xF800u) >= 0xE800u ? 4u : 2u;  // 32-bit Thumb-2 encodings start 11101/11110/11111
      ++n;
    }
    if (n == 1 && size == 2 && (code[0] | static_cast<std::uint32_t>(code[1]) << 8) == kBranchToSelf) n |= 0x80000000u;
  }
  block_instructions_.emplace(address, n);
  return n;
}

void Board::on_block(std::uint64_t address, std::uint32_t size) {
  const std::uint32_t raw = instructions_in_block(static_cast<std::uint32_t>(address), size);
  const std::uint32_t n = raw & 0x7FFFFFFFu;
  const bool spin = (raw & 0x80000000u) != 0;  // `b .`: nothing changes until an exception or a reset
  // A stop requested here keeps the block from executing, and Unicorn's PC is then not
  // reliably the block's address (chained blocks): the resume address is recorded instead.
  if (spin || now_ps_ >= stop_at_ps_ || (check_interrupts_ && !interrupts_masked())) {
    spin_hit_ = spin;
    stopped_at_block_ = true;
    resume_pc_ = static_cast<std::uint32_t>(address);
    uc_emu_stop(uc_);
    return;
  }
  counters_.instructions += n;
  now_ps_ += n * instruction_ps_;
  if (block_observer_) block_observer_(static_cast<std::uint32_t>(address), n);
}

void Board::on_wfi(std::uint64_t address) {
  wfi_hit_ = true;
  wfi_address_ = static_cast<std::uint32_t>(address);
  uc_emu_stop(uc_);
}

void Board::on_rom(std::uint64_t address) {
  if (address != IapRom::kEntry && address != IapRom::kEntry + 2) {
    fail("execution in the boot ROM outside the IAP entry", static_cast<std::uint32_t>(address));
    return;
  }
  if (address != IapRom::kEntry) return;  // the `bx lr` itself
  const Picoseconds stall = iap_.call(reg(UC_ARM_REG_R0), reg(UC_ARM_REG_R1), reg(UC_ARM_REG_SP),
                                      reg(UC_ARM_REG_LR));
  now_ps_ += stall;
  counters_.stalled_ps += stall;
  stop_at_ps_ = now_ps_;  // the peripherals catch up at the next block
}

bool Board::on_unmapped(int type, std::uint64_t address, int size) {
  const auto a = static_cast<std::uint32_t>(address);
  if (type == UC_MEM_FETCH_UNMAPPED && a >= 0xFFFFFF00u) {
    exception_return_ = true;
    exception_return_value_ = a | 1u;
    return false;
  }
  const char* what = type == UC_MEM_FETCH_UNMAPPED ? "instruction fetch from" :
                     type == UC_MEM_WRITE_UNMAPPED ? "write to" : "read from";
  fail(std::string("core: ") + what + " an unmapped address (" + std::to_string(size) +
           " bytes; no LPC1768 memory or modelled block there)",
       a);
  return false;
}

void Board::on_flash_write(std::uint64_t address) {
  fail("core: store to flash (flash is written only through IAP)", static_cast<std::uint32_t>(address));
}

void Board::on_cpu_exception(std::uint32_t number) {
  if (number == kExcpExceptionExit) {
    exception_return_ = true;
    exception_return_value_ = pc() | 1u;
  } else {
    cpu_exception_ = static_cast<int>(number);
    cpu_exception_pc_ = pc();
  }
  uc_emu_stop(uc_);
}

void Board::run_until(Picoseconds t_ps) {
  while (now_ps_ < t_ps) {
    service();
    throw_if_failed();
    if (reset_requested_) {
      perform_reset(reset_kind_);
      throw_if_failed();
      continue;
    }
    const int takeable = scs_.takeable(scs_.execution_priority(interrupts_masked()));
    if (takeable != NestedInterrupts::kNoException) {
      if (spinning_) set_reg(UC_ARM_REG_PC, pc());
      sleeping_ = spinning_ = false;
      enter_exception(takeable);
      throw_if_failed();
    } else if (sleeping_ || spinning_) {
      if (sleeping_ && check_interrupts_) {
        sleeping_ = false;  // a pending interrupt wakes WFI even while PRIMASK masks it
        continue;
      }
      const Picoseconds next = std::min(next_event(), t_ps);
      const Picoseconds idle = next > now_ps_ ? next - now_ps_ : 0;
      if (sleeping_) {
        counters_.sleeping_ps += idle;
      } else {
        counters_.instructions += idle / instruction_ps_;  // the spin loop keeps executing
      }
      now_ps_ += idle;
      if (next == kNever) break;
      continue;
    }
    stop_at_ps_ = std::min(next_event(), t_ps);
    wfi_hit_ = spin_hit_ = exception_return_ = stopped_at_block_ = false;
    cpu_exception_ = -1;
    const uc_err err = uc_emu_start(uc_, pc() | 1u, kUntilNever, 0, 0);
    throw_if_failed();
    if (exception_return_) {
      return_from_exception(exception_return_value_);
      throw_if_failed();
      continue;
    }
    if (cpu_exception_ >= 0) {
      const auto n = static_cast<std::uint32_t>(cpu_exception_);
      if (n == kExcpSwi) {
        scs_.set_pending(exception::kSvCall);
      } else if (n == kExcpUdef || n == kExcpNocp || n == kExcpInvstate || n == kExcpUnaligned) {
        const std::uint32_t cfsr = n == kExcpUdef ? 1u << 16 : n == kExcpInvstate ? 1u << 17 :
                                   n == kExcpNocp ? 1u << 19 : 1u << 24;
        set_reg(UC_ARM_REG_PC, cpu_exception_pc_);
        raise_fault(exception::kUsageFault, cfsr, 0);
      } else {
        fail("core: CPU exception " + std::to_string(n) + (n == kExcpBkpt ? " (BKPT)" : "") +
                 " the model does not handle",
             cpu_exception_pc_);
      }
      throw_if_failed();
      continue;
    }
    if (err != UC_ERR_OK && !reset_requested_) {
      fail(std::string("core: Unicorn stopped: ") + uc_strerror(err), pc());
      throw_if_failed();
    }
    if (wfi_hit_) {
      if (scs_.sleep_deep()) fail("deep sleep (SCR.SLEEPDEEP) is not modelled", wfi_address_);
      set_reg(UC_ARM_REG_PC, wfi_address_ + 2u);
      sleeping_ = true;
    } else if (stopped_at_block_) {
      set_reg(UC_ARM_REG_PC, resume_pc_);
      spinning_ = spin_hit_;
    }
  }
}

}  // namespace wimu::lpc1768emu
