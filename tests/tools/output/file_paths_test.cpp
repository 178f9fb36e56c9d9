#include "tools/output/file_paths.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "tools/cli/command_registry.hpp"

namespace {

namespace fs = std::filesystem;
using wimu::tools::Error;
using wimu::tools::output::refuse_overlapping_paths;
using wimu::tools::output::require_input_file;

class FilePathsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/wimu-paths-test-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
    input_ = (dir_ / "in.bin").string();
    std::ofstream(input_) << "data";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string input_;
};

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(FilePathsTest, AnOutputOverTheInputIsRefusedWhateverItsSpelling) {
  const std::string dotted = (dir_ / "." / "in.bin").string();
  const std::string linked = (dir_ / "hard-link").string();
  fs::create_hard_link(input_, linked);
  for (const std::string& out : {input_, dotted, linked}) {
    const std::string m = message_of([&] { refuse_overlapping_paths({{"CAPTURE", input_}}, {{"--out", out}}); });
    EXPECT_NE(m.find("--out"), std::string::npos) << out << ": " << m;
    EXPECT_NE(m.find("CAPTURE"), std::string::npos) << out << ": " << m;
  }
}

TEST_F(FilePathsTest, TwoOutputsOfTheSameNewNameAreRefused) {
  const std::string out = (dir_ / "new.csv").string();
  const std::string other = (dir_ / "sub" / ".." / "new.csv").string();
  fs::create_directory(dir_ / "sub");
  EXPECT_THROW(refuse_overlapping_paths({}, {{"--out", out}, {"--truth", other}}), Error);
  EXPECT_THROW(refuse_overlapping_paths({}, {{"--out", "-"}, {"--truth", "-"}}), Error);
}

TEST_F(FilePathsTest, DistinctFilesDevicesAndStdioPass) {
  EXPECT_NO_THROW(refuse_overlapping_paths({{"INPUT", input_}},
                                           {{"--out", (dir_ / "a.csv").string()},
                                            {"--truth", (dir_ / "b.csv").string()},
                                            {"--json", ""}}));
  EXPECT_NO_THROW(refuse_overlapping_paths({{"INPUT", "-"}}, {{"--out", "-"}}));
  EXPECT_NO_THROW(refuse_overlapping_paths({}, {{"--out", "/dev/null"}, {"--truth", "/dev/null"}}));
}

TEST_F(FilePathsTest, ADirectoryAsInputSaysSo) {
  const std::string m = message_of([&] { require_input_file(dir_.string(), "capture"); });
  EXPECT_NE(m.find(dir_.string()), std::string::npos) << m;
  EXPECT_NE(m.find("is a directory"), std::string::npos) << m;
  const std::string missing = message_of([&] { require_input_file((dir_ / "nope").string(), "capture"); });
  EXPECT_NE(missing.find("nope"), std::string::npos) << missing;
  EXPECT_NO_THROW(require_input_file(input_, "capture"));
}

}  // namespace
