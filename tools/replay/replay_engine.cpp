#include "tools/replay/replay_engine.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "drivers/bmp085/bmp085_calibration.hpp"
#include "firmware/app/telemetry_link.hpp"
#include "firmware/protocol/command.hpp"
#include "firmware/sample_flags.hpp"
#include "tools/cli/command_registry.hpp"
#include "tools/csv/csv_table.hpp"

namespace wimu::tools::replay {

namespace {

namespace protocol = fw::protocol;
namespace flags = fw::sample_flags;

// Driver bits the pipeline takes as input (bus health); out-of-range and compensation errors
// it decides itself, exactly as the application hands them over.
constexpr std::uint16_t kDriverInputBits = static_cast<std::uint16_t>(
    0x03FFu & ~static_cast<unsigned>(flags::kOutOfRange | flags::kCompensationError));
// Bits the application adds around the pipeline, taken from the unit's frame.
constexpr std::uint16_t kApplicationBits = flags::kTemperatureFresh | flags::kFramesDropped |
                                           flags::kSettingsDefault | flags::kFaultRecovered;

bool same_config(const fw::PipelineConfig& a, const fw::PipelineConfig& b) {
  return a.p0_pa == b.p0_pa && a.chain.method == b.chain.method &&
         a.chain.ma_length == b.chain.ma_length &&
         a.chain.whitening.b0_q29 == b.chain.whitening.b0_q29 &&
         a.chain.whitening.b1_q29 == b.chain.whitening.b1_q29 &&
         a.chain.whitening.a1_q29 == b.chain.whitening.a1_q29 &&
         a.chain.bias_samples == b.chain.bias_samples;
}

void configure_or_throw(fw::SamplePipeline& pipeline, const fw::PipelineConfig& config) {
  if (!pipeline.configure(config)) {
    throw Error("the configuration is out of range (method, MA length 1..256, a stable filter, "
                "p0 90000..110000 Pa)");
  }
}

void compare(const protocol::SampleMessage& unit, const protocol::SampleMessage& replayed,
             bool relative_known, ReplayResult& result) {
  std::ostringstream diff;
  auto field = [&](const char* name, long long u, long long r) {
    if (u != r) diff << (diff.tellp() > 0 ? ", " : "") << name << ": unit " << u << " replay " << r;
  };
  field("ut", unit.ut, replayed.ut);
  field("up", unit.up, replayed.up);
  field("oss", unit.oss, replayed.oss);
  field("method", static_cast<int>(unit.method), static_cast<int>(replayed.method));
  field("temperature_dc", unit.temperature_dc, replayed.temperature_dc);
  field("pressure_pa", unit.pressure_pa, replayed.pressure_pa);
  field("altitude_q16_m", unit.altitude_q16_m, replayed.altitude_q16_m);
  std::uint16_t flag_mask = 0xFFFF;
  if (relative_known) {
    field("relative_q16_m", unit.relative_q16_m, replayed.relative_q16_m);
  } else {
    flag_mask = static_cast<std::uint16_t>(~flags::kRelativeNotValid);
    ++result.relative_unverifiable;
  }
  field("flags", unit.flags & flag_mask, replayed.flags & flag_mask);
  ++result.compared;
  if (diff.tellp() > 0) {
    ++result.mismatches;
    if (result.first_mismatches.size() < 20) {
      result.first_mismatches.push_back(Mismatch{unit.sample_index, diff.str()});
    }
  }
}

}  // namespace

fw::PipelineConfig pipeline_config_for(const fw::settings::Settings& settings,
                                       const ReplayOverrides& overrides) {
  fw::PipelineConfig config;
  config.p0_pa = overrides.p0_pa.value_or(settings.p0_pa);
  config.chain.method = overrides.method.value_or(settings.method);
  config.chain.ma_length = overrides.ma_length.value_or(settings.ma_length);
  config.chain.whitening = overrides.whitening.value_or(settings.whitening);
  return config;
}

ReplayResult replay_capture(const capture::Capture& capture, const ReplayOverrides& overrides,
                            bool verify) {
  if (verify && overrides.any()) {
    throw Error("--verify recomputes what the unit sent; it takes no --method, --ma, --filter "
                "or --p0-pa");
  }
  ReplayResult result;
  result.input_kind = "capture";
  fw::SamplePipeline pipeline;
  fw::PipelineConfig current = pipeline_config_for(fw::settings::Settings{}, overrides);
  configure_or_throw(pipeline, current);
  bool calibrated = false;
  drivers::Bmp085Calibration calibration{};
  std::optional<std::uint32_t> last_index;
  bool chain_known = true;  // false after a lost sample, until the chain is reset

  for (const capture::DecodedMessage& decoded : capture.messages) {
    if (const auto* info = std::get_if<protocol::InfoMessage>(&decoded.message)) {
      result.sample_rate_hz = info->sample_rate_hz;
      if (info->calibration_valid) {
        const auto cal = drivers::calibration_from_words(info->calibration_words);
        std::uint16_t a[drivers::kCalibrationWords];
        std::uint16_t b[drivers::kCalibrationWords];
        drivers::calibration_to_words(cal, a);
        drivers::calibration_to_words(calibration, b);
        if (!calibrated || !std::equal(std::begin(a), std::end(a), std::begin(b))) {
          calibration = cal;
          pipeline.set_calibration(calibration);
          calibrated = true;
        }
        result.info = *info;
      }
      const fw::PipelineConfig next = pipeline_config_for(info->settings, overrides);
      if (!same_config(next, current)) {
        configure_or_throw(pipeline, next);
        current = next;
        chain_known = true;  // the unit reset its chain here too
      }
      continue;
    }
    if (const auto* reply = std::get_if<protocol::ReplyMessage>(&decoded.message)) {
      if (reply->command_id == static_cast<std::uint8_t>(protocol::CommandId::rezero) &&
          reply->status == protocol::ReplyStatus::ok) {
        pipeline.rezero();
      }
      continue;
    }
    const auto* sent = std::get_if<protocol::SampleMessage>(&decoded.message);
    if (sent == nullptr) {
      continue;
    }
    if (last_index && sent->sample_index != *last_index + 1) {
      chain_known = false;  // a sample the chain should have seen is missing
    }
    last_index = sent->sample_index;

    protocol::SampleMessage out;
    if ((sent->flags & flags::kSensorNotReady) != 0 || !calibrated) {
      // The unit had no calibrated sensor: it computed nothing, and neither does the replay.
      out = *sent;
    } else {
      fw::RawSample raw;
      raw.ut = sent->ut;
      raw.up = sent->up;
      raw.oss = sent->oss;
      raw.health = static_cast<std::uint16_t>(sent->flags & kDriverInputBits);
      fw::SampleRecord record = pipeline.process(sent->sample_index, raw);
      record.flags |= static_cast<std::uint16_t>(sent->flags & kApplicationBits);
      out = fw::to_message(record);
    }
    if (verify) {
      compare(*sent, out, chain_known, result);
    }
    ReplayedSample replayed;
    replayed.sample = out;
    replayed.t_s = static_cast<double>(out.sample_index) / result.sample_rate_hz;
    result.samples.push_back(replayed);
  }
  return result;
}

namespace {

// "bmp085 calibration: ac1=408 ac2=-72 ... md=2868" -> calibration. Throws with file:line.
drivers::Bmp085Calibration parse_calibration_comment(const csv::CsvTable& table) {
  for (const csv::CsvComment& comment : table.comments()) {
    const std::string prefix = "bmp085 calibration:";
    if (comment.text.compare(0, prefix.size(), prefix) != 0) {
      continue;
    }
    const std::string where = table.source() + ":" + std::to_string(comment.line) + ": ";
    static const char* const kNames[drivers::kCalibrationWords] = {
        "ac1", "ac2", "ac3", "ac4", "ac5", "ac6", "b1", "b2", "mb", "mc", "md"};
    long values[drivers::kCalibrationWords];
    bool seen[drivers::kCalibrationWords] = {};
    std::istringstream in(comment.text.substr(prefix.size()));
    for (std::string item; in >> item;) {
      const auto eq = item.find('=');
      bool known = false;
      for (std::size_t i = 0; i < drivers::kCalibrationWords && eq != std::string::npos; ++i) {
        if (item.compare(0, eq, kNames[i]) == 0 && eq == std::string(kNames[i]).size()) {
          char* end = nullptr;
          const std::string value = item.substr(eq + 1);
          values[i] = std::strtol(value.c_str(), &end, 10);
          const bool unsigned_word = i >= 3 && i <= 5;
          const long lo = unsigned_word ? 0 : -32768;
          const long hi = unsigned_word ? 65535 : 32767;
          if (value.empty() || *end != '\0' || values[i] < lo || values[i] > hi) {
            throw Error(where + "calibration value '" + item + "' is not a " +
                        (unsigned_word ? "16-bit unsigned" : "16-bit signed") + " integer");
          }
          seen[i] = known = true;
        }
      }
      if (!known) {
        throw Error(where + "unknown calibration item '" + item + "'");
      }
    }
    std::uint16_t words[drivers::kCalibrationWords];
    for (std::size_t i = 0; i < drivers::kCalibrationWords; ++i) {
      if (!seen[i]) {
        throw Error(where + "calibration comment lacks " + kNames[i]);
      }
      words[i] = static_cast<std::uint16_t>(values[i] & 0xFFFF);
    }
    const int bad = drivers::first_invalid_calibration_word(words);
    if (bad >= 0) {
      throw Error(where + "calibration " + kNames[bad] +
                  " is 0x0000 or 0xFFFF, which a good EEPROM read never gives");
    }
    return drivers::calibration_from_words(words);
  }
  throw Error(table.source() + ": a raw CSV needs the '# bmp085 calibration: ac1=... md=...' "
              "comment line");
}

bool is_capture_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error("cannot open " + path);
  }
  char buffer[512];
  in.read(buffer, sizeof buffer);
  const std::streamsize n = in.gcount();
  if (n == 0) {
    throw Error(path + " is empty");
  }
  // A capture is binary and full of 0x00 delimiters; CSV text never holds a NUL.
  for (std::streamsize i = 0; i < n; ++i) {
    if (buffer[i] == '\0') return true;
  }
  return false;
}

ReplayResult replay_raw_csv(const csv::CsvTable& table, const ReplayOverrides& overrides) {
  ReplayResult result;
  result.input_kind = "raw CSV";
  const auto calibration = parse_calibration_comment(table);
  fw::SamplePipeline pipeline;
  configure_or_throw(pipeline, pipeline_config_for(fw::settings::Settings{}, overrides));
  pipeline.set_calibration(calibration);
  const std::size_t c_t = table.column("t_s");
  const std::size_t c_oss = table.column("oss");
  const std::size_t c_ut = table.column("ut");
  const std::size_t c_up = table.column("up");
  const auto c_seq = table.find_column("seq");
  const auto c_flags = table.find_column("flags");
  double last_t = -INFINITY;
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    const double t_s = table.number(row, c_t);
    if (t_s < last_t) {
      table.fail(row, "t_s goes backwards (" + std::to_string(t_s) + " after " +
                          std::to_string(last_t) + ")");
    }
    last_t = t_s;
    std::uint32_t index = static_cast<std::uint32_t>(row);
    if (c_seq && !table.is_empty(row, *c_seq)) {
      const std::int64_t seq = table.integer(row, *c_seq);
      if (seq < 0 || seq > 0xFFFFFFFFll) table.fail(row, "seq out of range");
      index = static_cast<std::uint32_t>(seq);
    }
    fw::RawSample raw;
    std::uint16_t sent_flags = 0;
    if (c_flags && !table.is_empty(row, *c_flags)) {
      const std::int64_t f = table.integer(row, *c_flags);
      if (f < 0 || f > 0xFFFF) table.fail(row, "flags must be a 16-bit mask");
      sent_flags = static_cast<std::uint16_t>(f);
    }
    fw::SampleRecord record;
    if (table.is_empty(row, c_ut) || table.is_empty(row, c_up)) {
      // A sample the unit had no reading for (a samples CSV writes such fields empty).
      record.sample_index = index;
      record.flags = static_cast<std::uint16_t>(sent_flags | flags::kNoData |
                                                flags::kRelativeNotValid);
    } else {
      const std::int64_t oss = table.integer(row, c_oss);
      const std::int64_t ut = table.integer(row, c_ut);
      const std::int64_t up = table.integer(row, c_up);
      if (oss < 0 || oss > 3) table.fail(row, "oss must be 0..3");
      if (ut < 0 || ut > 65535) table.fail(row, "ut must be 0..65535");
      if (up < 0 || up >= (1ll << (16 + oss))) {
        table.fail(row, "up must be 0.." + std::to_string((1ll << (16 + oss)) - 1) +
                            " at oss " + std::to_string(oss));
      }
      raw.ut = static_cast<std::uint16_t>(ut);
      raw.up = static_cast<std::uint32_t>(up);
      raw.oss = static_cast<std::uint8_t>(oss);
      raw.health = static_cast<std::uint16_t>(sent_flags & kDriverInputBits);
      record = pipeline.process(index, raw);
      record.flags |= static_cast<std::uint16_t>(sent_flags & kApplicationBits);
    }
    ReplayedSample replayed;
    replayed.sample = fw::to_message(record);
    replayed.t_s = t_s;
    result.samples.push_back(replayed);
  }
  protocol::InfoMessage info;
  drivers::calibration_to_words(calibration, info.calibration_words);
  info.calibration_valid = true;
  result.info = info;
  return result;
}

ReplayResult replay_pressure_csv(const csv::CsvTable& table, const ReplayOverrides& overrides) {
  ReplayResult result;
  result.input_kind = "pressure CSV";
  fw::SamplePipeline pipeline;
  configure_or_throw(pipeline, pipeline_config_for(fw::settings::Settings{}, overrides));
  const std::size_t c_t = table.column("t_s");
  const std::size_t c_p = table.column("pressure_pa");
  const auto c_temp = table.find_column("temperature_c");
  double last_t = -INFINITY;
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    const double t_s = table.number(row, c_t);
    if (t_s < last_t) {
      table.fail(row, "t_s goes backwards");
    }
    last_t = t_s;
    const double pressure = table.number(row, c_p);
    if (pressure < 0.0 || pressure > 2.0e6) {
      table.fail(row, "pressure_pa " + std::to_string(pressure) + " is not a pressure");
    }
    double temperature_c = 25.0;  // only used for the range check when absent
    if (c_temp) {
      temperature_c = table.number(row, *c_temp);
      if (temperature_c < -300.0 || temperature_c > 3000.0) {
        table.fail(row, "temperature_c out of any range");
      }
    }
    // The firmware works in whole pascals and tenths of a degree, as the BMP085 reports them.
    const auto pressure_pa = static_cast<std::int32_t>(std::lround(pressure));
    const auto temperature_dc = static_cast<std::int32_t>(std::lround(temperature_c * 10.0));
    const fw::SampleRecord record = pipeline.process_compensated(
        static_cast<std::uint32_t>(row), temperature_dc, pressure_pa);
    ReplayedSample replayed;
    replayed.sample = fw::to_message(record);
    replayed.t_s = t_s;
    replayed.has_raw = false;
    result.samples.push_back(replayed);
  }
  return result;
}

}  // namespace

ReplayResult replay_file(const std::string& path, const ReplayOverrides& overrides, bool verify) {
  if (is_capture_file(path)) {
    const capture::Capture capture = capture::read_capture_file(path);
    return replay_capture(capture, overrides, verify);
  }
  if (verify) {
    throw Error("--verify needs a capture (the unit's own frames to compare with); " + path +
                " is a CSV file");
  }
  const csv::CsvTable table = csv::read_csv_file(path);
  if (table.has_column("ut") && table.has_column("up")) {
    return replay_raw_csv(table, overrides);
  }
  if (table.has_column("pressure_pa")) {
    return replay_pressure_csv(table, overrides);
  }
  throw Error(path + ": neither a raw CSV (t_s,oss,ut,up) nor a pressure CSV (t_s,pressure_pa)");
}

}  // namespace wimu::tools::replay
