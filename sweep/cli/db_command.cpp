#include "sweep/cli/db_command.h"

#include <iostream>
#include <map>

#include "sweep/cli/exit_codes.h"
#include "sweep/cli/path_option.h"
#include "sweep/store/merge.h"
#include "sweep/store/results_store.h"

namespace sssp::sweep {
namespace {

// "1, 4, 7, … (57 in all)": the first few of a list of case indexes.
std::string FirstFew(const std::vector<std::int64_t>& indexes) {
  constexpr size_t kShown = 8;
  std::string out;
  for (size_t i = 0; i < indexes.size() && i < kShown; ++i)
    out += (i ? ", " : "") + std::to_string(indexes[i]);
  if (indexes.size() > kShown) out += ", …";
  return out;
}

std::string MergeFooter() {
  return cli::HelpFooter(
      "sssp db merge results.sqlite shard-*.sqlite",
      {cli::kExitBadInput, cli::kExitNotConverged, cli::kExitInterrupted, cli::kExitDatabase},
      "some case is in no shard (a shard died): rerun that shard, then merge again");
}

}  // namespace

DbCommand::DbCommand(CLI::App& app) {
  db_ = app.add_subcommand("db", "Work on results databases");
  db_->require_subcommand(1);
  db_->footer(MergeFooter());
  merge_ = db_->add_subcommand(
      "merge", "Join the shard databases of one study (sssp study run --shard I/N) into OUT");
  merge_->add_option("OUT", out_, "Merged database (created when absent; merging again is safe)")
      ->required()
      ->check(cli::NonEmptyPath());
  merge_->add_option("SHARDS", shards_, "Shard databases")->required()->check(cli::NonEmptyPath());
  merge_->footer(MergeFooter());
}

namespace {

// The merge of an optimize study's shards: its evaluations, and how to finish
// it (a run of the merged study replays them and stores the optimum). Its
// failed cases are infeasible points, not a failure (exit 0); a shard no
// input is exits 4.
int ReportOptimizeMerge(const MergeResult& r, const std::string& out, size_t inputs) {
  std::cout << "optimize study " << r.study << " in " << out << ": " << r.total << " evaluations; "
            << r.copied << " copied from " << inputs << " databases, " << r.already
            << " there already; " << r.failed << " failed (infeasible points); table "
            << ResultsStore::TableName(r.study) << '\n';
  for (int index : r.absent_shards) {
    std::cout << "  shard " << index << "/" << *r.shard_count
              << ": no database given (its starts' evaluations are missing)\n";
  }
  if (!r.absent_shards.empty()) {
    std::cout << "run each with `sssp study run STUDY --shard I/N --db ITS-FILE`, then merge "
                 "again\n";
    return cli::kExitInterrupted;
  }
  std::cout << "not finished: run `sssp study run STUDY --db " << out
            << "` to finish it (it replays every stored evaluation, runs the post-optimal "
               "steps and stores the optimum)\n";
  return cli::kExitOk;
}

}  // namespace

bool DbCommand::parsed() const { return db_->parsed(); }

int DbCommand::Run() const {
  std::vector<std::filesystem::path> paths(shards_.begin(), shards_.end());
  try {
    const MergeResult r = MergeShards(out_, paths);
    if (r.optimize) return ReportOptimizeMerge(r, out_, paths.size());
    std::cout << "study " << r.study << " in " << out_ << ": " << r.total << " cases; "
              << r.copied << " copied from " << paths.size() << " databases, "
              << r.already << " there already; " << r.failed << " failed; table "
              << ResultsStore::TableName(r.study) << '\n';
    if (!r.missing.empty()) {
      std::cout << r.missing.size() << " cases are in no shard (a shard died or did not run):\n";
      if (r.shard_count) {
        std::map<int, std::vector<std::int64_t>> by_shard;
        for (std::int64_t i : r.missing)
          by_shard[static_cast<int>(i % *r.shard_count) + 1].push_back(i);
        for (const auto& [index, cases] : by_shard) {
          std::cout << "  shard " << index << "/" << *r.shard_count << ": " << cases.size()
                    << " cases (case index " << FirstFew(cases) << ")\n";
        }
        for (int index : r.absent_shards) {
          std::cout << "  shard " << index << "/" << *r.shard_count
                    << ": no database given\n";
        }
        std::cout << "rerun each with `sssp study run STUDY --shard I/N --db ITS-FILE` (it "
                     "resumes), then merge again\n";
      } else {
        std::cout << "  case index " << FirstFew(r.missing) << '\n';
      }
    }
    if (!r.missing.empty()) return cli::kExitInterrupted;
    return r.failed > 0 ? cli::kExitNotConverged : cli::kExitOk;
  } catch (const MergeRefused& e) {
    std::cerr << "error: " << e.what() << '\n';
    return cli::kExitBadInput;
  } catch (const StoreError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return cli::kExitDatabase;
  }
}

}  // namespace sssp::sweep
