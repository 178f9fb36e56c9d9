#include "hostsim/truth_csv.hpp"

#include <cmath>

namespace wimu::hostsim {
namespace {

// -0.000000 would be printed for tiny negative numbers; print 0 instead.
double no_negative_zero(double value, double resolution) {
  return std::fabs(value) < 0.5 * resolution ? 0.0 : value;
}

}  // namespace

std::string format_truth_row(const TruthSample& s) {
  char row[160];
  const int n = std::snprintf(row, sizeof row, "%.4f,%.6f,%.3f,%.4f,%d", no_negative_zero(s.t_s, 1e-4),
                              no_negative_zero(s.height_m, 1e-6), s.pressure_pa,
                              no_negative_zero(s.temperature_c, 1e-4), s.plateau);
  return n > 0 ? std::string(row, static_cast<std::size_t>(n)) : std::string();
}

TruthCsvWriter::TruthCsvWriter(std::FILE* file) : file_(file) {
  ok_ = file_ != nullptr && std::fprintf(file_, "%s\n", kTruthCsvHeader) > 0;
}

void TruthCsvWriter::write(const TruthSample& sample) {
  if (file_ == nullptr) {
    ok_ = false;
    return;
  }
  const std::string row = format_truth_row(sample);
  if (std::fprintf(file_, "%s\n", row.c_str()) < 0) ok_ = false;
  ++rows_;
}

}  // namespace wimu::hostsim
