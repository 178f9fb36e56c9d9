// The Allan-deviation plot shared by `wimu allan --plot` and `wimu identify --plot`: the
// measured overlapping deviation and the slope -1/2 line white noise alone would give, on
// log-log axes.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "tools/identify/allan.hpp"
#include "tools/plot/plot.hpp"

namespace wimu::tools::plot {

inline Figure allan_figure(const std::vector<identify::AllanPoint>& points, std::string title) {
  Figure f;
  f.title = std::move(title);
  f.x_label = "averaging time tau [s]";
  f.y_label = "Allan deviation [m]";
  f.log_x = f.log_y = true;
  Series measured{"measured", {}, {}, "linespoints"};
  Series white{"white noise only (slope -1/2)", {}, {}, "lines"};
  for (const auto& p : points) {
    measured.x.push_back(p.tau_s);
    measured.y.push_back(p.adev_m);
    white.x.push_back(p.tau_s);
    white.y.push_back(points.front().adev_m * std::sqrt(points.front().tau_s / p.tau_s));
  }
  f.series = {measured, white};
  return f;
}

}  // namespace wimu::tools::plot
