// A scratch directory of mkdtemp's under $TMPDIR: mode 0700 and a name no one
// can plant in advance; removed with everything in it when it goes out of
// scope. `check`'s database and the browser profile of `report --figures`.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace sssp::cli {

class ScratchDirectory {
 public:
  /// `prefix`-XXXXXX; path() is empty when it could not be made (errno says why).
  explicit ScratchDirectory(const std::string& prefix) {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    if (!path_.empty()) std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace sssp::cli
