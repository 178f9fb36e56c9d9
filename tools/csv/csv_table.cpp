#include "tools/csv/csv_table.hpp"

#include <sys/stat.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

namespace wimu::tools::csv {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail_at(const std::string& source, std::size_t line, const std::string& message) {
  throw CsvError(source + ":" + std::to_string(line) + ": " + message);
}

// Splits one line into fields, honouring double quotes.
std::vector<std::string> split_fields(std::string_view line, const std::string& source,
                                      std::size_t line_number) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (true) {
    // Skip leading blanks of the field.
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::string field;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            field.push_back('"');
            i += 2;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        field.push_back(line[i]);
        ++i;
      }
      if (!closed) fail_at(source, line_number, "unterminated quoted field");
      std::size_t end = line.find(',', i);
      std::string_view rest = trim(line.substr(i, end == std::string_view::npos ? line.size() - i : end - i));
      if (!rest.empty()) fail_at(source, line_number, "text after a closing quote");
      fields.push_back(std::move(field));
      if (end == std::string_view::npos) break;
      i = end + 1;
    } else {
      std::size_t end = line.find(',', i);
      std::string_view raw = line.substr(i, end == std::string_view::npos ? line.size() - i : end - i);
      fields.emplace_back(trim(raw));
      if (end == std::string_view::npos) break;
      i = end + 1;
    }
  }
  return fields;
}

}  // namespace

bool parse_double(std::string_view text, double& value) {
  if (text.empty()) return false;
  // from_chars does not accept a leading '+'; CSV writers sometimes emit one.
  if (text.front() == '+') {
    text.remove_prefix(1);
    if (text.empty() || text.front() == '-' || text.front() == '+') return false;
  }
  double parsed = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(first, last, parsed, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) return false;
  if (ec != std::errc{} || ptr != last) return false;
  value = parsed;
  return true;
}

std::optional<std::size_t> CsvTable::find_column(std::string_view name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  return std::nullopt;
}

std::size_t CsvTable::column(std::string_view name) const {
  auto index = find_column(name);
  if (!index) {
    std::string have;
    for (const auto& h : header_) have += (have.empty() ? "" : ",") + h;
    fail_at(source_, header_line_, "missing column '" + std::string(name) + "' (header: " + have + ")");
  }
  return *index;
}

std::string_view CsvTable::text(std::size_t row, std::size_t col) const {
  const auto& fields = rows_.at(row);
  if (col >= fields.size()) return {};
  return fields[col];
}

std::string CsvTable::where(std::size_t row) const {
  return source_ + ":" + std::to_string(row_lines_.at(row));
}

void CsvTable::fail(std::size_t row, const std::string& message) const {
  fail_at(source_, row_lines_.at(row), message);
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  auto value = optional_number(row, col);
  if (!value) fail(row, "empty field in column '" + header_.at(col) + "'");
  return *value;
}

std::optional<double> CsvTable::optional_number(std::size_t row, std::size_t col) const {
  std::string_view field = text(row, col);
  if (field.empty()) return std::nullopt;
  double value = 0.0;
  if (!parse_double(field, value)) {
    fail(row, "column '" + header_.at(col) + "': not a number: '" + std::string(field) + "'");
  }
  if (!std::isfinite(value)) {
    fail(row, "column '" + header_.at(col) + "': value is not finite: '" + std::string(field) + "'");
  }
  return value;
}

std::int64_t CsvTable::integer(std::size_t row, std::size_t col) const {
  std::string_view field = text(row, col);
  if (field.empty()) fail(row, "empty field in column '" + header_.at(col) + "'");
  std::string_view digits = field;
  if (digits.front() == '+') digits.remove_prefix(1);
  std::int64_t value = 0;
  auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value, 10);
  if (digits.empty() || ec != std::errc{} || ptr != digits.data() + digits.size()) {
    fail(row, "column '" + header_.at(col) + "': not a whole number: '" + std::string(field) + "'");
  }
  return value;
}

CsvTable parse_csv(std::string_view text, std::string source) {
  CsvTable table;
  table.source_ = std::move(source);
  if (text.find('\0') != std::string_view::npos) {
    std::size_t nul = text.find('\0');
    std::size_t line = 1;
    for (std::size_t i = 0; i < nul; ++i) line += (text[i] == '\n') ? 1U : 0U;
    fail_at(table.source_, line, "NUL byte: not a text CSV file");
  }
  // A UTF-8 byte-order mark is not part of the first column's name.
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);

  std::size_t line_number = 0;
  std::size_t pos = 0;
  bool have_header = false;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    std::string_view line = text.substr(pos, end == std::string_view::npos ? text.size() - pos : end - pos);
    pos = (end == std::string_view::npos) ? text.size() : end + 1;
    ++line_number;
    std::string_view content = trim(line);
    if (content.empty()) continue;
    if (content.front() == '#') {
      content.remove_prefix(1);
      while (!content.empty() && (content.front() == ' ' || content.front() == '\t')) content.remove_prefix(1);
      table.comments_.push_back(CsvComment{line_number, std::string(content)});
      continue;
    }
    auto fields = split_fields(content, table.source_, line_number);
    if (!have_header) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].empty()) fail_at(table.source_, line_number, "empty column name in the header (column " + std::to_string(i + 1) + ")");
        for (std::size_t j = 0; j < i; ++j) {
          if (fields[j] == fields[i]) fail_at(table.source_, line_number, "duplicate column '" + fields[i] + "'");
        }
      }
      table.header_ = std::move(fields);
      table.header_line_ = line_number;
      have_header = true;
      continue;
    }
    if (fields.size() > table.header_.size()) {
      fail_at(table.source_, line_number, "row has " + std::to_string(fields.size()) +
                                              " fields, the header has " + std::to_string(table.header_.size()));
    }
    table.rows_.push_back(std::move(fields));
    table.row_lines_.push_back(line_number);
  }
  if (!have_header) fail_at(table.source_, line_number == 0 ? 1 : line_number, "no header row (empty file)");
  return table;
}

CsvTable read_csv_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw CsvError(path + ": is a directory, not a CSV file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CsvError(path + ":0: cannot open the file");
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw CsvError(path + ":0: read error");
  return parse_csv(content, path);
}

}  // namespace wimu::tools::csv
