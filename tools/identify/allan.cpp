#include "tools/identify/allan.hpp"

#include <cmath>

namespace wimu::tools::identify {

std::vector<AllanPoint> overlapping_allan(const std::vector<std::vector<double>>& segments, double period_s) {
  std::vector<AllanPoint> points;
  std::vector<std::vector<double>> prefix;
  std::size_t longest = 0;
  for (const auto& s : segments) {
    std::vector<double> p(s.size() + 1, 0.0);
    // Prefix sums of the deviations from the segment's first sample keep precision for
    // absolute altitudes of hundreds of metres.
    const double ref = s.empty() ? 0.0 : s.front();
    for (std::size_t i = 0; i < s.size(); ++i) p[i + 1] = p[i] + (s[i] - ref);
    prefix.push_back(std::move(p));
    longest = std::max(longest, s.size());
  }
  for (std::size_t m = 1; longest >= 2 * m + 8; m *= 2) {
    double sum = 0.0;
    std::size_t terms = 0;
    const double md = static_cast<double>(m);
    for (const auto& p : prefix) {
      const std::size_t n = p.size() - 1;
      if (n < 2 * m + 1) continue;
      for (std::size_t j = 0; j + 2 * m <= n; ++j) {
        const double first = (p[j + m] - p[j]) / md;
        const double second = (p[j + 2 * m] - p[j + m]) / md;
        sum += (second - first) * (second - first);
        ++terms;
      }
    }
    if (terms == 0) break;
    points.push_back(AllanPoint{md * period_s, std::sqrt(sum / (2.0 * static_cast<double>(terms))), terms});
  }
  return points;
}

}  // namespace wimu::tools::identify
