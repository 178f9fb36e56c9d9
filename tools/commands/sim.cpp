// `wimu sim --scenario NAME [--seconds S] [--seed N] [--oss K] [--method A|B|C] [--ma M]
//          [--filter FILTER.json] [--p0-pa P] [--out CAPTURE] [--truth TRUTH.csv]
//          [--faults SPEC] [--noise SPEC] [--commands FILE] [--link-bytes N]
//          [--realtime [--speed X]] [--pty] [--can IFACE] [--candump FILE]`
//
// Runs the firmware application on the PC against the simulated BMP085 and writes the exact
// byte stream the unit would send over its UART. Same seed, same bytes. The settings given
// here are stored in the simulated unit's flash before it boots, as a configured unit would
// have them; --commands then changes them on the way, at simulated times.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "firmware/protocol/command.hpp"
#include "firmware/settings/settings_store.hpp"
#include "firmware/settings/settings_validation.hpp"
#include "hostsim/candump_writer.hpp"
#include "hostsim/fault_plan.hpp"
#include "hostsim/noise_model.hpp"
#include "hostsim/pty_link.hpp"
#include "hostsim/simulated_unit.hpp"
#include "hostsim/socketcan_bus.hpp"
#include "hostsim/truth_csv.hpp"
#include "tools/cli/command_registry.hpp"
#include "tools/link/command_text.hpp"

namespace {

using namespace wimu;
using namespace wimu::tools;

struct Options {
  std::string scenario = "stairs";
  std::optional<double> seconds;
  std::uint64_t seed = 1;
  std::optional<unsigned> oss;
  std::string method;
  std::optional<std::uint16_t> ma;
  std::string filter;
  std::optional<std::int32_t> p0_pa;
  std::string out;
  std::string truth;
  std::string faults;
  std::string noise;
  std::string commands;
  std::size_t link_bytes = 0;
  bool realtime = false;
  double speed = 1.0;
  bool pty = false;
  std::string can;
  std::string candump;
};

// The unit's CAN output is made after the unit (the candump writer needs its clock).
class CanForwarder final : public bsp::CanBus {
 public:
  bool send(const bsp::CanFrame& frame) override { return target != nullptr && target->send(frame); }
  bool receive(bsp::CanFrame& frame) override { return target != nullptr && target->receive(frame); }
  [[nodiscard]] bsp::CanErrorCounters counters() const override {
    return target != nullptr ? target->counters() : bsp::CanErrorCounters{};
  }
  bsp::CanBus* target = nullptr;
};

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_sim_signal(int) { g_stop = 1; }

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr && f != stdout) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File open_output(const std::string& path, const char* what) {
  if (path == "-") return File(stdout);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw Error(std::string{"cannot write "} + what + " " + path);
  return File(f);
}

fw::settings::Settings initial_settings(const Options& opt) {
  fw::settings::Settings s;
  std::vector<fw::protocol::Command> changes;
  if (opt.oss) changes.push_back(fw::protocol::make_set_oss(static_cast<std::uint8_t>(*opt.oss)));
  if (!opt.method.empty()) changes.push_back(parse_command_words({"method", opt.method}));
  if (opt.ma) changes.push_back(fw::protocol::make_set_ma_length(*opt.ma));
  if (!opt.filter.empty()) changes.push_back(parse_command_words({"filter", opt.filter}));
  if (opt.p0_pa) changes.push_back(fw::protocol::make_set_p0(*opt.p0_pa));
  for (const auto& c : changes) fw::protocol::apply_to_settings(c, s);
  switch (fw::settings::check_settings(s)) {
    case fw::settings::SettingStatus::ok:
      break;
    case fw::settings::SettingStatus::oss_exceeds_sample_period:
      throw Error("--oss " + std::to_string(s.oss) +
                  ": the conversions do not fit the 20 ms sample period at 50 Hz (use 0..2)");
    case fw::settings::SettingStatus::out_of_range:
      throw Error("a setting is out of range (oss 0..2, MA 1..256, a stable filter, "
                  "p0 90000..110000 Pa)");
  }
  return s;
}

int run(const Options& opt) {
  hostsim::SimulatedUnitConfig config;
  if (!hostsim::parse_scenario_kind(opt.scenario, config.scenario)) {
    throw Error("unknown scenario '" + opt.scenario + "' (static, stairs, circle, fall)");
  }
  config.seed = opt.seed;
  std::string error;
  if (!opt.faults.empty() && !hostsim::parse_fault_plan(opt.faults, config.faults, error)) {
    throw Error("--faults: " + error);
  }
  if (!opt.noise.empty() && (!hostsim::parse_noise_parameters(opt.noise, config.sensor.noise, error) ||
                             !hostsim::validate(config.sensor.noise, error))) {
    throw Error("--noise: " + error);
  }
  config.link.capacity_bytes = opt.link_bytes;
  config.link.keep_in_memory = false;
  config.realtime = opt.realtime || opt.pty;
  config.realtime_speed = opt.speed;
  if (!(opt.speed > 0.0)) throw Error("--speed must be positive");
  const fw::settings::Settings settings = initial_settings(opt);
  std::vector<TimedCommand> commands;
  if (!opt.commands.empty()) commands = read_commands_file(opt.commands);
  if (opt.out.empty() && !opt.pty && opt.can.empty() && opt.candump.empty()) {
    throw Error("say where the unit's output goes: --out CAPTURE (- for stdout), --pty, --can "
                "IFACE or --candump FILE");
  }
  if (opt.pty && !commands.empty()) {
    throw Error("--commands and --pty: with a pty the commands come from the host on the pty");
  }

  CanForwarder can_forwarder;
  if (!opt.can.empty() || !opt.candump.empty()) config.can = &can_forwarder;

  std::unique_ptr<hostsim::PtyLink> pty;
  if (opt.pty) {
    pty = std::make_unique<hostsim::PtyLink>();
    if (!pty->open(error)) throw Error("--pty: " + error);
  }
  hostsim::SimulatedUnit unit(config, pty.get());

  std::unique_ptr<hostsim::SocketCanBus> socketcan;
  std::unique_ptr<hostsim::CandumpWriter> candump;
  try {
    if (!opt.can.empty()) {
      socketcan = std::make_unique<hostsim::SocketCanBus>(opt.can);
      can_forwarder.target = socketcan.get();
    } else if (!opt.candump.empty()) {
      candump = std::make_unique<hostsim::CandumpWriter>(opt.candump, unit.clock());
      can_forwarder.target = candump.get();
    }
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
  if (!opt.can.empty() && !opt.candump.empty()) {
    throw Error("give --can or --candump, not both");
  }

  // A configured unit: its settings are in flash before it boots.
  fw::settings::SettingsStore store(unit.flash());
  if (store.save(settings) != fw::settings::StoreStatus::ok) {
    throw Error("could not store the settings in the simulated flash");
  }

  File capture;
  if (!opt.out.empty()) {
    capture = open_output(opt.out, "capture");
    unit.link().set_sink(capture.get());
  }
  File truth_file;
  std::unique_ptr<hostsim::TruthCsvWriter> truth;
  if (!opt.truth.empty()) {
    if (opt.truth == "-" && opt.out == "-") throw Error("--truth and --out cannot both be stdout");
    truth_file = open_output(opt.truth, "truth CSV");
    truth = std::make_unique<hostsim::TruthCsvWriter>(truth_file.get());
    unit.set_truth_writer(truth.get());
  }
  std::uint16_t sequence = 1;
  for (const TimedCommand& c : commands) {
    std::uint8_t frame[fw::protocol::kMaxWireFrameBytes];
    const std::size_t n = fw::protocol::encode_command_frame(sequence++, c.command, frame, sizeof frame);
    unit.schedule_bytes(static_cast<std::uint64_t>(c.time_s * 1e6 + 0.5),
                        std::vector<std::uint8_t>(frame, frame + n));
  }

  const double seconds = opt.seconds.value_or(unit.scenario().default_duration_s());
  if (!(seconds > 0.0) || seconds > 7.0 * 86400.0) {
    throw Error("--seconds must be in (0, 604800]");
  }
  const auto end_us = static_cast<std::uint64_t>(seconds * 1e6 + 0.5);
  if (pty) {
    std::fprintf(stderr, "wimu sim: unit on %s (scenario %s, %.0f s); Ctrl-C stops\n",
                 pty->slave_path().c_str(), opt.scenario.c_str(), seconds);
    std::fflush(stderr);
  }
  g_stop = 0;
  std::signal(SIGINT, on_sim_signal);
  std::signal(SIGTERM, on_sim_signal);
  // Run in slices so a signal (or a pty run) stops promptly; the byte stream is the same.
  constexpr std::uint64_t kSliceUs = 100000;
  for (std::uint64_t t = 0; t < end_us && g_stop == 0;) {
    t = std::min(end_us, t + kSliceUs);
    unit.run_until(t);
    if (pty) pty->flush();
  }
  if (capture && std::fflush(capture.get()) != 0) throw Error("writing the capture failed");
  if (!unit.link().sink_ok()) throw Error("writing the capture failed");
  if (truth && !truth->ok()) throw Error("writing the truth CSV failed");
  if (candump) candump->close();
  std::fprintf(stderr, "wimu sim: %s, %.1f s simulated, %u samples, %llu bytes\n",
               opt.scenario.c_str(), static_cast<double>(unit.clock().now_us64()) / 1e6,
               unit.app().samples_produced(),
               static_cast<unsigned long long>(unit.link().bytes_written()));
  return 0;
}

}  // namespace

WIMU_COMMAND(sim, "Run the firmware on the PC against the simulated BMP085 (writes the UART byte stream)",
             [](CLI::App& cmd) -> CommandRun {
               auto opt = std::make_shared<Options>();
               cmd.add_option("--scenario", opt->scenario, "static, stairs, circle or fall")
                   ->capture_default_str();
               cmd.add_option("--seconds", opt->seconds, "simulated duration (default: the scenario's)");
               cmd.add_option("--seed", opt->seed, "noise and fault seed (same seed, same bytes)")
                   ->capture_default_str();
               cmd.add_option("--oss", opt->oss, "oversampling 0..2 (3 does not fit 50 Hz)");
               cmd.add_option("--method", opt->method, "A, B or C")
                   ->check(CLI::IsMember({"A", "B", "C", "a", "b", "c"}));
               cmd.add_option("--ma", opt->ma, "moving-average length 1..256");
               cmd.add_option("--filter", opt->filter, "whitening filter JSON (wimu design)");
               cmd.add_option("--p0-pa", opt->p0_pa, "reference pressure, 90000..110000 Pa");
               cmd.add_option("--out", opt->out, "capture file for the UART byte stream (- = stdout)");
               cmd.add_option("--truth", opt->truth, "truth CSV (t_s,height_m,pressure_pa,temperature_c,plateau)");
               cmd.add_option("--faults", opt->faults,
                              "fault plan, e.g. nack=0.02,stuck=30:5,disappear=60:10,"
                              "calword=3:0xFFFF,late=90:5,frozen=120:10");
               cmd.add_option("--noise", opt->noise, "noise parameters, e.g. tau=0.7,sigma_c=0.27,sigma_u=0.47");
               cmd.add_option("--commands", opt->commands, "timed commands file ('10.0 rezero', '30 method C')");
               cmd.add_option("--link-bytes", opt->link_bytes,
                              "bound the UART transmit buffer (bytes; drains at 115200 baud)");
               cmd.add_flag("--realtime", opt->realtime, "pace the simulation against the wall clock");
               cmd.add_option("--speed", opt->speed, "real-time speed factor")->capture_default_str();
               cmd.add_flag("--pty", opt->pty, "serve the unit on a pseudo-terminal (implies --realtime)");
               cmd.add_option("--can", opt->can, "also publish the CAN frames on this SocketCAN interface");
               cmd.add_option("--candump", opt->candump, "also write the CAN frames as a candump log");
               return [opt] { return run(*opt); };
             });
