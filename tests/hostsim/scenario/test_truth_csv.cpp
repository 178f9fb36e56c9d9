#include "hostsim/truth_csv.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace wimu::hostsim {
namespace {

TEST(TruthCsv, RowFormatIsFixed) {
  TruthSample s;
  s.t_s = 1.02;
  s.height_m = 1.7;
  s.pressure_pa = 101304.5678;
  s.temperature_c = 24.25;
  s.plateau = 1;
  EXPECT_EQ(format_truth_row(s), "1.0200,1.700000,101304.568,24.2500,1");
  s.height_m = -1e-9;
  s.plateau = -1;
  EXPECT_EQ(format_truth_row(s), "1.0200,0.000000,101304.568,24.2500,-1");
}

TEST(TruthCsv, WriterPutsTheHeaderFirst) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    TruthCsvWriter w(f);
    TruthSample s;
    s.pressure_pa = 100000.0;
    s.temperature_c = 20.0;
    s.plateau = 0;
    w.write(s);
    EXPECT_TRUE(w.ok());
    EXPECT_EQ(w.rows(), 1u);
  }
  std::rewind(f);
  char buffer[256] = {};
  const std::size_t n = std::fread(buffer, 1, sizeof buffer - 1, f);
  std::fclose(f);
  EXPECT_EQ(std::string(buffer, n),
            "t_s,height_m,pressure_pa,temperature_c,plateau\n0.0000,0.000000,100000.000,20.0000,0\n");
}

}  // namespace
}  // namespace wimu::hostsim
