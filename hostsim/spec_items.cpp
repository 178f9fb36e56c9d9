#include "hostsim/spec_items.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace wimu::hostsim::spec {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::vector<Item> split_items(std::string_view spec) {
  std::vector<Item> items;
  while (!spec.empty()) {
    const std::size_t comma = spec.find(',');
    const std::string_view raw = trim(spec.substr(0, comma));
    spec = comma == std::string_view::npos ? std::string_view{} : spec.substr(comma + 1);
    if (raw.empty()) continue;
    Item item;
    item.text = raw;
    const std::size_t eq = raw.find('=');
    if (eq == std::string_view::npos) {
      item.key = raw;
    } else {
      item.key = trim(raw.substr(0, eq));
      item.value = trim(raw.substr(eq + 1));
      item.has_value = true;
    }
    items.push_back(item);
  }
  return items;
}

std::vector<std::string_view> split_fields(std::string_view value) {
  std::vector<std::string_view> fields;
  for (;;) {
    const std::size_t colon = value.find(':');
    fields.push_back(value.substr(0, colon));
    if (colon == std::string_view::npos) break;
    value = value.substr(colon + 1);
  }
  return fields;
}

bool parse_double(std::string_view text, double& out) {
  if (text.empty() || text.size() > 64) return false;
  const std::string buffer(text);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(buffer.c_str(), &end);
  if (errno != 0 || end != buffer.c_str() + buffer.size() || !std::isfinite(value)) return false;
  out = value;
  return true;
}

bool parse_unsigned(std::string_view text, std::uint64_t max, std::uint64_t& out) {
  if (text.empty() || text.size() > 24) return false;
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    base = 16;
    text.remove_prefix(2);
  }
  std::uint64_t value = 0;
  for (const char c : text) {
    std::uint64_t digit = 0;
    if (c >= '0' && c <= '9') {
      digit = static_cast<std::uint64_t>(c - '0');
    } else if (base == 16 && c >= 'a' && c <= 'f') {
      digit = static_cast<std::uint64_t>(c - 'a' + 10);
    } else if (base == 16 && c >= 'A' && c <= 'F') {
      digit = static_cast<std::uint64_t>(c - 'A' + 10);
    } else {
      return false;
    }
    const auto b = static_cast<std::uint64_t>(base);
    if (value > (max - digit) / b) return false;
    value = value * b + digit;
  }
  out = value;
  return true;
}

}  // namespace wimu::hostsim::spec
