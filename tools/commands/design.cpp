// `wimu design MODEL.json [--fs 50] [--unity-hz 25 | --dc] [--out FILTER.json]`: the whitening
// filter for an identified noise model (dsp/design/whitening_design.hpp), as doubles and as the
// firmware's Q2.29 coefficients. FILTER.json keys: docs/identification.md.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "dsp/design/whitening_design.hpp"
#include "tools/cli/command_registry.hpp"
#include "tools/cli/option_checks.hpp"
#include "tools/link/command_text.hpp"
#include "tools/output/atomic_file.hpp"
#include "tools/output/file_paths.hpp"
#include "tools/identify/model_json.hpp"

namespace {

struct Options {
  std::string model;
  std::string out;
  double fs_hz = 50.0;
  double unity_hz = 25.0;
  bool dc = false;
};

int run(const Options& o) {
  using namespace wimu::dsp::design;
  wimu::tools::output::refuse_overlapping_paths({{"MODEL", o.model}}, {{"--out", o.out}});
  if (!o.dc && !(o.unity_hz <= o.fs_hz / 2.0)) {
    throw wimu::tools::Error("--unity-hz " + wimu::tools::cli::format_limit(o.unity_hz) + " is above the Nyquist "
                             "frequency: give a value in (0, " + wimu::tools::cli::format_limit(o.fs_hz / 2.0) +
                             "] Hz for --fs " + wimu::tools::cli::format_limit(o.fs_hz));
  }
  const NoiseModel model = wimu::tools::identify::read_model_json(o.model);
  WhiteningDesignOptions options{o.fs_hz, o.dc ? 0.0 : o.unity_hz};
  WhiteningDesign d;
  try {
    d = design_whitening(model, options);
  } catch (const std::invalid_argument& e) {
    throw wimu::tools::Error(o.model + ": " + e.what());
  }
  std::printf("model: tau %.4f s, sigma_c %.4f m, sigma_u %.4f m (white std at %.3f s)\n", model.tau_s, model.sigma_c_m,
              model.sigma_u_m, model.sigma_u_period_s);
  std::printf("W(s) = (1 + s tau)/(1 + s tau k): k = %.5f, zero %.4f Hz, pole %.4f Hz (%.2f octaves apart)\n", d.k,
              d.zero_hz, d.pole_hz, std::log2(d.pole_hz / d.zero_hz));
  std::printf("bilinear at %.1f Hz, unity gain at %s: y = b0 x + b1 x1 - a1 y1\n", o.fs_hz,
              o.dc ? "DC" : (std::to_string(options.unity_gain_hz) + " Hz").c_str());
  std::printf("  b0 = %.9f  b1 = %.9f  a1 = %.9f  (digital zero %.6f, pole %.6f)\n", d.coefficients.b0, d.coefficients.b1,
              d.coefficients.a1, d.zero_z, d.pole_z);
  std::printf("  DC gain %.5f, gain at %.1f Hz %.5f\n", d.dc_gain, o.fs_hz / 2, d.nyquist_gain);
  // The quantised filter must also be one the unit accepts (DC gain range, settings_validation).
  std::string unit_problem;
  if (d.q29_usable) unit_problem = wimu::tools::whitening_problem(d.q29);
  if (!unit_problem.empty()) {
    d.q29_usable = false;
    d.q29_problem = unit_problem.c_str();
  }
  if (d.q29_usable) {
    std::printf("  Q2.29: b0 = %d  b1 = %d  a1 = %d  (DC gain as quantised %.6f)\n", d.q29.b0_q29, d.q29.b1_q29,
                d.q29.a1_q29, d.q29_dc_gain);
  } else {
    std::fprintf(stderr, "wimu design: warning: no Q2.29 form for the firmware: %s\n", d.q29_problem);
  }
  nlohmann::json j;
  j["fs_hz"] = o.fs_hz;
  j["unity_gain_hz"] = options.unity_gain_hz;
  j["tau_s"] = model.tau_s;
  j["sigma_c_m"] = model.sigma_c_m;
  j["sigma_u_m"] = model.sigma_u_m;
  j["sigma_u_period_s"] = model.sigma_u_period_s;
  j["k"] = d.k;
  j["zero_hz"] = d.zero_hz;
  j["pole_hz"] = d.pole_hz;
  j["dc_gain"] = d.dc_gain;
  j["nyquist_gain"] = d.nyquist_gain;
  j["b0"] = d.coefficients.b0;
  j["b1"] = d.coefficients.b1;
  j["a1"] = d.coefficients.a1;
  j["q29_usable"] = d.q29_usable;
  if (d.q29_usable) {
    j["b0_q29"] = d.q29.b0_q29;
    j["b1_q29"] = d.q29.b1_q29;
    j["a1_q29"] = d.q29.a1_q29;
    j["q29_dc_gain"] = d.q29_dc_gain;
  } else {
    j["q29_problem"] = d.q29_problem;
  }
  wimu::tools::output::AtomicFile out(o.out.empty() ? "-" : o.out, "filter JSON");
  out.write(j.dump(2) + "\n");
  out.commit();
  return 0;
}

}  // namespace

WIMU_COMMAND(design, "whitening filter for an identified noise model (doubles and Q2.29)",
             [](CLI::App& cmd) -> wimu::tools::CommandRun {
               auto o = std::make_shared<Options>();
               cmd.add_option("MODEL", o->model, "model JSON from wimu identify")->required();
               cmd.add_option("--fs", o->fs_hz, "sample rate of the filter [Hz]")
                   ->check(wimu::tools::cli::real_in(0.0, 1e6, true));
               auto* unity = cmd.add_option("--unity-hz", o->unity_hz, "frequency of unity gain [Hz]")
                                 ->check(wimu::tools::cli::real_in(0.0, 1e6, true));
               cmd.add_flag("--dc", o->dc, "unity gain at DC (keeps step heights)")->excludes(unity);
               cmd.add_option("--out", o->out, "write the filter JSON here (default stdout)");
               return [o] { return run(*o); };
             });
