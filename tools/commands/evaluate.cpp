// `wimu evaluate --truth TRUTH.csv --estimate SAMPLES.csv [--estimate ...] [--plot PNG]`: RMSE
// against the truth, per-plateau mean and SD, and the delay of best alignment of each estimate
// (tools/identify/evaluation.hpp).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "tools/cli/command_registry.hpp"
#include "tools/cli/option_checks.hpp"
#include "tools/output/file_paths.hpp"
#include "tools/identify/evaluation.hpp"
#include "tools/plot/plot.hpp"

namespace {

using namespace wimu::tools;
using namespace wimu::tools::identify;

struct Options {
  std::string truth;
  std::vector<std::string> estimates;
  std::string plot;
  double max_lag_s = 3.0;
};

int run(const Options& o) {
  std::vector<output::NamedPath> inputs{{"--truth", o.truth}};
  for (const auto& e : o.estimates) inputs.push_back({"--estimate", e});
  output::refuse_overlapping_paths(inputs, {{"--plot", o.plot}});
  const TruthTrack truth = read_truth_csv(o.truth);
  plot::Figure figure;
  figure.title = "Tracking against the truth";
  figure.x_label = "time [s]";
  figure.y_label = "relative altitude [m]";
  figure.series.push_back(plot::Series{"truth", truth.t_s, truth.height_m, "lines lw 2"});
  for (const auto& path : o.estimates) {
    const EstimateTrack est = read_estimate_csv(path);
    const Evaluation ev = evaluate(truth, est, o.max_lag_s);
    const std::string label = est.method.empty() ? path : "method " + est.method + " (" + path + ")";
    std::printf("%s\n", label.c_str());
    std::printf("  samples %zu (skipped: %zu flagged not valid, %zu empty, %zu outside the truth)\n", ev.samples,
                est.skipped_flagged, est.skipped_missing, ev.outside_truth);
    std::printf("  rmse_m=%.4f bias_m=%.4f (truth RMS %.4f m: an estimate of 0 scores that)\n", ev.rmse_m, ev.bias_m,
                ev.truth_rms_m);
    std::printf("  lag_s=%.3f (delay of best alignment, searched 0..%.1f s), rmse at that lag %.4f m\n", ev.best_lag_s,
                o.max_lag_s, ev.rmse_at_best_lag_m);
    if (!ev.plateaus.empty()) {
      std::printf("  plateau  reference_m  mean_m    sd_m  samples\n");
      for (const auto& p : ev.plateaus) {
        std::printf("  %7d  %11.3f  %6.3f  %6.3f  %7zu\n", p.plateau, p.reference_m, p.mean_m, p.sd_m, p.samples);
      }
    }
    figure.series.push_back(plot::Series{label, est.t_s, est.relative_m, "lines"});
  }
  if (!o.plot.empty()) {
    plot::write_png(figure, o.plot);
    std::printf("plot: %s\n", o.plot.c_str());
  }
  return 0;
}

}  // namespace

WIMU_COMMAND(evaluate, "RMSE, plateau statistics and lag of estimates against the truth",
             [](CLI::App& cmd) -> wimu::tools::CommandRun {
               auto o = std::make_shared<Options>();
               cmd.add_option("--truth", o->truth, "truth CSV from wimu sim")->required();
               cmd.add_option("--estimate", o->estimates, "samples CSV (repeat for several methods)")->required();
               cmd.add_option("--plot", o->plot, "write a PNG of the tracking against the truth");
               cmd.add_option("--max-lag-s", o->max_lag_s, "longest delay searched [s]")->check(wimu::tools::cli::real_in(0.0, 60.0, false));
               return [o] { return run(*o); };
             });
