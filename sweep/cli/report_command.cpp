#include "sweep/cli/report_command.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>

#include "sweep/analysis/constraint.h"
#include "sweep/analysis/results_reader.h"
#include "sweep/cli/exit_codes.h"
#include "sweep/cli/number_option.h"
#include "sweep/cli/output_file.h"
#include "sweep/cli/path_option.h"
#include "sweep/cli/scratch_directory.h"
#include "sweep/cli/stop_signals.h"
#include "sweep/cli/store_notes.h"
#include "sweep/report/html_report.h"

namespace sssp::sweep {
namespace {

using cli::kExitBadInput;
using cli::kExitDatabase;

// The browser that renders figures for --figures: $SSSP_CHROMIUM, else the
// Debian package's.
std::string ChromiumPath() {
  const char* env = std::getenv("SSSP_CHROMIUM");
  return env && *env ? env : "/usr/bin/chromium";
}

// RFC 4648 base64 (the PNG data URLs); false on a character outside it.
bool DecodeBase64(const std::string& text, std::string* out) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  unsigned bits = 0;
  int count = 0;
  for (char c : text) {
    if (c == '=') break;
    const int v = value(c);
    if (v < 0) return false;
    bits = (bits << 6) | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out->push_back(static_cast<char>((bits >> count) & 0xFFu));
    }
  }
  return true;
}

// Runs `argv` in a process group of its own, its standard error discarded,
// and returns its standard output. A stop signal kills the whole group (the
// browser's helpers included, cli::SetChildProcessGroup); so does every way
// out of here. False with `error` when it cannot be started.
bool CaptureOutput(const std::vector<std::string>& argv, std::string* output, std::string* error) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) {
    *error = std::string("cannot make a pipe: ") + std::strerror(errno);
    return false;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setpgroup(&attributes, 0);  // its own group, led by the child
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t child = 0;
  const int spawned = posix_spawn(&child, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(pipe_fds[1]);
  if (spawned != 0) {
    ::close(pipe_fds[0]);
    *error = argv[0] + ": cannot start: " + std::strerror(spawned);
    return false;
  }
  cli::SetChildProcessGroup(child);
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (n > 0) {
      output->append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(pipe_fds[0]);
  // The browser is done (or was stopped); whatever of its group is left goes.
  ::kill(-child, SIGKILL);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  cli::SetChildProcessGroup(0);
  return true;
}

// Renders the written report in headless Chromium in its export mode and
// writes each figure as DIR/<id>.svg and DIR/<id>.png.
int WriteFigures(const std::filesystem::path& html, const std::filesystem::path& dir,
                 const std::filesystem::path& db) {
  const std::string chromium = ChromiumPath();
  if (!std::filesystem::exists(chromium)) {
    std::cerr << "error: --figures renders with Chromium, and " << chromium
              << " does not exist (scripts/setup installs it; SSSP_CHROMIUM names another)\n";
    return kExitBadInput;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::cerr << dir.string() << ": error: cannot make the folder: " << ec.message() << '\n';
    return kExitBadInput;
  }
  // The report is stopped while the browser runs, not killed: the browser's
  // group and its profile are removed on the way out.
  cli::EnableGracefulStop();
  const cli::ScratchDirectory profile("sssp-report");
  if (profile.path().empty()) {
    std::cerr << "error: cannot make a scratch folder for the browser's profile: "
              << std::strerror(errno) << '\n';
    return kExitBadInput;
  }
  std::string dom, error;
  const bool ran = CaptureOutput(
      {chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
       "--disable-component-update", "--disable-sync", "--no-first-run",
       "--virtual-time-budget=120000", "--user-data-dir=" + profile.path().string(), "--dump-dom",
       "file://" + std::filesystem::absolute(html).string() + "#export"},
      &dom, &error);
  if (cli::StopRequested()) {
    std::cerr << "interrupted: the figures were not written\n";
    return cli::kExitInterrupted;
  }
  if (!ran) {
    std::cerr << "error: --figures: " << error << '\n';
    return kExitBadInput;
  }
  const auto figures = ParseExportedFigures(dom, &error);
  if (!figures) {
    std::cerr << html.string() << ": error: " << error << '\n';
    return kExitBadInput;
  }
  for (const ExportedFigure& f : *figures) {
    std::string png;
    if (!DecodeBase64(f.png_base64, &png)) {
      std::cerr << "error: figure " << f.id << ": the PNG is not base64\n";
      return kExitBadInput;
    }
    if (!cli::WriteWholeFile((dir / (f.id + ".svg")).string(), f.svg, {db}, &error) ||
        !cli::WriteWholeFile((dir / (f.id + ".png")).string(), png, {db}, &error)) {
      std::cerr << error << '\n';
      return kExitBadInput;
    }
  }
  std::cout << "figures: " << figures->size() << " as SVG and PNG in " << dir.string() << '\n';
  return 0;
}

}  // namespace

ReportCommand::ReportCommand(CLI::App& app) {
  report_ = app.add_subcommand(
      "report",
      "A self-contained HTML report of stored studies: outcomes, failure maps, convergence, "
      "carpet plots, tornado charts, sensitivities and a re-flown case");
  report_->add_option("--db", db_, "SQLite results database")
      ->required()
      ->check(cli::NonEmptyPath());
  report_->add_option("--study", studies_, "The studies to report (repeatable; default: all)");
  report_->add_option("-o,--output", output_, "The HTML file to write")->required();
  report_->add_option("--figures", figures_,
                      "Also write every figure as SVG and PNG into this folder (renders with "
                      "headless Chromium)");
  report_->add_option("--metric", metrics_,
                      "Metrics to plot (repeatable; default: glow_lb, booster_gross_lb, "
                      "orbiter_gross_lb, staging_velocity_fps, staging_altitude_ft)");
  report_
      ->add_option("--case", case_index_,
                   "The case (case_index) whose time histories are re-flown (default: the "
                   "base or the first converged case)")
      ->check(cli::IntegerRange(0, std::numeric_limits<int>::max()));
  report_
      ->add_option("--max-points", max_points_,
                   "Most points in a scatter, line or failure plot; larger studies are "
                   "thinned to every k-th case (default 2000)")
      ->check(CLI::Range(10, 1000000));
  report_->add_option("--carpet", carpets_,
                      "A carpet plot of a grid over two variables X,Y, for each --metric "
                      "(repeatable; default: the first two variables)");
  report_->add_option("--constraint", constraints_,
                      "A requirement METRIC<=VALUE or METRIC>=VALUE (repeatable): every figure "
                      "shades the designs that meet them all, and the page counts them");
  report_->add_option("--pareto", pareto_,
                      "The Pareto front of two metrics A,B (each minimized, or A:max) over the "
                      "feasible designs, the non-dominated ones listed");
  report_->add_option("--title", title_, "Page title (default: the database file name)");
  report_->footer(cli::HelpFooter(
      "sssp report --db results.sqlite --study tw_isp_grid -o report.html --figures figures\n"
      "  sssp report --db r.sqlite -o r.html --carpet payload_lb,liftoff_tw --metric glow_lb "
      "--constraint 'max_q_psf<=650' --pareto glow_lb,orbiter_landing_lb",
      {kExitBadInput, kExitDatabase}));
}

int ReportCommand::Run() const {
  // A missing database is a database problem, as in every other command.
  if (!std::filesystem::exists(db_)) {
    std::cerr << db_ << ": error: no such database\n";
    return kExitDatabase;
  }
  std::string error;
  ReportOptions options;
  options.studies = studies_;
  options.metrics = metrics_;
  if (case_index_ >= 0) options.case_index = case_index_;
  options.max_points = max_points_;
  for (const std::string& text : carpets_) {
    const size_t comma = text.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == text.size() ||
        text.find(',', comma + 1) != std::string::npos) {
      std::cerr << "error: --carpet takes two variables X,Y (e.g. payload_lb,liftoff_tw), not '"
                << text << "'\n";
      return kExitBadInput;
    }
    options.carpets.push_back({text.substr(0, comma), text.substr(comma + 1)});
  }
  for (const std::string& text : constraints_) {
    std::optional<MetricConstraint> constraint = ParseConstraint(text, &error);
    if (!constraint) {
      std::cerr << "error: --constraint '" << text << "': " << error << '\n';
      return kExitBadInput;
    }
    options.constraints.push_back(std::move(*constraint));
  }
  if (!pareto_.empty()) {
    options.pareto = ParseParetoAxes(pareto_, &error);
    if (!options.pareto) {
      std::cerr << "error: " << error << '\n';
      return kExitBadInput;
    }
  }
  cli::OutputFile out(output_);
  if (!out.Open({db_}, &error)) {
    std::cerr << error << '\n';
    return kExitBadInput;
  }
  const std::unique_ptr<ResultsStore> store = ResultsStore::OpenReadOnly(db_);
  cli::PrintOpenNotes(*store);
  const std::string title =
      title_.empty() ? "SSSP report: " + std::filesystem::path(db_).filename().string() : title_;
  const std::optional<Report> report = BuildReport(*store, title, options, &error);
  if (!report) {
    std::cerr << db_ << ": error: " << error << '\n';
    return kExitBadInput;
  }
  out.stream() << report->html;
  if (!out.Commit(&error)) {
    std::cerr << error << '\n';
    return kExitBadInput;
  }
  std::cout << "report: " << output_ << " (" << report->figures.size() << " figures, "
            << (report->html.size() + 512 * 1024) / (1024 * 1024) << " MB)\n";
  if (!figures_.empty()) return WriteFigures(output_, figures_, db_);
  return 0;
}

}  // namespace sssp::sweep
