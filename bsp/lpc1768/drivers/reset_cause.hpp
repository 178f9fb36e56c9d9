// Why the unit started: the RSID register (power-on, reset pin, watchdog, brown-out) and the
// fault record a fault handler leaves in no-init RAM before it resets the chip with
// SYSRESETREQ (which sets no RSID bit). Pure: the board reads the registers and the record,
// this decides. The board's main maps it onto fw::ResetReport.
#pragma once

#include <cstdint>

namespace wimu::bsp::lpc1768 {

// Written by the fault handler, read at the next boot. `check` guards against the random
// content no-init RAM has after power-on.
struct FaultRecord {
  std::uint32_t magic = 0;
  std::uint32_t pc = 0;
  std::uint32_t lr = 0;
  std::uint32_t cfsr = 0;
  std::uint32_t check = 0;
};

inline constexpr std::uint32_t kFaultRecordMagic = 0xFA17C0DEu;

[[nodiscard]] constexpr std::uint32_t fault_record_check(std::uint32_t pc, std::uint32_t lr,
                                                         std::uint32_t cfsr) {
  return ~(kFaultRecordMagic ^ pc ^ (lr << 1 | lr >> 31) ^ (cfsr << 2 | cfsr >> 30));
}

[[nodiscard]] constexpr FaultRecord make_fault_record(std::uint32_t pc, std::uint32_t lr,
                                                      std::uint32_t cfsr) {
  return FaultRecord{kFaultRecordMagic, pc, lr, cfsr, fault_record_check(pc, lr, cfsr)};
}

[[nodiscard]] constexpr bool fault_record_valid(const FaultRecord& r) {
  return r.magic == kFaultRecordMagic && r.check == fault_record_check(r.pc, r.lr, r.cfsr);
}

enum class ResetSource : std::uint8_t {
  power_on = 0,
  external,
  watchdog,
  fault,
  brown_out,
  software,  // SYSRESETREQ without a fault record (a deliberate reset)
};

struct ResetInfo {
  ResetSource source = ResetSource::power_on;
  std::uint32_t fault_pc = 0;
  std::uint32_t fault_lr = 0;
  std::uint32_t fault_cfsr = 0;
};

// `rsid` as read at boot (before it is cleared). Power-on wins over everything (RAM content is
// random then), a valid fault record over the remaining RSID bits (the fault handler's reset
// sets none, stale bits of an earlier reset are cleared at every boot), then brown-out,
// watchdog and the reset pin; no bit at all means a software reset.
[[nodiscard]] ResetInfo decode_reset(std::uint32_t rsid, const FaultRecord& record);

}  // namespace wimu::bsp::lpc1768
