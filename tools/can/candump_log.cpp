#include "tools/can/candump_log.hpp"

#include <cctype>
#include <fstream>

#include "tools/cli/command_registry.hpp"

namespace wimu::tools::can {
namespace {

constexpr std::size_t kMaxExamples = 5;

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool all_digits(const std::string& text) {
  if (text.empty()) return false;
  for (char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

}  // namespace

CandumpLineKind parse_candump_line(const std::string& raw_line, CandumpRecord& out,
                                   std::string& error) {
  std::string line = raw_line;
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n' || line.back() == ' ')) {
    line.pop_back();
  }
  std::size_t first = line.find_first_not_of(" \t");
  if (first == std::string::npos || line[first] == '#') return CandumpLineKind::skipped;
  line = line.substr(first);

  // "(seconds.micros)"
  if (line[0] != '(') {
    error = "does not start with a '(timestamp)'";
    return CandumpLineKind::malformed;
  }
  const std::size_t close = line.find(')');
  if (close == std::string::npos) {
    error = "timestamp has no ')'";
    return CandumpLineKind::malformed;
  }
  const std::string stamp = line.substr(1, close - 1);
  const std::size_t dot = stamp.find('.');
  if (dot == std::string::npos || !all_digits(stamp.substr(0, dot)) ||
      stamp.size() - dot - 1 != 6 || !all_digits(stamp.substr(dot + 1)) || dot > 12) {
    error = "timestamp '" + stamp + "' is not seconds.microseconds";
    return CandumpLineKind::malformed;
  }
  const std::uint64_t seconds = std::stoull(stamp.substr(0, dot));
  const std::uint64_t micros = std::stoull(stamp.substr(dot + 1));

  // " iface "
  std::size_t pos = close + 1;
  if (pos >= line.size() || line[pos] != ' ') {
    error = "no interface after the timestamp";
    return CandumpLineKind::malformed;
  }
  ++pos;
  const std::size_t space = line.find(' ', pos);
  if (space == std::string::npos || space == pos) {
    error = "no frame after the interface name";
    return CandumpLineKind::malformed;
  }
  const std::string interface_name = line.substr(pos, space - pos);
  std::string frame_text = line.substr(space + 1);
  // candump -l may append " T" / " R" (direction) in newer can-utils; nothing else may follow.
  const std::size_t trailing = frame_text.find(' ');
  if (trailing != std::string::npos) {
    const std::string rest = frame_text.substr(trailing + 1);
    if (rest != "T" && rest != "R") {
      error = "unexpected text after the frame: '" + rest + "'";
      return CandumpLineKind::malformed;
    }
    frame_text.resize(trailing);
  }

  const std::size_t hash = frame_text.find('#');
  if (hash == std::string::npos) {
    error = "frame '" + frame_text + "' has no '#'";
    return CandumpLineKind::malformed;
  }
  const std::string id_text = frame_text.substr(0, hash);
  std::string data_text = frame_text.substr(hash + 1);
  if (id_text.size() != 3 && id_text.size() != 8) {
    error = "identifier '" + id_text + "' is neither 3 nor 8 hex digits";
    return CandumpLineKind::malformed;
  }
  std::uint32_t id = 0;
  for (char c : id_text) {
    const int v = hex_value(c);
    if (v < 0) {
      error = "identifier '" + id_text + "' is not hexadecimal";
      return CandumpLineKind::malformed;
    }
    id = (id << 4) | static_cast<std::uint32_t>(v);
  }
  const bool extended = id_text.size() == 8;
  if (extended && (id & 0x20000000u) != 0) return CandumpLineKind::skipped;  // error frame
  if ((!extended && id > 0x7FFu) || (extended && id > 0x1FFFFFFFu)) {
    error = "identifier '" + id_text + "' out of range";
    return CandumpLineKind::malformed;
  }
  if (!data_text.empty() && data_text[0] == '#') return CandumpLineKind::skipped;  // CAN FD
  if (!data_text.empty() && (data_text[0] == 'R' || data_text[0] == 'r')) {
    return CandumpLineKind::skipped;  // remote frame
  }
  // Classic data frames; candump -l writes no dots, cansend syntax allows them.
  std::string hex;
  for (char c : data_text) {
    if (c != '.') hex += c;
  }
  if (hex.size() % 2 != 0 || hex.size() > 16) {
    error = "data '" + data_text + "' is not 0..8 whole bytes";
    return CandumpLineKind::malformed;
  }
  bsp::CanFrame frame;
  frame.id = id;
  frame.extended = extended;
  frame.dlc = static_cast<std::uint8_t>(hex.size() / 2);
  for (std::size_t i = 0; i < frame.dlc; ++i) {
    const int hi = hex_value(hex[2 * i]);
    const int lo = hex_value(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) {
      error = "data '" + data_text + "' is not hexadecimal";
      return CandumpLineKind::malformed;
    }
    frame.data[i] = static_cast<std::uint8_t>((hi << 4) | lo);
  }
  out.time_us = seconds * 1000000u + micros;
  out.interface_name = interface_name;
  out.frame = frame;
  return CandumpLineKind::frame;
}

bool looks_like_candump(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string line;
  for (int i = 0; i < 64 && std::getline(in, line); ++i) {
    if (line.size() > 256) return false;  // binary data, not a text line
    CandumpRecord record;
    std::string error;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line[first] == '#') return false;  // a CSV's comment, not a candump log
    return parse_candump_line(line, record, error) != CandumpLineKind::malformed;
  }
  return false;
}

CandumpFrames read_candump_frames(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read candump log '" + path + "'");
  CandumpFrames result;
  std::string line;
  while (std::getline(in, line)) {
    ++result.lines;
    CandumpRecord record;
    std::string error;
    switch (parse_candump_line(line, record, error)) {
      case CandumpLineKind::frame:
        record.line = result.lines;
        result.records.push_back(record);
        break;
      case CandumpLineKind::skipped: ++result.skipped; break;
      case CandumpLineKind::malformed:
        ++result.malformed;
        if (result.malformed_examples.size() < kMaxExamples) {
          result.malformed_examples.push_back(path + ":" + std::to_string(result.lines) + ": " +
                                              error);
        }
        break;
    }
  }
  if (in.bad()) throw Error("reading candump log '" + path + "' failed");
  if (result.records.empty() && result.malformed > 0) {
    throw Error(result.malformed_examples.front() + " (no valid candump line in the file)");
  }
  return result;
}

}  // namespace wimu::tools::can
