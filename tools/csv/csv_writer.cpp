#include "tools/csv/csv_writer.hpp"

#include <cmath>

#include "tools/cli/command_registry.hpp"

namespace wimu::tools::csv {

CsvWriter::CsvWriter(const std::string& path, const std::string& what)
    : path_(path), out_(path, what), file_(out_.file()) {}

CsvWriter::~CsvWriter() = default;

void CsvWriter::comment(const std::string& text) { std::fprintf(file_, "# %s\n", text.c_str()); }

void CsvWriter::header(const std::vector<std::string>& names) {
  columns_ = names.size();
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::fprintf(file_, "%s%s", i == 0 ? "" : ",", names[i].c_str());
  }
  std::fputc('\n', file_);
}

void CsvWriter::separator() {
  if (cells_in_row_ > 0) std::fputc(',', file_);
  ++cells_in_row_;
}

CsvWriter& CsvWriter::cell(double value, int decimals) {
  separator();
  if (std::isfinite(value)) {
    std::fprintf(file_, "%.*f", decimals, value);
  }  // a non-finite value is written as an empty (missing) field, never as "nan"
  return *this;
}

CsvWriter& CsvWriter::cell_integer(std::int64_t value) {
  separator();
  std::fprintf(file_, "%lld", static_cast<long long>(value));
  return *this;
}

CsvWriter& CsvWriter::cell_text(const std::string& value) {
  separator();
  if (value.find_first_of(",\"") != std::string::npos) {
    std::fputc('"', file_);
    for (char c : value) {
      if (c == '"') std::fputc('"', file_);
      std::fputc(c, file_);
    }
    std::fputc('"', file_);
  } else {
    std::fputs(value.c_str(), file_);
  }
  return *this;
}

CsvWriter& CsvWriter::cell_empty() {
  separator();
  return *this;
}

void CsvWriter::end_row() {
  if (columns_ != 0 && cells_in_row_ != columns_) {
    throw Error("internal: CSV row for " + path_ + " has " + std::to_string(cells_in_row_) +
                " cells, header has " + std::to_string(columns_));
  }
  std::fputc('\n', file_);
  cells_in_row_ = 0;
}

void CsvWriter::close() {
  if (file_ == nullptr) return;
  file_ = nullptr;
  out_.commit();
}

}  // namespace wimu::tools::csv
