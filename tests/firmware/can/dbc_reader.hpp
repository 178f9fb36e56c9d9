// A small reader of the DBC subset docs/wimu.dbc uses (BO_, SG_ without multiplexing, VAL_),
// written for the test from the DBC format description, independent of the packer: it decodes
// a frame the way a CAN tool (cantools, SavvyCAN, Vector CANdb++) does.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace wimu::test {

struct DbcSignal {
  std::string name;
  unsigned start_bit = 0;
  unsigned length = 0;
  bool little_endian = true;
  bool is_signed = false;
  double scale = 1.0;
  double offset = 0.0;
  double minimum = 0.0;
  double maximum = 0.0;
  std::string unit;
  std::map<std::int64_t, std::string> values;

  [[nodiscard]] std::int64_t raw(const std::uint8_t (&data)[8]) const;
  [[nodiscard]] double physical(const std::uint8_t (&data)[8]) const {
    return static_cast<double>(raw(data)) * scale + offset;
  }
};

struct DbcMessage {
  std::uint32_t id = 0;
  std::string name;
  unsigned dlc = 0;
  std::vector<DbcSignal> signals;
  [[nodiscard]] const DbcSignal* signal(const std::string& name) const;
};

struct Dbc {
  std::map<std::uint32_t, DbcMessage> messages;
  std::map<std::string, std::string> global_attributes;  // BA_ "name" value;
};

// Throws std::runtime_error with the line number for anything it does not understand.
Dbc read_dbc(const std::string& path);

}  // namespace wimu::test
