#include "tools/csv/csv_writer.hpp"

#include <cmath>

#include "tools/cli/command_registry.hpp"

namespace wimu::tools::csv {

CsvWriter::CsvWriter(const std::string& path) : path_(path) {
  if (path == "-") {
    file_ = stdout;
  } else {
    file_ = std::fopen(path.c_str(), "w");
    owns_ = true;
  }
  if (file_ == nullptr) throw Error("cannot write " + path);
}

CsvWriter::~CsvWriter() {
  if (owns_ && file_ != nullptr) std::fclose(file_);
}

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
  bool failed = std::ferror(file_) != 0;
  if (owns_) {
    failed = (std::fclose(file_) != 0) || failed;
  } else {
    failed = (std::fflush(file_) != 0) || failed;
  }
  file_ = nullptr;
  if (failed) throw Error("write error on " + path_);
}

}  // namespace wimu::tools::csv
