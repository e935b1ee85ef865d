#include "sweep/cli/output_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace sssp::cli {
namespace {

std::string SystemError(int error_number) { return std::strerror(error_number); }

}  // namespace

std::optional<FileIdentity> IdentityOf(const std::filesystem::path& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return std::nullopt;
  return FileIdentity{info.st_dev, info.st_ino};
}

std::string RefuseOutputOverInput(const std::filesystem::path& output,
                                  const std::vector<std::filesystem::path>& inputs) {
  const std::optional<FileIdentity> written = IdentityOf(output);
  if (!written) return "";
  for (const std::filesystem::path& input : inputs) {
    if (input.empty()) continue;
    if (IdentityOf(input) == written) {
      return output.string() + ": error: the output is the input " + input.string() +
             " (the same file); writing it would destroy the input, so give another output path";
    }
  }
  return "";
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {}

OutputFile::~OutputFile() {
  if (!temporary_.empty()) {
    file_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

bool OutputFile::Open(const std::vector<std::filesystem::path>& inputs, std::string* error) {
  if (is_standard_output()) return true;
  if (std::string refused = RefuseOutputOverInput(path_, inputs); !refused.empty()) {
    *error = refused;
    return false;
  }
  // The rename replaces the file a symbolic link points to, not the link.
  std::error_code ec;
  target_ = std::filesystem::weakly_canonical(std::filesystem::absolute(path_), ec);
  if (ec) target_ = path_;
  struct stat info {};
  const bool exists = ::stat(target_.c_str(), &info) == 0;
  if (exists && S_ISDIR(info.st_mode)) {
    *error = path_ + ": error: is a directory; give a file name";
    return false;
  }
  if (exists && !S_ISREG(info.st_mode)) {
    // /dev/null, a FIFO, a terminal: nothing to replace, written as it is.
    file_.open(target_, std::ios::binary);
    if (!file_) {
      *error = path_ + ": error: cannot write the file: " + SystemError(errno);
      return false;
    }
    return true;
  }
  std::string pattern =
      (target_.parent_path() / ("." + target_.filename().string() + ".partial-XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) {
    *error = path_ + ": error: cannot create a file in " + target_.parent_path().string() + ": " +
             SystemError(errno);
    return false;
  }
  // mkstemp makes the file 0600; the result gets the permissions the target
  // had, or those a new file would get.
  mode_t mode;
  if (exists) {
    mode = info.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::fchmod(fd, mode);
  ::close(fd);
  temporary_ = pattern;
  file_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!file_) {
    *error = path_ + ": error: cannot write the file: " + SystemError(errno);
    return false;
  }
  return true;
}

std::ostream& OutputFile::stream() {
  if (is_standard_output()) return std::cout;
  return file_;
}

bool OutputFile::Commit(std::string* error) {
  if (is_standard_output()) {
    std::cout.flush();
    if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
      *error = "standard output: error: writing failed";
      return false;
    }
    return true;
  }
  file_.flush();
  const int flush_errno = errno;
  file_.close();
  if (file_.fail()) {
    *error = path_ + ": error: writing failed: " + SystemError(flush_errno ? flush_errno : EIO) +
             (temporary_.empty() ? "" : "; " + path_ + " is left as it was");
    return false;
  }
  if (temporary_.empty()) return true;
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
    *error = path_ + ": error: cannot replace the file: " + SystemError(errno);
    return false;
  }
  temporary_.clear();
  return true;
}

bool WriteWholeFile(const std::string& path, const std::string& text,
                    const std::vector<std::filesystem::path>& inputs, std::string* error) {
  OutputFile out(path);
  if (!out.Open(inputs, error)) return false;
  out.stream() << text;
  return out.Commit(error);
}

bool CloseStandardOutput() {
  std::cout.flush();
  bool ok = static_cast<bool>(std::cout);
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) ok = false;
  // A close can report what the last write could not (an NFS server); a
  // standard output the caller closed (`>&-`) lost nothing if nothing failed.
  if (std::fclose(stdout) != 0 && errno != EBADF) ok = false;
  return ok;
}

}  // namespace sssp::cli
