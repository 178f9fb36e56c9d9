// `wimu altitude --pressure-pa P [--p0-pa P0]`: the ISA pressure altitude exactly as the
// firmware computes it (dsp/isa_altitude.hpp, Q16.16 metres), printed as `altitude_m=...`.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <system_error>

#include "dsp/fixed_point.hpp"
#include "dsp/isa_altitude.hpp"
#include "tools/cli/command_registry.hpp"

namespace wimu::tools {
namespace {

struct AltitudeOptions {
  std::string pressure_pa;
  std::string p0_pa = std::to_string(dsp::kStandardSeaLevelPa);
};

// Whole pascals only: the firmware's input is the BMP085's integer pressure.
std::int32_t parse_pascals(const std::string& text, const char* option, std::int32_t min_pa,
                           std::int32_t max_pa) {
  std::int32_t value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc{} || end != last) {
    throw Error(std::string{option} + " must be a whole number of pascals, got '" + text + "'");
  }
  if (value < min_pa || value > max_pa) {
    throw Error(std::string{option} + " " + text + " Pa is outside the ISA altitude domain " +
                std::to_string(min_pa) + ".." + std::to_string(max_pa) + " Pa");
  }
  return value;
}

int run_altitude(const AltitudeOptions& options) {
  const std::int32_t pressure_pa = parse_pascals(options.pressure_pa, "--pressure-pa",
                                                 dsp::kIsaMinPressurePa, dsp::kIsaMaxPressurePa);
  const std::int32_t p0_pa =
      parse_pascals(options.p0_pa, "--p0-pa", dsp::kIsaMinP0Pa, dsp::kIsaMaxP0Pa);
  std::int32_t altitude_q16_m = 0;
  if (!dsp::isa_altitude_q16_m(pressure_pa, p0_pa, altitude_q16_m)) {
    throw Error("pressure outside the ISA altitude domain");  // unreachable after the checks
  }
  // Q16.16 has a 15 um step: six decimals show the firmware's value to within rounding.
  std::printf("altitude_m=%.6f\n", dsp::q16_to_double(altitude_q16_m));
  return 0;
}

}  // namespace
}  // namespace wimu::tools

WIMU_COMMAND(altitude, "ISA pressure altitude from the firmware's fixed-point code",
             [](CLI::App& cmd) -> wimu::tools::CommandRun {
               auto options = std::make_shared<wimu::tools::AltitudeOptions>();
               cmd.add_option("--pressure-pa", options->pressure_pa,
                              "pressure in whole pascals, 30000..110000")
                   ->required();
               cmd.add_option("--p0-pa", options->p0_pa,
                              "reference (zero-altitude) pressure in whole pascals, 90000..110000")
                   ->capture_default_str();
               return [options] { return wimu::tools::run_altitude(*options); };
             });
