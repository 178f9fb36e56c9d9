// libFuzzer target: the CSV reader must accept or reject any byte string with a CsvError,
// never crash, hang or read out of bounds; every field it accepts as a number is finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "tools/csv/csv_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    auto table = wimu::tools::csv::parse_csv(text, "fuzz.csv");
    (void)table.find_column("t_s");
    for (std::size_t r = 0; r < table.row_count(); ++r) {
      for (std::size_t c = 0; c < table.header().size(); ++c) {
        try {
          auto value = table.optional_number(r, c);
          if (value && !std::isfinite(*value)) std::abort();
        } catch (const wimu::tools::csv::CsvError&) {
        }
        try {
          (void)table.integer(r, c);
        } catch (const wimu::tools::csv::CsvError&) {
        }
      }
    }
  } catch (const wimu::tools::csv::CsvError&) {
  }
  return 0;
}
