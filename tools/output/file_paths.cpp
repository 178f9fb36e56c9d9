#include "tools/output/file_paths.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "tools/cli/command_registry.hpp"

namespace wimu::tools::output {
namespace {

struct Identity {
  bool exists = false;
  bool special = false;  // an existing device, FIFO or socket
  dev_t device = 0;
  ino_t inode = 0;
  std::string normalised;
};

Identity identify(const std::string& path) {
  Identity id;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.special = !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
    id.device = st.st_dev;
    id.inode = st.st_ino;
  }
  std::error_code ec;
  const auto absolute = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  id.normalised = ec ? std::filesystem::path(path).lexically_normal().string() : absolute.string();
  return id;
}

bool same_file(const NamedPath& a, const NamedPath& b) {
  if (a.path == "-" || b.path == "-") return a.path == b.path;
  const Identity x = identify(a.path);
  const Identity y = identify(b.path);
  if (x.special || y.special) return false;
  if (x.exists && y.exists) return x.device == y.device && x.inode == y.inode;
  if (x.exists != y.exists) return false;
  return x.normalised == y.normalised;
}

std::string describe(const NamedPath& p) {
  return p.option + " " + (p.path == "-" ? std::string("- (standard output/input)") : p.path);
}

}  // namespace

void require_input_file(const std::string& path, const std::string& what) {
  if (path == "-") return;
  if (path.empty()) throw Error("empty path for the " + what);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw Error(path + ": cannot read the " + what + ": " + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) throw Error(path + ": is a directory, not a " + what);
}

void refuse_overlapping_paths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    if (out.path.empty()) continue;
    for (const NamedPath& in : inputs) {
      if (in.path.empty()) continue;
      // Reading stdin and writing stdout is not a conflict.
      if (in.path == "-" || out.path == "-") continue;
      if (same_file(in, out)) {
        throw Error(describe(out) + " is the input " + describe(in) +
                    ": refusing to overwrite an input (choose another output name)");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (outputs[j].path.empty()) continue;
      if (same_file(outputs[j], out)) {
        throw Error(describe(out) + " and " + describe(outputs[j]) +
                    " are the same file: give each output its own name");
      }
    }
  }
}

}  // namespace wimu::tools::output
