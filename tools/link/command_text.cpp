#include "tools/link/command_text.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "tools/cli/command_registry.hpp"

namespace wimu::tools {

namespace {

namespace protocol = fw::protocol;

template <typename T>
T parse_integer(const std::string& word, const char* what) {
  long long value = 0;
  const char* first = word.data();
  const char* last = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc{} || ptr != last) {
    throw Error(std::string{what} + ": '" + word + "' is not an integer");
  }
  if (value < static_cast<long long>(std::numeric_limits<T>::min()) ||
      value > static_cast<long long>(std::numeric_limits<T>::max())) {
    throw Error(std::string{what} + ": " + word + " does not fit the command's field");
  }
  return static_cast<T>(value);
}

void expect_arguments(const std::vector<std::string>& words, std::size_t count,
                      const char* usage) {
  if (words.size() != count + 1) {
    throw Error(std::string{"'"} + words[0] + "' takes " + usage);
  }
}

dsp::WhiteningCoefficientsQ29 filter_from_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw Error("filter: cannot open " + path);
  }
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw Error("filter: " + path + " is not valid JSON (" + e.what() + ")");
  }
  dsp::WhiteningCoefficientsQ29 c;
  for (const char* key : {"b0_q29", "b1_q29", "a1_q29"}) {
    if (!j.contains(key) || !j[key].is_number_integer()) {
      throw Error("filter: " + path + " has no integer '" + key + "' (write it with wimu design)");
    }
  }
  c.b0_q29 = j["b0_q29"].get<std::int32_t>();
  c.b1_q29 = j["b1_q29"].get<std::int32_t>();
  c.a1_q29 = j["a1_q29"].get<std::int32_t>();
  return c;
}

}  // namespace

protocol::Command parse_command_words(const std::vector<std::string>& words) {
  if (words.empty()) {
    throw Error("empty command");
  }
  const std::string& verb = words[0];
  if (verb == "method") {
    expect_arguments(words, 1, "one letter: A, B or C");
    dsp::Method method{};
    if (words[1].size() != 1 || !dsp::method_from_letter(words[1][0], method)) {
      throw Error("method: '" + words[1] + "' is not A, B or C");
    }
    return protocol::make_set_method(method);
  }
  if (verb == "ma") {
    expect_arguments(words, 1, "the moving-average length M");
    return protocol::make_set_ma_length(parse_integer<std::uint16_t>(words[1], "ma"));
  }
  if (verb == "oss") {
    expect_arguments(words, 1, "the oversampling setting 0..3");
    return protocol::make_set_oss(parse_integer<std::uint8_t>(words[1], "oss"));
  }
  if (verb == "p0") {
    expect_arguments(words, 1, "the reference pressure in Pa");
    return protocol::make_set_p0(parse_integer<std::int32_t>(words[1], "p0"));
  }
  if (verb == "filter") {
    if (words.size() == 2) {
      return protocol::make_set_filter(filter_from_json(words[1]));
    }
    expect_arguments(words, 3, "FILTER.json, or the three Q2.29 integers b0 b1 a1");
    dsp::WhiteningCoefficientsQ29 c;
    c.b0_q29 = parse_integer<std::int32_t>(words[1], "filter b0");
    c.b1_q29 = parse_integer<std::int32_t>(words[2], "filter b1");
    c.a1_q29 = parse_integer<std::int32_t>(words[3], "filter a1");
    return protocol::make_set_filter(c);
  }
  if (verb == "node") {
    expect_arguments(words, 1, "the CAN node id");
    return protocol::make_set_can_node_id(parse_integer<std::uint8_t>(words[1], "node"));
  }
  if (verb == "tperiod") {
    expect_arguments(words, 1, "the temperature period in samples");
    return protocol::make_set_temperature_period(parse_integer<std::uint16_t>(words[1], "tperiod"));
  }
  if (verb == "rezero" || verb == "info" || verb == "save") {
    expect_arguments(words, 0, "no argument");
    return verb == "rezero" ? protocol::make_rezero()
           : verb == "info" ? protocol::make_request_info()
                            : protocol::make_save_settings();
  }
  throw Error("unknown command '" + verb +
              "' (method, ma, oss, p0, filter, node, tperiod, rezero, info, save)");
}

std::vector<TimedCommand> read_commands_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw Error("cannot open commands file " + path);
  }
  std::vector<TimedCommand> commands;
  std::string line;
  int line_number = 0;
  double last_time_s = 0.0;
  while (std::getline(in, line)) {
    ++line_number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) {
      line.erase(hash);
    }
    std::istringstream words_in(line);
    std::vector<std::string> words;
    for (std::string w; words_in >> w;) {
      words.push_back(w);
    }
    if (words.empty()) {
      continue;
    }
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    TimedCommand timed;
    try {
      std::size_t used = 0;
      timed.time_s = std::stod(words[0], &used);
      if (used != words[0].size() || !std::isfinite(timed.time_s) || timed.time_s < 0.0) {
        throw Error("bad time");
      }
    } catch (const std::exception&) {
      throw Error(where + "'" + words[0] + "' is not a time in seconds");
    }
    if (timed.time_s < last_time_s) {
      throw Error(where + "times must not decrease");
    }
    last_time_s = timed.time_s;
    words.erase(words.begin());
    try {
      timed.command = parse_command_words(words);
    } catch (const Error& e) {
      throw Error(where + e.what());
    }
    timed.text = line;
    commands.push_back(timed);
  }
  return commands;
}

}  // namespace wimu::tools
