#include "tools/output/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "tools/cli/command_registry.hpp"
#include "tools/csv/csv_writer.hpp"

namespace {

namespace fs = std::filesystem;
using wimu::tools::Error;
using wimu::tools::output::AtomicFile;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/wimu-atomic-test-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  [[nodiscard]] std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string read(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static void write_text(const std::string& p, const std::string& text) { std::ofstream(p) << text; }
  // Names in the folder: a temporary file left behind would show here.
  [[nodiscard]] std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }

  fs::path dir_;
};

TEST_F(AtomicFileTest, TheNameAppearsOnlyAtCommit) {
  const std::string p = path("out.csv");
  AtomicFile f(p);
  f.write("abc\n");
  EXPECT_FALSE(fs::exists(p));
  EXPECT_NE(f.writing_path(), p);
  EXPECT_EQ(fs::path(f.writing_path()).parent_path(), dir_);
  f.commit();
  EXPECT_EQ(read(p), "abc\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, WithoutCommitTheOldFileStaysAndNoTemporaryIsLeft) {
  const std::string p = path("old.csv");
  write_text(p, "old content\n");
  {
    AtomicFile f(p);
    f.write("new, half written");
  }
  EXPECT_EQ(read(p), "old content\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, AnExceptionOnTheWayLeavesNothing) {
  const std::string p = path("new.csv");
  try {
    AtomicFile f(p);
    f.write("partial");
    throw std::runtime_error("bad input found half-way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFileTest, TwoOutputsAppearTogetherOrNotAtAll) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string p = path("capture.bin");
  AtomicFile first(p);
  first.write("bytes");
  AtomicFile second("/dev/full");
  second.write("more bytes");
  first.finish();
  EXPECT_THROW(second.finish(), Error);
  // The command stops here (the exception); the first output must not appear.
  first.discard();
  EXPECT_FALSE(fs::exists(p));
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFileTest, ReplacingAFileKeepsItsPermissions) {
  const std::string p = path("mode.csv");
  write_text(p, "x");
  ASSERT_EQ(chmod(p.c_str(), 0640), 0);
  AtomicFile f(p);
  f.write("y");
  f.commit();
  struct stat st {};
  ASSERT_EQ(stat(p.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST_F(AtomicFileTest, ANewFileGetsTheUmaskPermissions) {
  const mode_t old = umask(022);
  const std::string p = path("new-mode.csv");
  {
    AtomicFile f(p);
    f.write("y");
    f.commit();
  }
  umask(old);
  struct stat st {};
  ASSERT_EQ(stat(p.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST_F(AtomicFileTest, ADirectoryIsRefusedWithItsPath) {
  try {
    AtomicFile f(dir_.string(), "capture");
    FAIL() << "a directory was accepted as an output";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(dir_.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("capture"), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFileTest, AMissingFolderIsRefused) {
  EXPECT_THROW(AtomicFile(path("no-such-folder/out.csv")), Error);
}

TEST_F(AtomicFileTest, AFullDeviceFailsAtCommitAtTheLatest) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  bool failed = false;
  try {
    AtomicFile f("/dev/full");
    f.write("some bytes that cannot be written\n");
    f.commit();
  } catch (const Error& e) {
    failed = true;
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(failed);
}

TEST_F(AtomicFileTest, ADeviceIsWrittenDirectlyNotReplaced) {
  AtomicFile f("/dev/null");
  EXPECT_EQ(f.writing_path(), "/dev/null");
  f.write("discarded");
  f.commit();
  struct stat st {};
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(AtomicFileTest, CsvWriterOutputIsAtomicToo) {
  const std::string p = path("samples.csv");
  write_text(p, "old\n");
  {
    wimu::tools::csv::CsvWriter w(p);
    w.header({"a", "b"});
    w.cell(1.0, 1).cell(2.0, 1);
    w.end_row();
    // no close(): the run failed
  }
  EXPECT_EQ(read(p), "old\n");
  EXPECT_EQ(entries(), 1u);
  {
    wimu::tools::csv::CsvWriter w(p);
    w.header({"a", "b"});
    w.cell(1.0, 1).cell(2.0, 1);
    w.end_row();
    w.close();
  }
  EXPECT_EQ(read(p), "a,b\n1.0,2.0\n");
}

TEST_F(AtomicFileTest, CsvWriterReportsAFullDisk) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  wimu::tools::csv::CsvWriter w("/dev/full");
  w.header({"a"});
  EXPECT_THROW(w.close(), Error);
}

}  // namespace
