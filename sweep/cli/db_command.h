// `sssp db merge OUT.sqlite SHARD.sqlite...`: joins the databases of a
// study's shards (docs/sweep.md §Shards). Exit codes (sweep/cli/exit_codes.h):
// 0 every case merged and converged; 2 shards of different studies or sssp
// versions (nothing written); 3 every case merged, some failed; 4 some case
// is in no shard (listed with its shard: rerun that shard, merge again);
// 5 a database could not be read or written.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace sssp::sweep {

class DbCommand {
 public:
  explicit DbCommand(CLI::App& app);
  bool parsed() const;
  int Run() const;

 private:
  CLI::App* db_ = nullptr;
  CLI::App* merge_ = nullptr;
  std::string out_;
  std::vector<std::string> shards_;
};

}  // namespace sssp::sweep
