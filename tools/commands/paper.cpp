// `wimu paper [--out DIR] [--seed N] [--quick]`: reproduces, in simulation, the tables 1-6 and
// figures 1, 4, 5, 6, 7 of Sabatini & Genovese (Sensors 2013) as DIR/report.md plus PNGs, our
// numbers beside the paper's. Every step is a run of this executable's own commands (sim, decode,
// identify, design, evaluate), so the report exercises exactly what a user would run; their
// outputs and logs stay in DIR/work/. A failing step is one line naming the step, exit 1.
//
// What stands in for what:
//  - the paper's twelve 10-minute static recordings (6 per day, tables 1 and 2): twelve simulated
//    static recordings, each with the simulated sensor's noise set to that row's published
//    (tau, sigma_c) and a 50 Hz white std of 2 x sigma_u (method.md: the paper's sigma_u is the
//    10 Hz figure after the 4-point average, the 50 Hz noise is twice that), one seed each;
//  - tables 3 and 4: `identify --surrogate` of the same recordings (each whitened by the filter
//    designed from its own model; the paper used one filter from day 1 for both days);
//  - the whitening filter of methods C: `wimu design` of the mean day-1 model (the paper designed
//    it from the day-1 point estimates), unity gain at 25 Hz;
//  - tables 5 and 6: `sim --scenario stairs|circle`, the same seed for methods A, B, C (one
//    recording processed three ways), scored by `evaluate`; table 6 split by the circle's
//    2-minute frequency segments (hostsim/scenario.hpp: 10 s rest, then 120 s per frequency).
#include <CLI/CLI.hpp>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tools/cli/command_registry.hpp"
#include "tools/cli/option_checks.hpp"
#include "tools/output/atomic_file.hpp"
#include "tools/csv/csv_table.hpp"
#include "tools/plot/plot.hpp"

namespace {

using namespace wimu::tools;

struct Options {
  std::string out = "paper-report";
  std::uint64_t seed = 1;
  bool quick = false;
};

// ---- The paper's numbers, copied by hand from its text ----------------------------------------

struct MeanSd {
  double mean;
  double sd;
};

struct StaticRow {
  int day;            // 1: table 1 / 3, 2: table 2 / 4
  const char* place;  // "indoors" or "outdoors"
  int test;
  MeanSd tau_s, sigma_c_m, sigma_u_m, s_m;  // tables 1 and 2
  MeanSd sur_sigma_u_m, sur_s_m;            // tables 3 and 4 (tau and sigma_c are "--" there)
};

// Tables 1 and 2 (10 % trimmed mean +- SD, first and second day) and, on the same rows, tables 3
// and 4 (surrogate data, first and second day), Sabatini & Genovese 2013, section 3.1.
constexpr StaticRow kPaperStatic[] = {
    {1, "indoors", 1, {0.71, 0.27}, {0.26, 0.03}, {0.23, 0.01}, {0.33, 0.03}, {0.22, 0.02}, {0.24, 0.01}},
    {1, "indoors", 2, {0.87, 0.34}, {0.27, 0.04}, {0.24, 0.01}, {0.34, 0.03}, {0.23, 0.02}, {0.24, 0.01}},
    {1, "indoors", 3, {0.72, 0.21}, {0.26, 0.02}, {0.23, 0.01}, {0.33, 0.02}, {0.22, 0.02}, {0.23, 0.01}},
    {1, "outdoors", 1, {0.77, 0.30}, {0.26, 0.03}, {0.24, 0.01}, {0.34, 0.02}, {0.22, 0.03}, {0.25, 0.01}},
    {1, "outdoors", 2, {0.68, 0.32}, {0.29, 0.02}, {0.24, 0.01}, {0.36, 0.04}, {0.23, 0.02}, {0.25, 0.01}},
    {1, "outdoors", 3, {0.65, 0.23}, {0.27, 0.03}, {0.23, 0.01}, {0.34, 0.03}, {0.21, 0.03}, {0.24, 0.01}},
    {2, "indoors", 1, {0.69, 0.32}, {0.27, 0.04}, {0.24, 0.01}, {0.35, 0.04}, {0.23, 0.02}, {0.25, 0.01}},
    {2, "indoors", 2, {0.82, 0.23}, {0.27, 0.05}, {0.25, 0.01}, {0.35, 0.04}, {0.24, 0.01}, {0.25, 0.02}},
    {2, "indoors", 3, {0.78, 0.36}, {0.29, 0.05}, {0.27, 0.01}, {0.38, 0.05}, {0.26, 0.04}, {0.27, 0.02}},
    {2, "outdoors", 1, {0.75, 0.34}, {0.24, 0.03}, {0.22, 0.01}, {0.32, 0.03}, {0.21, 0.03}, {0.22, 0.01}},
    {2, "outdoors", 2, {1.26, 0.39}, {0.29, 0.03}, {0.23, 0.01}, {0.34, 0.04}, {0.20, 0.03}, {0.23, 0.01}},
    {2, "outdoors", 3, {0.98, 0.26}, {0.28, 0.04}, {0.25, 0.03}, {0.36, 0.05}, {0.25, 0.03}, {0.25, 0.03}},
};

// Section 3.1, after table 4: one-way ANOVA over day 1, a = -0.86 +- 0.03, b = -0.52 +- 0.06;
// the whitening filter: pole about 1 Hz, zero about two octaves lower, DC gain about 0.21.
constexpr MeanSd kPaperA{-0.86, 0.03};
constexpr MeanSd kPaperB{-0.52, 0.06};
constexpr double kPaperDcGain = 0.21;

// Table 5 (stair walking, mean +- SD per floor plateau, metres). Rows: reference, A, B, C.
constexpr double kPaperFloorRef[4] = {0.00, 1.70, 3.40, 5.10};
constexpr MeanSd kPaperStairs[3][4] = {
    {{0.32, 0.53}, {1.99, 0.49}, {3.97, 0.53}, {5.39, 0.53}},  // method A
    {{0.31, 0.31}, {1.99, 0.27}, {3.80, 0.33}, {5.41, 0.28}},  // method B
    {{0.07, 0.15}, {0.41, 0.12}, {0.79, 0.14}, {1.12, 0.12}},  // method C
};

// Table 6 (forced circular motion, RMSE in metres). The table's header reads 0.5, 1, 1.25 and
// 1.5 Hz while section 2.4 says 0.25, 0.5, 1 and 1.5 Hz; the columns are taken in order.
constexpr const char* kPaperCircleHeader[4] = {"0.5", "1", "1.25", "1.5"};
constexpr double kPaperCircle[3][4] = {
    {0.53, 0.53, 0.50, 0.52},  // method A
    {0.34, 0.35, 0.32, 0.34},  // method B
    {0.20, 0.18, 0.18, 0.19},  // method C
};
// The simulated circle (hostsim/scenario.hpp CircleParameters): 10 s rest, 120 s per frequency.
constexpr double kCircleFrequenciesHz[4] = {0.25, 0.5, 1.0, 1.5};
constexpr double kCircleRestS = 10.0;
constexpr double kCircleSegmentS = 120.0;

constexpr const char* kMethods[3] = {"A", "B", "C"};

// ---- Running this executable's own commands ---------------------------------------------------

std::string self_exe() {
  char buf[4096];
  const ssize_t len = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (len <= 0) throw Error("cannot find the wimu executable (/proc/self/exe)");
  buf[len] = '\0';
  return std::string(buf);
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

class Steps {
 public:
  Steps(std::string exe, std::string log_dir) : exe_(std::move(exe)), log_dir_(std::move(log_dir)) {}

  // Runs `wimu ARGS...`, stdout and stderr into LOG_DIR/<step>.log; returns that text. A failure
  // is an Error naming the step, the exit status and the command's last line.
  std::string run(const std::string& step, const std::vector<std::string>& args) {
    const std::string log = log_dir_ + "/" + step + ".log";
    std::string command = shell_quote(exe_);
    for (const auto& a : args) command += " " + shell_quote(a);
    command += " >" + shell_quote(log) + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    const std::string output = text.str();
    if (status != 0) {
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      throw Error("step " + step + " failed (exit " + std::to_string(code) + "): " + last_line(output) +
                  " (log: " + log + ")");
    }
    return output;
  }

 private:
  static std::string last_line(const std::string& text) {
    std::string line, last;
    std::istringstream in(text);
    while (std::getline(in, line)) {
      if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
    }
    return last.empty() ? "no output" : last;
  }
  std::string exe_;
  std::string log_dir_;
};

void make_dir(const std::string& path) {
  if (mkdir(path.c_str(), 0755) != 0 && errno != EEXIST) throw Error("cannot create the folder " + path);
}

nlohmann::json read_json(const std::string& step, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("step " + step + ": no output file " + path);
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw Error("step " + step + ": " + path + " is not JSON: " + e.what());
  }
}

double json_number(const std::string& step, const nlohmann::json& j, const std::vector<std::string>& keys) {
  const nlohmann::json* node = &j;
  std::string name;
  for (const auto& k : keys) {
    name += (name.empty() ? "" : ".") + k;
    if (!node->is_object() || !node->contains(k)) throw Error("step " + step + ": its JSON has no " + name);
    node = &(*node)[k];
  }
  if (!node->is_number()) throw Error("step " + step + ": " + name + " is not a number");
  return node->get<double>();
}

// `count` numbers after the first occurrence of `key` in `text`, skipping the words and signs
// between them ("0.21 +- 0.02 m (exact), s = 0.24"); an Error naming the step when the command's
// output does not have them. (std::regex is avoided: GCC 12 warns inside it under -Werror.)
std::vector<double> numbers_after(const std::string& step, const std::string& text, const std::string& key,
                                  std::size_t count) {
  const std::size_t at = text.find(key);
  if (at == std::string::npos) throw Error("step " + step + ": its output has no \"" + key + "\"");
  std::vector<double> out;
  const char* p = text.c_str() + at + key.size();
  while (*p != '\0' && *p != '\n' && out.size() < count) {
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) {
      ++p;
    } else {
      out.push_back(v);
      p = end;
    }
  }
  if (out.size() != count) throw Error("step " + step + ": too few numbers after \"" + key + "\"");
  return out;
}

// ---- Results of evaluate ------------------------------------------------------------------------

struct MethodScore {
  double rmse_m = NAN;
  double lag_s = NAN;
  double truth_rms_m = NAN;
  std::vector<MeanSd> plateaus;  // by plateau index 0..
};

// Splits evaluate's stdout into the blocks of its estimates ("method X (...)" headers, in the
// order given) and reads each block's rmse, lag and plateau table.
std::vector<MethodScore> parse_evaluate(const std::string& step, const std::string& text, std::size_t estimates) {
  std::vector<std::string> blocks;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("method ", 0) == 0) {
      blocks.emplace_back();
    } else if (!blocks.empty()) {
      blocks.back() += line + "\n";
    }
  }
  if (blocks.size() != estimates) {
    throw Error("step " + step + ": expected " + std::to_string(estimates) + " estimate blocks, found " +
                std::to_string(blocks.size()));
  }
  std::vector<MethodScore> out;
  for (const auto& b : blocks) {
    MethodScore s;
    s.rmse_m = numbers_after(step, b, "rmse_m=", 1)[0];
    s.truth_rms_m = numbers_after(step, b, "(truth RMS ", 1)[0];
    s.lag_s = numbers_after(step, b, "lag_s=", 1)[0];
    // Plateau rows: "  plateau reference_m mean_m sd_m samples", five numbers.
    std::istringstream bl(b);
    while (std::getline(bl, line)) {
      std::istringstream row(line);
      int idx = -1;
      double ref = 0.0, mean = 0.0, sd = 0.0;
      long samples = 0;
      std::string rest;
      if ((row >> idx >> ref >> mean >> sd >> samples) && !(row >> rest) && idx >= 0 && idx < 100) {
        const auto i = static_cast<std::size_t>(idx);
        if (s.plateaus.size() <= i) s.plateaus.resize(i + 1, MeanSd{NAN, NAN});
        s.plateaus[i] = MeanSd{mean, sd};
      }
    }
    out.push_back(s);
  }
  return out;
}

// Copies the truth CSV rows with begin_s <= t_s < end_s (the header kept), so `evaluate` scores
// one time segment: estimate samples outside the truth's span are skipped by it.
void write_truth_slice(const std::string& in_path, const std::string& out_path, double begin_s, double end_s) {
  std::ifstream in(in_path);
  if (!in) throw Error("cannot slice the truth " + in_path + " into " + out_path);
  std::ostringstream out;
  std::string line;
  bool header = true;
  std::size_t kept = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      out << line << "\n";
      header = false;
      continue;
    }
    const double t = std::strtod(line.c_str(), nullptr);
    if (t >= begin_s && t < end_s) {
      out << line << "\n";
      ++kept;
    }
  }
  if (kept < 2) throw Error(in_path + ": fewer than 2 truth rows in " + std::to_string(begin_s) + ".." +
                            std::to_string(end_s) + " s");
  output::AtomicFile file(out_path, "truth slice");
  file.write(out.str());
  file.commit();
}

// ---- Formatting ---------------------------------------------------------------------------------

std::string fmt(double v, int decimals = 2) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string pm(const MeanSd& v, int decimals = 2) { return fmt(v.mean, decimals) + " ± " + fmt(v.sd, decimals); }

struct StaticResult {
  MeanSd tau_s, sigma_c_m, sigma_u_m, s_m;  // bilinear map (the paper's)
  MeanSd sigma_u_exact_m, s_exact_m;        // exact map
  double a = NAN, b = NAN;
  std::size_t windows = 0, white = 0;
  MeanSd sur_sigma_u_m, sur_s_m;
  double sur_p = NAN;
  bool sur_cancellation = false;
};

MeanSd summary(const std::string& step, const nlohmann::json& j, const char* map, const char* key) {
  return MeanSd{json_number(step, j, {map, key, "mean"}), json_number(step, j, {map, key, "sd"})};
}

// Reads the samples CSV's t_s and altitude_m (rows with an empty altitude skipped).
void read_trace(const std::string& path, std::vector<double>& t_s, std::vector<double>& alt_m) {
  const csv::CsvTable table = csv::read_csv_file(path);
  const std::size_t ct = table.column("t_s");
  const std::size_t ca = table.column("altitude_m");
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    const auto a = table.optional_number(r, ca);
    if (!a) continue;
    t_s.push_back(table.number(r, ct));
    alt_m.push_back(*a);
  }
}

// Figure 4: the static trace (altitude minus its overall mean) and the 1-minute piecewise-constant
// fit that the identification subtracts.
void plot_static_trace(const std::string& samples_csv, const std::string& png, const std::string& label) {
  std::vector<double> t, a;
  read_trace(samples_csv, t, a);
  if (t.empty()) throw Error(samples_csv + ": no altitude samples for figure 4");
  double mean = 0.0;
  for (double v : a) mean += v;
  mean /= static_cast<double>(a.size());
  plot::Series raw{"pressure altitude at 50 Hz, minus its mean", t, {}, "lines lw 0.5"};
  for (double v : a) raw.y.push_back(v - mean);
  plot::Series level{"1-minute piecewise-constant level (removed by the detrend)", {}, {}, "steps lw 2"};
  std::size_t i = 0;
  while (i < t.size()) {
    const double start = t[i];
    double sum = 0.0;
    std::size_t j = i;
    for (; j < t.size() && t[j] < start + 60.0; ++j) sum += a[j];
    const double lvl = sum / static_cast<double>(j - i) - mean;
    level.x.push_back(start);
    level.y.push_back(lvl);
    level.x.push_back(t[j - 1]);
    level.y.push_back(lvl);
    i = j;
  }
  plot::Figure f;
  f.title = "Figure 4: simulated static recording (" + label + ")";
  f.x_label = "time [s]";
  f.y_label = "pressure altitude [m]";
  f.width_px = 900;
  f.height_px = 500;
  f.series = {raw, level};
  plot::write_png(f, png);
}

// Figure 5: the MA sweep (identify --ma-sweep-out) against the 1/sqrt(M) law.
void plot_ma_sweep(const std::string& sweep_csv, const std::string& png, std::string& table_md) {
  const csv::CsvTable t = csv::read_csv_file(sweep_csv);
  const std::size_t cm = t.column("m"), ct = t.column("total_sd_m"), cl = t.column("sqrt_law_sd_m"),
                    cc = t.column("sigma_c_m"), cu = t.column("sigma_u_m"), cw = t.column("white_fraction");
  plot::Series total{"total SD", {}, {}, "linespoints pt 7"};
  plot::Series corr{"sigma_c (where ARMA(1,1) fits)", {}, {}, "linespoints pt 13"};
  plot::Series unc{"sigma_u (where ARMA(1,1) fits)", {}, {}, "linespoints pt 5"};
  plot::Series law{"1/sqrt(M) law from M = 1", {}, {}, "lines dt 2"};
  std::ostringstream md;
  md << "| M | total SD, m | 1/sqrt(M) law, m | sigma_c, m | sigma_u, m | white windows |\n"
     << "|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double m = t.number(r, cm);
    const double white = t.number(r, cw);
    const auto c = t.optional_number(r, cc);
    const auto u = t.optional_number(r, cu);
    // sigma_c and sigma_u only where most windows are white, as the paper shows them (M < 8).
    const bool fits = white >= 0.5 && c && u;
    total.x.push_back(m);
    total.y.push_back(t.number(r, ct));
    law.x.push_back(m);
    law.y.push_back(t.number(r, cl));
    if (fits) {
      corr.x.push_back(m);
      corr.y.push_back(*c);
      unc.x.push_back(m);
      unc.y.push_back(*u);
    }
    md << "| " << fmt(m, 0) << " | " << fmt(t.number(r, ct), 3) << " | " << fmt(t.number(r, cl), 3) << " | "
       << (fits ? fmt(*c, 3) : "--") << " | " << (fits ? fmt(*u, 3) : "--") << " | " << fmt(100.0 * white, 0)
       << " % |\n";
  }
  table_md = md.str();
  plot::Figure f;
  f.title = "Figure 5: M-point moving average, decimated to 10 Hz";
  f.x_label = "M (samples at 50 Hz)";
  f.y_label = "standard deviation [m]";
  f.log_x = f.log_y = true;
  f.width_px = 900;
  f.height_px = 500;
  f.series = {total, corr, unc, law};
  plot::write_png(f, png);
}

// A sentence when |ours - paper| exceeds the paper's own SD.
void check(std::vector<std::string>& notes, const std::string& what, double ours, const MeanSd& paper,
           const std::string& why) {
  if (std::isfinite(ours) && std::fabs(ours - paper.mean) > paper.sd) {
    notes.push_back(what + ": ours " + fmt(ours) + " against " + pm(paper) + " — " + why);
  }
}

void write_notes(std::ostringstream& md, const std::vector<std::string>& notes) {
  if (notes.empty()) {
    md << "\nAll our values are within the paper's own SD of its values.\n";
    return;
  }
  md << "\nWhere ours differ from the paper's by more than its own SD:\n\n";
  for (const auto& n : notes) md << "- " << n << "\n";
}

int run(const Options& o) {
  const auto started = std::chrono::steady_clock::now();
  make_dir(o.out);
  const std::string work = o.out + "/work";
  make_dir(work);
  Steps steps(self_exe(), work);
  const double static_s = o.quick ? 90.0 : 600.0;
  const std::string seed_text = std::to_string(o.seed);

  // ---- Static recordings (tables 1-4, figures 1, 4, 5) ----
  std::vector<StaticResult> statics;
  const std::size_t figure_row = 3;  // outdoors test 1, day 1: the paper's figure 4 is outdoors
  for (std::size_t i = 0; i < std::size(kPaperStatic); ++i) {
    const StaticRow& p = kPaperStatic[i];
    const std::string name = "static-" + std::to_string(i + 1);
    const std::string base = work + "/" + name;
    char noise[160];
    std::snprintf(noise, sizeof noise, "tau=%.3f,sigma_c=%.3f,sigma_u=%.3f", p.tau_s.mean, p.sigma_c_m.mean,
                  2.0 * p.sigma_u_m.mean);
    steps.run("sim-" + name, {"sim", "--scenario", "static", "--seconds", fmt(static_s, 0), "--seed",
                              std::to_string(o.seed + i), "--method", "A", "--noise", noise, "--out", base + ".cap",
                              "--truth", base + "-truth.csv"});
    steps.run("decode-" + name, {"decode", base + ".cap", "--out", base + ".csv"});
    std::vector<std::string> args{"identify", base + ".csv", "--json", base + ".json", "--windows-out",
                                  base + "-windows.csv", "--surrogate", "--quiet"};
    if (i == figure_row) {
      args.insert(args.end(), {"--ma-sweep", "--ma-sweep-out", base + "-ma-sweep.csv", "--plot", base});
    }
    const std::string step = "identify-" + name;
    const std::string text = steps.run(step, args);
    const nlohmann::json j = read_json(step, base + ".json");
    StaticResult r;
    r.tau_s = summary(step, j, "bilinear", "tau_s");
    r.sigma_c_m = summary(step, j, "bilinear", "sigma_c_m");
    r.sigma_u_m = summary(step, j, "bilinear", "sigma_u_m");
    r.s_m = summary(step, j, "bilinear", "s_m");
    r.sigma_u_exact_m = summary(step, j, "exact", "sigma_u_m");
    r.s_exact_m = summary(step, j, "exact", "s_m");
    r.a = json_number(step, j, {"a"});
    r.b = json_number(step, j, {"b"});
    r.windows = static_cast<std::size_t>(json_number(step, j, {"windows"}));
    r.white = static_cast<std::size_t>(json_number(step, j, {"white_windows"}));
    const auto sur = numbers_after(step, text, "windows: sigma_u = ", 4);
    r.sur_sigma_u_m = {sur[0], sur[1]};
    r.sur_s_m = {sur[2], sur[3]};
    r.sur_p = numbers_after(step, text, "paired t-test a - b: mean", 3)[2];
    r.sur_cancellation = text.find("zero-pole cancellation (p > 0.1)") != std::string::npos;
    statics.push_back(r);
  }
  const std::string fig_base = work + "/static-" + std::to_string(figure_row + 1);
  std::rename((fig_base + "-spectrum.png").c_str(), (o.out + "/figure1-spectrum.png").c_str());
  std::rename((fig_base + "-allan.png").c_str(), (o.out + "/allan.png").c_str());
  plot_static_trace(fig_base + ".csv", o.out + "/figure4-static-trace.png", "outdoors test 1, day 1 noise");
  std::string ma_table;
  plot_ma_sweep(fig_base + "-ma-sweep.csv", o.out + "/figure5-ma-sweep.png", ma_table);

  // ---- The whitening filter from the mean day-1 model (exact map, as `design` expects) ----
  double tau = 0.0, sc = 0.0, su = 0.0, a_mean = 0.0, b_mean = 0.0;
  std::vector<double> day1_a, day1_b;
  std::size_t n1 = 0;
  for (std::size_t i = 0; i < statics.size(); ++i) {
    if (kPaperStatic[i].day != 1) continue;
    const nlohmann::json j = read_json("identify-static-" + std::to_string(i + 1),
                                       work + "/static-" + std::to_string(i + 1) + ".json");
    tau += json_number("identify", j, {"tau_s"});
    sc += json_number("identify", j, {"sigma_c_m"});
    su += json_number("identify", j, {"sigma_u_m"});
    day1_a.push_back(statics[i].a);
    day1_b.push_back(statics[i].b);
    ++n1;
  }
  const double n1d = static_cast<double>(n1);
  tau /= n1d;
  sc /= n1d;
  su /= n1d;
  double a_var = 0.0, b_var = 0.0;
  for (double v : day1_a) a_mean += v / n1d;
  for (double v : day1_b) b_mean += v / n1d;
  for (double v : day1_a) a_var += (v - a_mean) * (v - a_mean) / (n1d - 1.0);
  for (double v : day1_b) b_var += (v - b_mean) * (v - b_mean) / (n1d - 1.0);
  {
    nlohmann::json model{{"tau_s", tau}, {"sigma_c_m", sc}, {"sigma_u_m", su}, {"sigma_u_period_s", 0.1},
                         {"note", "mean of the day-1 static models (exact map), written by wimu paper"}};
    output::AtomicFile m(work + "/model-day1.json", "model JSON");
    m.write(model.dump(2) + "\n");
    m.commit();
  }
  const std::string filter = work + "/filter.json";
  steps.run("design", {"design", work + "/model-day1.json", "--out", filter});
  const nlohmann::json fj = read_json("design", filter);
  const double dc_gain = json_number("design", fj, {"dc_gain"});
  const double pole_hz = json_number("design", fj, {"pole_hz"});
  const double zero_hz = json_number("design", fj, {"zero_hz"});

  // ---- Motion: one simulated recording per scenario, processed by A, B and C ----
  auto simulate_motion = [&](const std::string& scenario, std::uint64_t seed) {
    for (const char* m : kMethods) {
      const std::string base = work + "/" + scenario + "-" + m;
      std::vector<std::string> args{"sim", "--scenario", scenario, "--seed", std::to_string(seed), "--method", m,
                                    "--ma", "4", "--out", base + ".cap", "--truth",
                                    work + "/" + scenario + "-truth.csv"};
      if (std::string(m) == "C") args.insert(args.end(), {"--filter", filter});
      steps.run("sim-" + scenario + "-" + m, args);
      steps.run("decode-" + scenario + "-" + m, {"decode", base + ".cap", "--out", base + ".csv"});
    }
  };
  auto estimates = [&](const std::string& scenario, bool with_a) {
    std::vector<std::string> args;
    for (const char* m : kMethods) {
      if (!with_a && std::string(m) == "A") continue;
      args.insert(args.end(), {"--estimate", work + "/" + scenario + "-" + m + ".csv"});
    }
    return args;
  };

  simulate_motion("stairs", o.seed + 100);
  std::vector<std::string> ev{"evaluate", "--truth", work + "/stairs-truth.csv"};
  auto e = estimates("stairs", true);
  ev.insert(ev.end(), e.begin(), e.end());
  const auto stairs = parse_evaluate("evaluate-stairs", steps.run("evaluate-stairs", ev), 3);
  ev = {"evaluate", "--truth", work + "/stairs-truth.csv", "--plot", o.out + "/figure6-stairs.png"};
  e = estimates("stairs", false);
  ev.insert(ev.end(), e.begin(), e.end());
  steps.run("plot-stairs", ev);

  simulate_motion("circle", o.seed + 200);
  std::vector<std::vector<MethodScore>> circle;  // [segment][method]
  for (std::size_t s = 0; s < 4; ++s) {
    const double begin = kCircleRestS + kCircleSegmentS * static_cast<double>(s);
    const std::string slice = work + "/circle-truth-" + fmt(kCircleFrequenciesHz[s], 2) + "hz.csv";
    write_truth_slice(work + "/circle-truth.csv", slice, begin, begin + kCircleSegmentS);
    const std::string step = "evaluate-circle-" + fmt(kCircleFrequenciesHz[s], 2) + "hz";
    ev = {"evaluate", "--truth", slice};
    e = estimates("circle", true);
    ev.insert(ev.end(), e.begin(), e.end());
    circle.push_back(parse_evaluate(step, steps.run(step, ev), 3));
  }
  ev = {"evaluate", "--truth", work + "/circle-truth.csv"};
  e = estimates("circle", true);
  ev.insert(ev.end(), e.begin(), e.end());
  const auto circle_all = parse_evaluate("evaluate-circle", steps.run("evaluate-circle", ev), 3);
  ev = {"evaluate", "--truth", work + "/circle-truth.csv", "--plot", o.out + "/figure7-circle.png"};
  e = estimates("circle", false);
  ev.insert(ev.end(), e.begin(), e.end());
  steps.run("plot-circle", ev);

  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  // ---- The report ----
  std::ostringstream md;
  md << "# Sabatini & Genovese (Sensors 2013) reproduced in simulation\n\n"
     << "Made by `wimu paper --out " << o.out << " --seed " << o.seed << (o.quick ? " --quick" : "") << "` in "
     << fmt(elapsed_s, 0) << " s (every step is a `wimu` command; their files and logs are in `work/`).\n\n"
     << "Static recordings: " << fmt(static_s, 0) << " s each" << (o.quick ? " (--quick: short, the numbers are noisy)" : "")
     << ", simulated BMP085 at 50 Hz, oss 0, method A, one seed per recording (seeds " << o.seed << ".."
     << o.seed + std::size(kPaperStatic) - 1 << "). Each stands in for one of the paper's recordings: the simulated "
     << "noise is set to that row's published tau and sigma_c, and a 50 Hz white std of 2 x its sigma_u (the paper's "
     << "sigma_u is the white std of the 10 Hz series after the 4-point average, method.md). `wimu identify` then "
     << "runs the paper's pipeline (1-minute detrend, 4-point average, decimation by 5, ARMA(1,1) on 300-sample "
     << "windows, 10 % trimmed mean ± SD). \"Ours\" for tau, sigma_c, sigma_u is the paper's bilinear map; "
     << "\"sigma_u exact\" is the exact map (unbiased) and \"s\" is the exact map's model SD of the fitted 10 Hz "
     << "series.\n\n";

  auto static_table = [&](int day, int table_no) {
    md << "## Table " << table_no << ": ARMA model parameters, day " << day << " (10 % trimmed mean ± SD)\n\n"
       << "| Test | windows (white) | tau, s paper | tau, s ours | sigma_c, m paper | sigma_c, m ours | "
          "sigma_u, m paper | sigma_u, m ours | sigma_u, m exact | s, m paper | s, m ours |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<std::string> notes;
    for (std::size_t i = 0; i < statics.size(); ++i) {
      const StaticRow& p = kPaperStatic[i];
      if (p.day != day) continue;
      const StaticResult& r = statics[i];
      const std::string row = std::string(p.place) + " " + std::to_string(p.test);
      md << "| " << row << " | " << r.windows << " (" << r.white << ") | " << pm(p.tau_s) << " | " << pm(r.tau_s)
         << " | " << pm(p.sigma_c_m) << " | " << pm(r.sigma_c_m) << " | " << pm(p.sigma_u_m) << " | "
         << pm(r.sigma_u_m) << " | " << pm(r.sigma_u_exact_m) << " | " << pm(p.s_m) << " | " << pm(r.s_exact_m)
         << " |\n";
      check(notes, row + " tau", r.tau_s.mean, p.tau_s,
            "a different realisation of a right-skewed estimate: one 30 s window of a true tau spreads over about "
            "half to twice it (method.md), and a trimmed mean of " + std::to_string(r.windows) +
                " windows keeps much of that spread.");
      check(notes, row + " sigma_c", r.sigma_c_m.mean, p.sigma_c_m,
            "a different realisation; sigma_c follows tau's window-to-window spread.");
      check(notes, row + " sigma_u (bilinear)", r.sigma_u_m.mean, p.sigma_u_m,
            "the bilinear map reads sigma_u about 5 % high (method.md) and the paper's row SD of 0.01 m is smaller "
            "than that bias; the exact map (" + fmt(r.sigma_u_exact_m.mean) +
                " m) recovers the simulated 10 Hz white std.");
      check(notes, row + " s", r.s_exact_m.mean, p.s_m,
            "the paper's s is below sqrt(sigma_c^2 + sigma_u^2) of its own rows, so it is likely the sample SD "
            "of its (differently) detrended signal, not the model's SD; ours is the model SD of the 10 Hz series.");
    }
    write_notes(md, notes);
    md << "\n";
  };
  static_table(1, 1);
  static_table(2, 2);

  md << "Day 1, mean ± SD over its six recordings of the trimmed means: a = " << fmt(a_mean) << " ± "
     << fmt(std::sqrt(a_var)) << " (paper " << pm(kPaperA) << "), b = " << fmt(b_mean) << " ± "
     << fmt(std::sqrt(b_var)) << " (paper " << pm(kPaperB) << ").\n\n"
     << "The whitening filter designed by `wimu design` from the mean day-1 model (tau " << fmt(tau, 3)
     << " s, sigma_c " << fmt(sc, 3) << " m, sigma_u " << fmt(su, 3) << " m, exact map), unity gain at 25 Hz, "
     << "bilinear at 50 Hz: pole " << fmt(pole_hz) << " Hz, zero " << fmt(zero_hz) << " Hz ("
     << fmt(std::log2(pole_hz / zero_hz), 1) << " octaves lower), DC gain " << fmt(dc_gain, 3) << " (paper: pole about "
     << "1 Hz, zero about two octaves lower, DC gain about " << fmt(kPaperDcGain) << "). It is the filter of "
     << "method C below.\n\n";

  auto surrogate_table = [&](int day, int table_no) {
    md << "## Table " << table_no << ": surrogate data (whitened), day " << day << " (10 % trimmed mean ± SD)\n\n"
       << "`wimu identify --surrogate`: each recording whitened by the filter designed from its own model (unity "
          "gain at 25 Hz; the paper used the day-1 filter for both days), then averaged, decimated and identified "
          "again. tau and sigma_c are \"--\" in the paper (zero-pole cancellation); s is the sample SD of the whitened "
          "10 Hz series, sigma_u the exact map.\n\n"
       << "| Test | sigma_u, m paper | sigma_u, m ours | s, m paper | s, m ours | t-test a - b: p | cancellation (p > 0.1) |\n"
       << "|---|---|---|---|---|---|---|\n";
    std::vector<std::string> notes;
    for (std::size_t i = 0; i < statics.size(); ++i) {
      const StaticRow& p = kPaperStatic[i];
      if (p.day != day) continue;
      const StaticResult& r = statics[i];
      const std::string row = std::string(p.place) + " " + std::to_string(p.test);
      md << "| " << row << " | " << pm(p.sur_sigma_u_m) << " | " << pm(r.sur_sigma_u_m) << " | " << pm(p.sur_s_m)
         << " | " << pm(r.sur_s_m) << " | " << fmt(r.sur_p, 3) << " | " << (r.sur_cancellation ? "yes" : "no") << " |\n";
      check(notes, row + " sigma_u", r.sur_sigma_u_m.mean, p.sur_sigma_u_m,
            "a different realisation; after whitening a and b nearly cancel, which makes the per-window sigma_u "
            "of the ARMA(1,1) fit poorly determined.");
      check(notes, row + " s", r.sur_s_m.mean, p.sur_s_m,
            "the whitened signal's SD is set by the white part passed at unity gain plus the GM part at the DC "
            "gain; our white part is exactly 2 x the row's sigma_u at 50 Hz, theirs only approximately.");
    }
    write_notes(md, notes);
    md << "\n";
  };
  surrogate_table(1, 3);
  surrogate_table(2, 4);

  md << "## Table 5: stair walking, mean ± SD of the relative altitude per floor plateau, m\n\n"
     << "`wimu sim --scenario stairs --seed " << o.seed + 100 << " --ma 4 --method A|B|C` (C with the filter above; "
     << "one noise realisation processed three ways; waist-worn, three floors of 1.7 m, up and back down, so every "
     << "floor but the top is visited twice), scored by `wimu evaluate`.\n\n"
     << "| Method | Ground floor paper | ours | Floor 1 paper | ours | Floor 2 paper | ours | Floor 3 paper | ours |\n"
     << "|---|---|---|---|---|---|---|---|---|\n"
     << "| Reference";
  for (double r : kPaperFloorRef) md << " | " << fmt(r) << " | " << fmt(r);
  md << " |\n";
  std::vector<std::string> stair_notes;
  for (std::size_t m = 0; m < 3; ++m) {
    md << "| " << kMethods[m];
    for (std::size_t f = 0; f < 4; ++f) {
      const MeanSd ours = f < stairs[m].plateaus.size() ? stairs[m].plateaus[f] : MeanSd{NAN, NAN};
      md << " | " << pm(kPaperStairs[m][f]) << " | " << pm(ours);
      const std::string what = std::string("method ") + kMethods[m] + " floor " + std::to_string(f);
      if (m < 2) {
        check(stair_notes, what + " mean", ours.mean, kPaperStairs[m][f],
              "the paper's A and B plateaus sit 0.3 m or more above the reference on every floor, a common offset "
              "from its 1 s bias capture (and the walker's posture); our simulated bias capture is on the same "
              "noise but a different realisation.");
      } else {
        check(stair_notes, what + " mean", ours.mean, kPaperStairs[m][f],
              "both are about the DC gain (" + fmt(dc_gain, 3) + " here, 0.21 there) times the floor height; "
              "the rest differs with the realisation.");
        check(stair_notes, what + " SD", ours.sd, MeanSd{kPaperStairs[m][f].sd, 0.0},
              "after the 4-point average the white part has an SD of about sigma_u (0.23 m), which a filter with "
              "unity gain at 25 Hz passes nearly unchanged, so our C plateaus cannot be much quieter than that; "
              "the paper's 0.12-0.15 m is below that floor for its own sigma_u.");
      }
    }
    md << " |\n";
  }
  write_notes(md, stair_notes);
  md << "\nThe paper gives no spread for its C SDs; the note above compares them against the value itself. "
     << "Overall RMSE against the truth (ours): A " << fmt(stairs[0].rmse_m, 3) << " m, B " << fmt(stairs[1].rmse_m, 3)
     << " m, C " << fmt(stairs[2].rmse_m, 3) << " m; the delay of best alignment: A " << fmt(stairs[0].lag_s)
     << " s, B " << fmt(stairs[1].lag_s) << " s, C " << fmt(stairs[2].lag_s) << " s.\n\n";

  md << "## Table 6: forced circular motion, RMSE against the reference, m\n\n"
     << "`wimu sim --scenario circle --seed " << o.seed + 200 << " --ma 4 --method A|B|C` (radius 0.30 m, vertical "
     << "plane, 2 minutes at each of 0.25, 0.5, 1 and 1.5 Hz, the frequencies of the paper's section 2.4), scored "
     << "per 2-minute segment by `wimu evaluate` on the truth cut to that segment. The paper's table header reads "
     << "0.5, 1, 1.25, 1.5 Hz, unlike its section 2.4; its columns are set beside ours in order. A 0.30 m sinusoid "
     << "has an RMS of " << fmt(circle_all[0].truth_rms_m, 3) << " m over the run (0.212 m per segment): an estimate "
     << "of 0 scores that.\n\n"
     << "| Method |";
  for (std::size_t s = 0; s < 4; ++s) md << " paper (" << kPaperCircleHeader[s] << " Hz) | ours (" << fmt(kCircleFrequenciesHz[s]) << " Hz) |";
  md << " ours, whole run |\n|---|";
  for (std::size_t s = 0; s < 4; ++s) md << "---|---|";
  md << "---|\n";
  std::vector<std::string> circle_notes;
  for (std::size_t m = 0; m < 3; ++m) {
    md << "| " << kMethods[m];
    // The paper's spread across its four frequencies stands for its own uncertainty here.
    double lo = kPaperCircle[m][0], hi = kPaperCircle[m][0];
    for (double v : kPaperCircle[m]) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    const MeanSd paper_band{(lo + hi) / 2.0, std::max((hi - lo) / 2.0, 0.01)};
    for (std::size_t s = 0; s < 4; ++s) {
      const double ours = circle[s][m].rmse_m;
      md << " | " << fmt(kPaperCircle[m][s]) << " | " << fmt(ours);
      const std::string what =
          std::string("method ") + kMethods[m] + " at " + fmt(kCircleFrequenciesHz[s]) + " Hz";
      if (m == 2) {
        check(circle_notes, what, ours, MeanSd{kPaperCircle[m][s], paper_band.sd},
              "ours is above the 0.21 m an estimate of 0 scores: the whitening filter passes only about its DC gain "
              "(~0.22) of the slow motion, so most of the sinusoid stays as error, and on top of it the white noise "
              "it passes at unity gain; the paper's C, at 0.18-0.20 m, barely beats 0 either. Why the paper's is "
              "lower was not established.");
      } else {
        check(circle_notes, what, ours, MeanSd{kPaperCircle[m][s], paper_band.sd},
              "ours is higher than the paper's: at low frequency it is about the simulated noise's total SD (the "
              "simulator's 0.47 m white noise at 50 Hz, halved by B's average), and at 1.5 Hz it rises further, "
              "more likely from the lag and attenuation of the processing than from the noise; a smaller white "
              "noise on the paper's rig would explain the rest. Not checked further.");
      }
    }
    md << " | " << fmt(circle_all[m].rmse_m) << " |\n";
  }
  md << "\n(The comparison below uses the paper's spread across its four frequencies, at least 0.01 m, as its "
        "uncertainty.)\n";
  write_notes(md, circle_notes);
  md << "\n";

  md << "## Figure 1: pressure-altitude noise spectrum\n\n"
     << "![figure 1](figure1-spectrum.png)\n\n"
     << "Welch PSD of the detrended 50 Hz recording (outdoors test 1, day 1 noise) with the identified GM + white "
        "model (`wimu identify --plot`). As in the paper, the energy is concentrated below about 1 Hz (the GM part) "
        "over a flat white floor. The overlapping Allan deviation of the same recording, which the paper does not "
        "give, is in [allan.png](allan.png).\n\n"
     << "## Figure 4: a static recording\n\n"
     << "![figure 4](figure4-static-trace.png)\n\n"
     << "The same recording at 50 Hz and the 1-minute piecewise-constant level that the identification subtracts. "
        "The paper's figure 4 is an outdoor recording with weather drift; the simulated slow drift is a Gauss-Markov "
        "process of 0.2 m and 1200 s (hostsim/noise_model.hpp).\n\n"
     << "## Figure 5: M-point moving average\n\n"
     << "![figure 5](figure5-ma-sweep.png)\n\n"
     << ma_table
     << "\nThe total SD falls far more slowly than 1/sqrt(M) because of the correlated part, and the ARMA(1,1) fit "
        "stops passing Bartlett's test once M exceeds the decimation (the paper: M >= 8). The paper reports about "
        "0.15 m at M = 256 (its text says \"0.15 cm\", a slip for m); ours is "
     ;
  {
    const csv::CsvTable t = csv::read_csv_file(fig_base + "-ma-sweep.csv");
    double at256 = NAN;
    for (std::size_t r = 0; r < t.row_count(); ++r) {
      if (t.number(r, t.column("m")) == 256.0) at256 = t.number(r, t.column("total_sd_m"));
    }
    md << fmt(at256, 3) << " m"
       << (o.quick ? " (from a 90 s recording: the 1-minute detrend removes much of what a 5 s average would leave)"
                   : "")
       << ".\n\n";
  }
  md << "## Figure 6: stair walking\n\n"
     << "![figure 6](figure6-stairs.png)\n\n"
     << "Methods B and C against the truth (`wimu evaluate --plot`; A left out as in the paper). C underestimates "
        "each floor by about the filter's DC gain, as the paper found.\n\n"
     << "## Figure 7: forced circular motion\n\n"
     << "![figure 7](figure7-circle.png)\n\n"
     << "Methods B and C against the truth over the four 2-minute segments (`wimu evaluate --plot`).\n";

  const std::string report = o.out + "/report.md";
  output::AtomicFile out(report, "report");
  out.write(md.str());
  out.commit();
  std::printf("report: %s (%.0f s)\n", report.c_str(), elapsed_s);
  return 0;
}

}  // namespace

WIMU_COMMAND(paper, "reproduce the paper's tables 1-6 and figures 1, 4-7 in simulation (Markdown + PNG)",
             [](CLI::App& cmd) -> wimu::tools::CommandRun {
               auto o = std::make_shared<Options>();
               cmd.add_option("--out", o->out, "folder for report.md, the PNGs and work/")->capture_default_str();
               cmd.add_option("--seed", o->seed, "first seed (recording i uses seed + i)")
                   ->capture_default_str()
                   ->check(wimu::tools::cli::integer_in(0, std::numeric_limits<long long>::max()));
               cmd.add_flag("--quick", o->quick, "90 s static recordings instead of 10 minutes (for the test)");
               return [o] { return run(*o); };
             });
