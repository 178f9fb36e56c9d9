// Checks on the paths a command is given, made before any output is created:
//   - an input must be a readable file (or "-"): a directory or a missing file is refused with
//     its path;
//   - no output may be an input, nor another output: compared by filesystem identity (device
//     and inode, so a second name through a link or "./" is caught), or for outputs that do not
//     exist yet by their absolute, normalised path. Devices and FIFOs (/dev/null) are not
//     files that could be lost and may be named more than once; "-" (stdout) may be named by
//     at most one output.
#pragma once

#include <string>
#include <vector>

namespace wimu::tools::output {

// One path with the name it has on the command line ("--out", "CAPTURE").
struct NamedPath {
  std::string option;
  std::string path;
};

// Throws wimu::tools::Error "<path>: is a directory, not a <what>" and the like.
void require_input_file(const std::string& path, const std::string& what);

// Throws wimu::tools::Error naming both options when two paths are the same file. Empty paths
// (an option not given) are ignored.
void refuse_overlapping_paths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

}  // namespace wimu::tools::output
