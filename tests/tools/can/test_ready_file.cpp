// The readiness file can-dump creates once its socket is bound: complete content under the
// final name, no temporary left behind, and a failure that names the path instead of a
// silent success (a waiting script would otherwise hang until its timeout).
#include "tools/can/ready_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tools/cli/command_registry.hpp"

namespace wimu::tools::can {
namespace {

namespace fs = std::filesystem;

class ReadyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "wimu-ready-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::string read_all(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_F(ReadyFile, AppearsWithItsContentAndNoTemporaryBesideIt) {
  const fs::path path = dir_ / "ready";
  write_ready_file(path.string(), "vcan0\n");
  EXPECT_EQ(read_all(path), "vcan0\n");
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1u) << "the temporary file was left behind";
}

TEST_F(ReadyFile, ReplacesAStaleFileWhole) {
  const fs::path path = dir_ / "ready";
  std::ofstream(path) << "an older and longer content\n";
  write_ready_file(path.string(), "can0\n");
  EXPECT_EQ(read_all(path), "can0\n");
}

TEST_F(ReadyFile, AFolderThatDoesNotExistIsAnErrorNamingThePath) {
  const std::string path = (dir_ / "missing" / "ready").string();
  try {
    write_ready_file(path, "vcan0\n");
    FAIL() << "no error for " << path;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_ready_file("", "vcan0\n"), Error);
}

}  // namespace
}  // namespace wimu::tools::can
