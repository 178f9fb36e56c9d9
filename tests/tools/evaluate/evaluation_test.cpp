// `wimu evaluate`'s arithmetic on tracks whose errors are known by construction.
#include "tools/identify/evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "firmware/sample_flags.hpp"
#include "tools/cli/command_registry.hpp"

namespace wimu::tools::identify {
namespace {

// Truth: stairs 0 / 1.7 m plateaus of 10 s joined by 2 s ramps, at 50 Hz.
TruthTrack stairs() {
  TruthTrack t;
  for (int k = 0; k <= 50 * 22; ++k) {
    const double ts = k * 0.02;
    double h = 0.0;
    int plateau = 0;
    if (ts >= 10.0 && ts < 12.0) {
      h = 1.7 * (ts - 10.0) / 2.0;
      plateau = -1;
    } else if (ts >= 12.0) {
      h = 1.7;
      plateau = 1;
    }
    t.t_s.push_back(ts);
    t.height_m.push_back(h);
    t.plateau.push_back(plateau);
  }
  return t;
}

TEST(Evaluate, ConstantOffsetGivesRmseBiasAndPlateaus) {
  TruthTrack truth = stairs();
  EstimateTrack e;
  for (std::size_t i = 0; i < truth.t_s.size(); ++i) {
    e.t_s.push_back(truth.t_s[i]);
    // +0.1 m offset, +-0.05 alternating: RMSE = sqrt(0.1^2 + 0.05^2), bias 0.1 (even count).
    e.relative_m.push_back(truth.height_m[i] + 0.1 + ((i % 2) ? 0.05 : -0.05));
  }
  e.t_s.pop_back();
  e.relative_m.pop_back();  // even number of samples
  Evaluation ev = evaluate(truth, e, 1.0);
  EXPECT_NEAR(ev.rmse_m, std::hypot(0.1, 0.05), 1e-9);
  EXPECT_NEAR(ev.bias_m, 0.1, 1e-9);
  EXPECT_EQ(ev.best_lag_s, 0.0);
  ASSERT_EQ(ev.plateaus.size(), 2u);
  EXPECT_EQ(ev.plateaus[0].plateau, 0);
  EXPECT_NEAR(ev.plateaus[0].mean_m, 0.1, 1e-3);
  EXPECT_NEAR(ev.plateaus[1].reference_m, 1.7, 1e-12);
  EXPECT_NEAR(ev.plateaus[1].mean_m, 1.8, 1e-3);
  EXPECT_NEAR(ev.plateaus[1].sd_m, 0.05, 1e-3);
}

TEST(Evaluate, FindsTheDelayOfALaggingEstimate) {
  TruthTrack truth;
  for (int k = 0; k < 50 * 60; ++k) {
    truth.t_s.push_back(k * 0.02);
    truth.height_m.push_back(0.3 * std::sin(2 * M_PI * 0.5 * k * 0.02));
    truth.plateau.push_back(-1);
  }
  EstimateTrack e;
  for (int k = 0; k < 50 * 60; ++k) {
    e.t_s.push_back(k * 0.02);
    e.relative_m.push_back(0.3 * std::sin(2 * M_PI * 0.5 * (k * 0.02 - 0.36)));  // 18 samples late
  }
  Evaluation ev = evaluate(truth, e, 2.0);
  EXPECT_NEAR(ev.best_lag_s, 0.36, 1e-9);
  EXPECT_LT(ev.rmse_at_best_lag_m, 1e-9);
  // At lag 0 a 0.36 s delay of a 0.5 Hz sine of amplitude A costs 2 A sin(pi f d) / sqrt(2).
  EXPECT_NEAR(ev.rmse_m, 2 * 0.3 * std::sin(M_PI * 0.5 * 0.36) / std::sqrt(2.0), 2e-3);
  EXPECT_NEAR(ev.truth_rms_m, 0.3 / std::sqrt(2.0), 1e-3);
}

TEST(Evaluate, ReadsFilesSkippingInvalidSamples) {
  const std::string dir = ::testing::TempDir();
  const std::string truth_path = dir + "eval_truth.csv", est_path = dir + "eval_est.csv";
  {
    std::ofstream t(truth_path);
    t << "t_s,height_m,pressure_pa,temperature_c,plateau\n0,0,101325,15,0\n0.02,0,101325,15,0\n0.04,0,101325,15,0\n";
    std::ofstream e(est_path);
    e << "# bmp085 calibration: ac1=408\nseq,t_s,relative_m,method,flags\n";
    e << "0,0,5.0,B," << fw::sample_flags::kRelativeNotValid << "\n";
    e << "1,0.02,0.2,B,0\n2,0.04,-0.2,B,0\n";
  }
  TruthTrack truth = read_truth_csv(truth_path);
  EstimateTrack est = read_estimate_csv(est_path);
  EXPECT_EQ(est.skipped_flagged, 1u);
  EXPECT_EQ(est.method, "B");
  Evaluation ev = evaluate(truth, est, 0.0);
  EXPECT_EQ(ev.samples, 2u);
  EXPECT_NEAR(ev.rmse_m, 0.2, 1e-12);
  {
    std::ofstream e(est_path);
    e << "t_s,relative_m\n0,1\n0.04,1\n0.02,1\n";
  }
  try {
    (void)read_estimate_csv(est_path);
    FAIL();
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find(est_path + ":4: t_s not increasing"), std::string::npos) << err.what();
  }
  {
    std::ofstream e(est_path);
    e << "t_s,altitude_m\n0,1\n";
  }
  EXPECT_THROW((void)read_estimate_csv(est_path), Error);
  std::remove(truth_path.c_str());
  std::remove(est_path.c_str());
}

}  // namespace
}  // namespace wimu::tools::identify
