#include "tools/can/ready_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "tools/cli/command_registry.hpp"

namespace wimu::tools::can {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what, int error) {
  throw Error("ready file '" + path + "': cannot " + what + ": " + std::strerror(error));
}

}  // namespace

void write_ready_file(const std::string& path, const std::string& content) {
  if (path.empty()) throw Error("empty ready file path");
  // Same folder as the final name: rename() is atomic only within one file system.
  const std::string temporary = path + ".tmp";
  std::FILE* f = std::fopen(temporary.c_str(), "w");
  if (f == nullptr) fail(path, "create " + temporary, errno);
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const int write_error = errno;
  if (std::fclose(f) != 0 || !written) {
    const int error = written ? errno : write_error;
    std::remove(temporary.c_str());
    fail(path, "write " + temporary, error);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    fail(path, "rename " + temporary + " to it", error);
  }
}

}  // namespace wimu::tools::can
