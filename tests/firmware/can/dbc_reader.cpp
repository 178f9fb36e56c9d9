#include "tests/firmware/can/dbc_reader.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wimu::test {

std::int64_t DbcSignal::raw(const std::uint8_t (&data)[8]) const {
  if (!little_endian) throw std::runtime_error("big-endian signals are not used by wimu.dbc");
  std::uint64_t word = 0;
  for (unsigned i = 0; i < 8; ++i) word |= static_cast<std::uint64_t>(data[i]) << (8u * i);
  const std::uint64_t mask = length == 64 ? ~0ull : ((1ull << length) - 1ull);
  const std::uint64_t value = (word >> start_bit) & mask;
  if (is_signed && length < 64 && (value >> (length - 1u)) != 0) {
    return static_cast<std::int64_t>(value) - static_cast<std::int64_t>(1ull << length);
  }
  return static_cast<std::int64_t>(value);
}

const DbcSignal* DbcMessage::signal(const std::string& wanted) const {
  for (const auto& s : signals) {
    if (s.name == wanted) return &s;
  }
  return nullptr;
}

namespace {

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

// Replaces the DBC punctuation of an SG_ line's layout part by blanks, so that a stream reads
// "0|8@1+ (1,0) [0|255]" as tokens.
std::string blank_punctuation(std::string text) {
  for (char& c : text) {
    if (c == '|' || c == '@' || c == '(' || c == ')' || c == '[' || c == ']' || c == ',') c = ' ';
  }
  return text;
}

}  // namespace

Dbc read_dbc(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Dbc dbc;
  DbcMessage* current = nullptr;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("BO_ ", 0) == 0) {
      std::istringstream fields(line.substr(4));
      DbcMessage msg;
      std::string name;
      std::string sender;
      if (!(fields >> msg.id >> name >> msg.dlc >> sender) || name.size() < 2 ||
          name.back() != ':') {
        fail(path, number, "bad BO_ line");
      }
      msg.name = name.substr(0, name.size() - 1);
      current = &(dbc.messages[msg.id] = msg);
    } else if (line.rfind(" SG_ ", 0) == 0) {
      if (current == nullptr) fail(path, number, "SG_ outside a message");
      const auto colon = line.find(':');
      const auto q1 = line.find('"');
      const auto q2 = q1 == std::string::npos ? q1 : line.find('"', q1 + 1);
      if (colon == std::string::npos || q2 == std::string::npos) fail(path, number, "bad SG_ line");
      DbcSignal s;
      std::istringstream head(line.substr(5, colon - 5));
      std::string extra;
      if (!(head >> s.name) || (head >> extra)) fail(path, number, "multiplexed or bad SG_ name");
      std::istringstream layout(blank_punctuation(line.substr(colon + 1, q1 - colon - 1)));
      std::string order_sign;
      if (!(layout >> s.start_bit >> s.length >> order_sign >> s.scale >> s.offset >> s.minimum >>
            s.maximum) ||
          order_sign.size() != 2 || (layout >> extra)) {
        fail(path, number, "bad SG_ layout");
      }
      s.little_endian = order_sign[0] == '1';
      if (order_sign[1] != '+' && order_sign[1] != '-') fail(path, number, "bad SG_ sign");
      s.is_signed = order_sign[1] == '-';
      s.unit = line.substr(q1 + 1, q2 - q1 - 1);
      if (s.length == 0 || s.length > 64) fail(path, number, "bad SG_ length");
      current->signals.push_back(s);
    } else if (line.rfind("VAL_ ", 0) == 0) {
      std::istringstream fields(line.substr(5));
      std::uint32_t id = 0;
      std::string signal_name;
      if (!(fields >> id >> signal_name)) fail(path, number, "bad VAL_ line");
      auto it = dbc.messages.find(id);
      if (it == dbc.messages.end()) fail(path, number, "VAL_ for an unknown message");
      DbcSignal* target = nullptr;
      for (auto& s : it->second.signals) {
        if (s.name == signal_name) target = &s;
      }
      if (target == nullptr) fail(path, number, "VAL_ for an unknown signal");
      std::int64_t key = 0;
      std::string quoted;
      while (fields >> key >> std::ws && std::getline(fields, quoted, '"') &&
             std::getline(fields, quoted, '"')) {
        target->values[key] = quoted;
      }
    } else if (line.rfind("BA_ \"", 0) == 0) {
      const auto q2 = line.find('"', 5);
      if (q2 == std::string::npos) fail(path, number, "bad BA_ line");
      std::istringstream rest(line.substr(q2 + 1));
      std::string value;
      if (rest >> value && value.find('_') == std::string::npos) {  // not BO_/SG_ scoped
        if (!value.empty() && value.back() == ';') value.pop_back();
        dbc.global_attributes[line.substr(5, q2 - 5)] = value;
      }
    } else if (line.empty() || line[0] != ' ') {
      current = nullptr;  // any other section ends the message
    }
  }
  return dbc;
}

}  // namespace wimu::test
