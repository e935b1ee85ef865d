// The files a command writes: whole or not at all, and never one of its inputs.
//
// An output is written to a temporary file beside its target and renamed over
// the target once every byte is written, flushed and closed, so a failure
// (a full disk, a signal, a crash) never leaves half a file under the final
// name, and an existing file is replaced only by a complete one. An output
// that is one of the command's inputs (its deck, its study, its database) is
// refused before anything is written, by identity (device and inode), not by
// name: `-o ./a.sqlite`, a hard link and a symbolic link to the input are
// all the input. A target that exists and is not a regular file (/dev/null,
// a FIFO) is written in place. "" and "-" are standard output.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace sssp::cli {

/// Where a file lives, whatever path names it.
struct FileIdentity {
  dev_t device = 0;
  ino_t inode = 0;
  bool operator==(const FileIdentity&) const = default;
};

/// The identity of the file `path` names (links followed), or nothing when
/// it does not exist.
std::optional<FileIdentity> IdentityOf(const std::filesystem::path& path);

/// "" when `output` names none of `inputs`; else the message that refuses it.
/// `inputs` that do not exist are skipped.
std::string RefuseOutputOverInput(const std::filesystem::path& output,
                                  const std::vector<std::filesystem::path>& inputs);

class OutputFile {
 public:
  /// `path` "" or "-" is standard output.
  explicit OutputFile(std::string path);
  ~OutputFile();  // an uncommitted temporary file is removed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Refuses an output that is one of `inputs`, then creates the temporary
  /// file. False with a message "PATH: error: ..." in `error`.
  bool Open(const std::vector<std::filesystem::path>& inputs, std::string* error);

  /// Where to write; valid after a successful Open.
  std::ostream& stream();

  /// Flushes and closes what was written and renames it over the target
  /// (standard output: flushes it). False with a message when any write, the
  /// flush, the close or the rename failed; the target is then untouched.
  bool Commit(std::string* error);

  bool is_standard_output() const { return path_.empty() || path_ == "-"; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::filesystem::path target_;     ///< the file the rename replaces (links resolved)
  std::filesystem::path temporary_;  ///< empty when written in place or committed
  std::ofstream file_;
};

/// Writes `text` to `path` whole (OutputFile); a message and false on failure.
bool WriteWholeFile(const std::string& path, const std::string& text,
                    const std::vector<std::filesystem::path>& inputs, std::string* error);

/// Flushes and closes standard output at the end of a command; false when
/// anything written to it was lost (a full disk, a closed pipe).
bool CloseStandardOutput();

}  // namespace sssp::cli
