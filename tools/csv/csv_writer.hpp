// Writes CSV files in the project's format: '#' comment lines, one header row, '.' decimal
// point (snprintf under the "C" numeric locale, which the wimu tool never changes). The file
// is written whole or not at all (tools/output/atomic_file.hpp): it appears under its name
// only when close() succeeds; a writer destroyed without close() leaves no file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "tools/output/atomic_file.hpp"

namespace wimu::tools::csv {

class CsvWriter {
 public:
  // Opens `path` for writing ("-" is stdout). Throws wimu::tools::Error when it cannot.
  // `what` names the file in messages ("samples CSV").
  explicit CsvWriter(const std::string& path, const std::string& what = "");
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
  // Flushes, closes and puts the file in place; throws when a write failed (disk full...).
  // Without close() the output is discarded.
  void close();

 private:
  void separator();
  std::string path_;
  output::AtomicFile out_;
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
  std::size_t cells_in_row_ = 0;
};

}  // namespace wimu::tools::csv
