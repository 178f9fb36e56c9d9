// PNG plots through gnuplot (Debian gnuplot-nox, pngcairo terminal): line and point series on
// linear or log axes. The data go to a temporary folder beside the script; gnuplot missing or
// failing is a wimu::tools::Error saying so (install gnuplot-nox).
#pragma once

#include <string>
#include <vector>

namespace wimu::tools::plot {

struct Series {
  std::string title;
  std::vector<double> x;
  std::vector<double> y;
  std::string style = "lines";  // gnuplot "with" clause: lines, points, linespoints, steps
};

struct Figure {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_x = false;
  bool log_y = false;
  int width_px = 1000;
  int height_px = 600;
  std::vector<Series> series;
  std::vector<double> horizontal_lines;  // dashed reference lines (e.g. floor heights)
};

// True when a gnuplot executable is on PATH.
bool gnuplot_available();

// Writes `png_path`. Throws wimu::tools::Error when gnuplot is missing or fails.
void write_png(const Figure& figure, const std::string& png_path);

}  // namespace wimu::tools::plot
