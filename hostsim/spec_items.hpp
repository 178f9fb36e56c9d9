// Parsing helpers for the simulator's option strings ("key=value,key=value"): --faults and
// --noise. Strict: a number must be the whole field (no trailing junk, no empty field), so a
// typo is an error naming the item, never a silently different simulation.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace wimu::hostsim::spec {

struct Item {
  std::string_view text;   // the whole item, for messages
  std::string_view key;
  std::string_view value;  // empty when the item had no '='
  bool has_value = false;
};

// Splits at ',' (surrounding blanks trimmed; empty items skipped).
[[nodiscard]] std::vector<Item> split_items(std::string_view spec);
// Splits a value at ':' (no trimming inside).
[[nodiscard]] std::vector<std::string_view> split_fields(std::string_view value);

// Whole-field conversions; false on anything else.
bool parse_double(std::string_view text, double& out);
// Decimal or 0x-prefixed hexadecimal, within [0, max].
bool parse_unsigned(std::string_view text, std::uint64_t max, std::uint64_t& out);

}  // namespace wimu::hostsim::spec
