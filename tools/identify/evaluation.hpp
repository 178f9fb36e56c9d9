// `wimu evaluate`: an estimate (samples CSV from sim or replay: t_s, relative_m, flags) against
// the truth (truth CSV: t_s, height_m, plateau). The truth is interpolated linearly to each
// estimate time; samples flagged kNoData or kRelativeNotValid (firmware/sample_flags.hpp) or
// outside the truth's time span are skipped. Plateau statistics group the samples whose nearest
// truth sample has plateau >= 0. The lag is the delay of the estimate (a whole number of its
// sample periods, 0..max_lag) that minimises the RMSE.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace wimu::tools::identify {

struct TruthTrack {
  std::vector<double> t_s;
  std::vector<double> height_m;
  std::vector<int> plateau;  // -1 while moving (or when the column is absent)
};

struct EstimateTrack {
  std::string method;  // from the `method` column when present
  std::vector<double> t_s;
  std::vector<double> relative_m;
  std::size_t skipped_flagged = 0;
  std::size_t skipped_missing = 0;
};

// Throw wimu::tools::Error naming the file and line on bad input.
TruthTrack read_truth_csv(const std::string& path);
EstimateTrack read_estimate_csv(const std::string& path);

struct PlateauStats {
  int plateau = 0;
  double reference_m = 0.0;  // mean true height over the plateau's samples
  double mean_m = 0.0;
  double sd_m = 0.0;
  std::size_t samples = 0;
};

struct Evaluation {
  std::size_t samples = 0;     // compared at lag 0
  std::size_t outside_truth = 0;
  double rmse_m = 0.0;         // at lag 0
  double bias_m = 0.0;         // mean(estimate - truth) at lag 0
  double truth_rms_m = 0.0;    // RMS of the true height (what an estimator of 0 would score)
  double best_lag_s = 0.0;
  double rmse_at_best_lag_m = 0.0;
  std::vector<PlateauStats> plateaus;
};

Evaluation evaluate(const TruthTrack& truth, const EstimateTrack& estimate, double max_lag_s = 3.0);

}  // namespace wimu::tools::identify
