#include "hostsim/recorded_trace.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace wimu::hostsim {
namespace {

const std::string kCal =
    "# bmp085 calibration: ac1=408 ac2=-72 ac3=-14383 ac4=32741 ac5=32757 ac6=23153 b1=6190 "
    "b2=4 mb=-32768 mc=-8711 md=2868\n";

TEST(RecordedTrace, LoadsColumnsByNameInAnyOrderIgnoringOthers) {
  const std::string text = "# a note\n" + kCal +
                           "seq,up,flags,ut,oss,t_s\r\n"
                           "0,23843,0,27898,0,0.00\r\n"
                           "# mid-file comment\n"
                           "\n"
                           "1,23844,5,27898,0,0.02\n"
                           "2,95372,0,27950,2,0.04";
  RecordedTrace t;
  std::string error;
  ASSERT_TRUE(parse_raw_csv(text, "x.csv", t, error)) << error;
  ASSERT_EQ(t.samples.size(), 3u);
  EXPECT_EQ(t.samples[0].up, 23843u);
  EXPECT_EQ(t.samples[0].ut, 27898u);
  EXPECT_EQ(t.samples[2].oss, 2u);
  EXPECT_EQ(t.samples[2].up, 95372u);
  EXPECT_DOUBLE_EQ(t.t_s[1], 0.02);
  const std::uint16_t expected[11] = {408, 0xFFB8, 0xC7D1, 32741, 32757, 23153,
                                      6190, 4, 0x8000, 0xDDF9, 2868};
  for (int i = 0; i < 11; ++i) EXPECT_EQ(t.calibration_words[i], expected[i]) << i;
  EXPECT_EQ(format_calibration_comment(t.calibration_words) + "\n", kCal);
}

TEST(RecordedTrace, LoadsAFileAndNamesItInErrors) {
  const std::string path = ::testing::TempDir() + "hostsim_trace.csv";
  {
    std::ofstream f(path);
    f << kCal << "t_s,oss,ut,up\n0,0,27898,23843\n0.02,0,27898,-1\n";
  }
  RecordedTrace t;
  std::string error;
  EXPECT_FALSE(load_raw_csv(path, t, error));
  EXPECT_EQ(error.rfind(path + ":4: up '-1'", 0), 0u) << error;
  EXPECT_FALSE(load_raw_csv(path + ".missing", t, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos);
  std::remove(path.c_str());
}

struct Bad {
  const char* name;
  std::string text;
  const char* expected;  // prefix of the message
};

TEST(RecordedTrace, RejectsBadInputWithFileAndLine) {
  const std::string header = "t_s,oss,ut,up\n";
  const Bad cases[] = {
      {"no calibration", header + "0,0,1,2\n", "b.csv: no '# bmp085 calibration"},
      {"no header", kCal, "b.csv: no header row"},
      {"missing column", kCal + "t_s,oss,ut\n", "b.csv:2: header has no 'up'"},
      {"duplicate column", kCal + "t_s,oss,ut,up,up\n", "b.csv:2: column 'up' appears twice"},
      {"short row", kCal + header + "0,0,1\n", "b.csv:3: row has 3 fields"},
      {"oss", kCal + header + "0,4,1,2\n", "b.csv:3: oss '4'"},
      {"ut range", kCal + header + "0,0,65536,2\n", "b.csv:3: ut '65536'"},
      {"up range", kCal + header + "0,0,1,65536\n", "b.csv:3: up '65536' is not an integer in 0..65535"},
      {"up range oss 3", kCal + header + "0,3,1,524288\n", "b.csv:3: up '524288' is not an integer in 0..524287"},
      {"junk", kCal + header + "0,0,1,2x\n", "b.csv:3: up '2x'"},
      {"float ut", kCal + header + "0,0,1.5,2\n", "b.csv:3: ut '1.5'"},
      {"t_s", kCal + header + "abc,0,1,2\n", "b.csv:3: t_s 'abc'"},
      {"t_s nan", kCal + header + "nan,0,1,2\n", "b.csv:3: t_s 'nan'"},
      {"backwards", kCal + header + "1,0,1,2\n0.5,0,1,2\n", "b.csv:4: t_s 0.5 goes backwards"},
      {"cal missing key", "# bmp085 calibration: ac1=408\n" + header, "b.csv:1: calibration key 'ac2' missing"},
      {"cal range", "# bmp085 calibration: ac1=40800 ac2=-72 ac3=-14383 ac4=32741 ac5=32757 "
                    "ac6=23153 b1=6190 b2=4 mb=-32768 mc=-8711 md=2868\n" + header,
       "b.csv:1: calibration ac1='40800'"},
      {"cal unsigned", "# bmp085 calibration: ac1=408 ac2=-72 ac3=-14383 ac4=-1 ac5=32757 "
                       "ac6=23153 b1=6190 b2=4 mb=-32768 mc=-8711 md=2868\n" + header,
       "b.csv:1: calibration ac4='-1'"},
      {"cal key", "# bmp085 calibration: ac9=1\n", "b.csv:1: unknown calibration key 'ac9'"},
      {"cal twice", kCal + kCal, "b.csv:2: second calibration comment"},
  };
  for (const Bad& c : cases) {
    RecordedTrace t;
    t.source = "untouched";
    std::string error;
    EXPECT_FALSE(parse_raw_csv(c.text, "b.csv", t, error)) << c.name;
    EXPECT_EQ(error.rfind(c.expected, 0), 0u) << c.name << ": " << error;
    EXPECT_EQ(t.source, "untouched") << c.name;
  }
}

}  // namespace
}  // namespace wimu::hostsim
