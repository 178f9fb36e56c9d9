// Writes CSV files in the project's format: '#' comment lines, one header row, '.' decimal
// point (snprintf under the "C" numeric locale, which the wimu tool never changes).
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace wimu::tools::csv {

class CsvWriter {
 public:
  // Opens `path` for writing ("-" is stdout). Throws wimu::tools::Error when it cannot.
  explicit CsvWriter(const std::string& path);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void comment(const std::string& text);
  void header(const std::vector<std::string>& names);
  // Cells of the current row, then end_row(). The writer checks the cell count.
  CsvWriter& cell(double value, int decimals = 6);
  CsvWriter& cell_integer(std::int64_t value);
  CsvWriter& cell_text(const std::string& value);
  CsvWriter& cell_empty();
  void end_row();
  // Flushes and closes; throws when a write failed (disk full...). The destructor closes
  // silently, so call close() to learn about errors.
  void close();

 private:
  void separator();
  std::string path_;
  std::FILE* file_ = nullptr;
  bool owns_ = false;
  std::size_t columns_ = 0;
  std::size_t cells_in_row_ = 0;
};

}  // namespace wimu::tools::csv
