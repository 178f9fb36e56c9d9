#include "tools/output/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "tools/cli/command_registry.hpp"

namespace wimu::tools::output {
namespace {

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The permissions a plain fopen() would have given a new file (0666 less the umask).
mode_t new_file_mode() {
  const mode_t mask = umask(0);
  umask(mask);
  return static_cast<mode_t>(0666 & ~mask);
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path, const std::string& what) : path_(path), what_(what) {
  if (path.empty()) throw Error("empty output path" + (what.empty() ? "" : " for the " + what));
  if (path == "-") {
    mode_ = Mode::standard_output;
    file_ = stdout;
    writing_path_ = "standard output";
    return;
  }
  struct stat st {};
  mode_t mode = new_file_mode();
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      throw Error("cannot write " + (what.empty() ? "" : what + " ") + path + ": is a directory");
    }
    if (!S_ISREG(st.st_mode)) {
      // A device or FIFO: a rename would replace the device node, not write to it.
      mode_ = Mode::direct;
      writing_path_ = path;
      file_ = std::fopen(path.c_str(), "wb");
      if (file_ == nullptr) fail("cannot write", errno);
      return;
    }
    mode = st.st_mode & 07777;  // replacing a file keeps its permissions
  } else if (errno != ENOENT) {
    fail("cannot write", errno);
  }
  const std::string folder = folder_of(path);
  struct stat folder_st {};
  if (::stat(folder.c_str(), &folder_st) != 0) {
    throw Error("cannot write " + (what.empty() ? "" : what + " ") + path + ": folder " + folder +
                " does not exist");
  }
  if (!S_ISDIR(folder_st.st_mode)) {
    throw Error("cannot write " + (what.empty() ? "" : what + " ") + path + ": " + folder +
                " is not a folder");
  }
  std::string pattern = (folder == "/" ? "" : folder) + "/." + name_of(path) + ".XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  const int fd = ::mkstemp(buffer.data());
  if (fd < 0) fail("cannot create a temporary file for", errno);
  writing_path_ = buffer.data();
  if (::fchmod(fd, mode) != 0) {
    const int e = errno;
    ::close(fd);
    ::unlink(writing_path_.c_str());
    fail("cannot set the permissions of the temporary file for", e);
  }
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    const int e = errno;
    ::close(fd);
    ::unlink(writing_path_.c_str());
    fail("cannot write", e);
  }
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::fail(const std::string& doing, int error_number) {
  discard();
  throw Error(doing + " " + (what_.empty() ? "" : what_ + " ") + path_ + ": " +
              std::strerror(error_number));
}

void AtomicFile::write(const void* data, std::size_t length) {
  if (file_ == nullptr) throw Error("internal: write to " + path_ + " after commit");
  if (length == 0) return;
  if (std::fwrite(data, 1, length, file_) != length) fail("write error on", errno != 0 ? errno : EIO);
}

void AtomicFile::finish() {
  if (file_ == nullptr) throw Error("internal: " + path_ + " finished twice");
  errno = 0;
  const bool had_error = std::ferror(file_) != 0;
  if (mode_ == Mode::standard_output) {
    const bool flushed = std::fflush(file_) == 0;
    file_ = nullptr;
    finished_ = true;
    if (had_error || !flushed) {
      throw Error("write error on " + (what_.empty() ? "" : what_ + " on ") + "standard output" +
                  (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()));
    }
    return;
  }
  if (had_error) fail("write error on", errno != 0 ? errno : EIO);
  if (std::fflush(file_) != 0) fail("write error on", errno);
  // The data is on the disk before the name points at it (a crash leaves old or new, whole).
  if (mode_ == Mode::temporary && ::fsync(::fileno(file_)) != 0) fail("write error on", errno);
  std::FILE* f = file_;
  file_ = nullptr;
  finished_ = true;
  if (std::fclose(f) != 0) {
    const int e = errno;
    discard();
    throw Error("write error on " + (what_.empty() ? "" : what_ + " ") + path_ + ": " + std::strerror(e));
  }
}

void AtomicFile::publish() {
  if (!finished_) throw Error("internal: " + path_ + " published before it was finished");
  finished_ = false;
  if (mode_ != Mode::temporary) return;
  if (::rename(writing_path_.c_str(), path_.c_str()) != 0) {
    const int e = errno;
    ::unlink(writing_path_.c_str());
    throw Error("cannot write " + (what_.empty() ? "" : what_ + " ") + path_ + ": rename failed: " +
                std::strerror(e));
  }
}

void AtomicFile::discard() noexcept {
  if (finished_) {
    // Closed but not renamed: the temporary file is still there.
    finished_ = false;
    if (mode_ == Mode::temporary) ::unlink(writing_path_.c_str());
    return;
  }
  if (file_ == nullptr) return;
  if (mode_ == Mode::standard_output) {
    // Already on its way to the reader; nothing to take back.
    std::fflush(file_);
    file_ = nullptr;
    return;
  }
  std::fclose(file_);
  file_ = nullptr;
  if (mode_ == Mode::temporary) ::unlink(writing_path_.c_str());
}

}  // namespace wimu::tools::output
