#include "tools/can/can_samples_csv.hpp"

namespace wimu::tools::can {

CanSamplesCsv::CanSamplesCsv(const std::string& path) : writer_(path) {
  writer_.comment("received over CAN (wimu can-dump): no calibration, seq, ut or up; not a raw CSV");
  writer_.header({"seq", "t_s", "oss", "ut", "up", "temperature_c", "pressure_pa", "altitude_m",
                  "relative_m", "method", "flags"});
}

void CanSamplesCsv::write(const CanSampleRow& row) {
  const fw::can::CanSample& s = row.sample;
  static const char* const kMethods[] = {"A", "B", "C"};
  const auto method = static_cast<unsigned>(s.method);
  writer_.cell_empty()
      .cell(row.t_s(), 2)
      .cell_integer(s.oss)
      .cell_empty()
      .cell_empty()
      .cell(static_cast<double>(s.temperature_dc) / 10.0, 1)
      .cell_integer(s.pressure_pa)
      // Q16.16 has a 15.3 um step: 6 decimals keep every value distinct and exact to 0.5 um.
      .cell(static_cast<double>(s.altitude_q16_m) / 65536.0, 6)
      .cell(static_cast<double>(s.relative_q16_m) / 65536.0, 6)
      .cell_text(method < 3 ? kMethods[method] : "?")
      .cell_integer(s.flags);
  writer_.end_row();
}

}  // namespace wimu::tools::can
