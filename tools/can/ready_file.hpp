// A readiness file: a program that another process must not race (a receiver that has to be
// listening before the sender starts) creates it once it is ready, so scripts and tests wait
// for the file instead of guessing with a sleep. The file appears complete or not at all: it
// is written under a temporary name in the same folder and renamed into place. It is never
// removed by the writer, so the waiting side removes it before starting the program.
#pragma once

#include <string>

namespace wimu::tools::can {

// Writes `content` to `path` atomically (temporary file + rename). Throws wimu::tools::Error
// naming the path when the file cannot be created, written, closed or renamed.
void write_ready_file(const std::string& path, const std::string& content);

}  // namespace wimu::tools::can
