#include "bsp/lpc1768/drivers/reset_cause.hpp"

#include "bsp/lpc1768/drivers/system_control_registers.hpp"

namespace wimu::bsp::lpc1768 {

ResetInfo decode_reset(std::uint32_t rsid, const FaultRecord& record) {
  ResetInfo info;
  if ((rsid & sc::kRsidPowerOn) != 0) {
    info.source = ResetSource::power_on;
  } else if (fault_record_valid(record)) {
    info.source = ResetSource::fault;
    info.fault_pc = record.pc;
    info.fault_lr = record.lr;
    info.fault_cfsr = record.cfsr;
  } else if ((rsid & sc::kRsidBrownOut) != 0) {
    info.source = ResetSource::brown_out;
  } else if ((rsid & sc::kRsidWatchdog) != 0) {
    info.source = ResetSource::watchdog;
  } else if ((rsid & sc::kRsidExternal) != 0) {
    info.source = ResetSource::external;
  } else {
    info.source = ResetSource::software;
  }
  return info;
}

}  // namespace wimu::bsp::lpc1768
