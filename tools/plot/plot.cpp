#include "tools/plot/plot.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "tools/cli/command_registry.hpp"
#include "tools/output/atomic_file.hpp"

namespace wimu::tools::plot {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

void write_png(const Figure& figure, const std::string& png_path) {
  if (!gnuplot_available()) {
    throw Error("cannot plot " + png_path + ": gnuplot not found on PATH (install gnuplot-nox)");
  }
  // gnuplot writes the temporary file of the output, which becomes the PNG only once gnuplot
  // has succeeded (a failed or interrupted plot leaves no half-written PNG).
  output::AtomicFile png(png_path, "plot");
  if (png.is_stdout()) throw Error("a plot needs a file name, not -");
  char dir_template[] = "/tmp/wimu-plot-XXXXXX";
  if (mkdtemp(dir_template) == nullptr) throw Error("cannot create a temporary folder for a plot");
  const std::string dir = dir_template;
  const std::string script = dir + "/plot.gp";
  std::vector<std::string> files;
  {
    std::ofstream gp(script);
    gp << "set terminal pngcairo size " << figure.width_px << "," << figure.height_px << " font 'sans,10'\n";
    gp << "set output " << quoted(png.writing_path()) << "\n";
    gp << "set title " << quoted(figure.title) << " noenhanced\n";
    gp << "set xlabel " << quoted(figure.x_label) << " noenhanced\n";
    gp << "set ylabel " << quoted(figure.y_label) << " noenhanced\n";
    gp << "set grid\nset key outside bottom center horizontal noenhanced\n";
    if (figure.log_x) gp << "set logscale x\n";
    if (figure.log_y) gp << "set logscale y\n";
    for (double h : figure.horizontal_lines) {
      gp << "set arrow from graph 0, first " << h << " to graph 1, first " << h << " nohead dt 2 lc rgb 'gray40'\n";
    }
    gp << "plot ";
    bool first = true;
    for (std::size_t i = 0; i < figure.series.size(); ++i) {
      const Series& s = figure.series[i];
      const std::string data = dir + "/s" + std::to_string(i) + ".dat";
      files.push_back(data);
      std::FILE* f = std::fopen(data.c_str(), "w");
      if (f == nullptr) throw Error("cannot write plot data in " + dir);
      for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
        if (std::isfinite(s.x[k]) && std::isfinite(s.y[k])) std::fprintf(f, "%.9g %.9g\n", s.x[k], s.y[k]);
      }
      std::fclose(f);
      gp << (first ? "" : ", ") << quoted(data) << " using 1:2 with " << s.style << " title " << quoted(s.title);
      first = false;
    }
    if (figure.series.empty()) gp << "0 notitle";
    gp << "\n";
  }
  const std::string command = "gnuplot " + quoted(script) + " 2>" + quoted(dir + "/err.txt");
  const int status = std::system(command.c_str());
  std::string error;
  {
    std::ifstream err(dir + "/err.txt");
    std::getline(err, error);
  }
  for (const auto& f : files) std::remove(f.c_str());
  std::remove(script.c_str());
  std::remove((dir + "/err.txt").c_str());
  rmdir(dir.c_str());
  if (status != 0) throw Error("gnuplot failed on " + png_path + (error.empty() ? "" : ": " + error));
  png.commit();
}

}  // namespace wimu::tools::plot
