// An output file written whole or not at all. The tools' rule (docs/identification.md,
// "Output files"):
//   - a path that is a regular file or does not exist yet is written to a temporary file in
//     the same folder (".NAME.XXXXXX") and renamed over NAME by commit(), after every write,
//     the flush, fsync and close have succeeded; a failure, or an AtomicFile destroyed without
//     commit() (an exception on the way), removes the temporary file and leaves NAME as it was;
//   - "-" is stdout, written directly; commit() flushes it and reports a write error;
//   - an existing file that is not a regular file (/dev/null, /dev/full, a FIFO, a terminal)
//     cannot be replaced by a rename, so it is written directly, every error checked;
//   - a directory, or a path whose folder does not exist, is refused at construction.
// Errors are wimu::tools::Error naming the path and the system's reason.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace wimu::tools::output {

class AtomicFile {
 public:
  // Opens the output (binary: the bytes are written as given). `what` names it in messages
  // ("capture", "truth CSV"); empty for plain "cannot write PATH".
  explicit AtomicFile(const std::string& path, const std::string& what = "");
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] std::FILE* file() const { return file_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  // The file being written (the temporary one until commit(); `path` when written directly).
  [[nodiscard]] const std::string& writing_path() const { return writing_path_; }
  [[nodiscard]] bool is_stdout() const { return mode_ == Mode::standard_output; }

  // Writes `length` bytes; throws on a short write.
  void write(const void* data, std::size_t length);
  void write(const std::string& text) { write(text.data(), text.size()); }

  // Makes the output final: finish() then publish(). Throws on any error, after removing the
  // temporary file. Once only; nothing may be written afterwards.
  void commit() {
    finish();
    publish();
  }
  // The two halves of commit(), for a command with several outputs that should appear together
  // or not at all: finish() every one (flush, fsync, close: where a full disk shows), then
  // publish() every one (the renames).
  void finish();
  void publish();
  // Drops the output now (the destructor does the same): the temporary file is removed.
  void discard() noexcept;

 private:
  enum class Mode { temporary, direct, standard_output };
  [[noreturn]] void fail(const std::string& doing, int error_number);

  std::string path_;
  std::string what_;
  std::string writing_path_;
  std::FILE* file_ = nullptr;
  Mode mode_ = Mode::temporary;
  bool finished_ = false;
};

}  // namespace wimu::tools::output
