#include "sweep/cli/report_command.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "sweep/analysis/results_reader.h"
#include "sweep/cli/exit_codes.h"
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

std::string Quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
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

// Renders the written report in headless Chromium in its export mode and
// writes each figure as DIR/<id>.svg and DIR/<id>.png.
int WriteFigures(const std::filesystem::path& html, const std::filesystem::path& dir) {
  const std::string chromium = ChromiumPath();
  if (!std::filesystem::exists(chromium)) {
    std::cerr << "error: --figures renders with Chromium, and " << chromium
              << " does not exist (scripts/setup installs it; SSSP_CHROMIUM names another)\n";
    return kExitBadInput;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::filesystem::path profile =
      std::filesystem::temp_directory_path() / ("sssp-report-" + std::to_string(getpid()));
  const std::string command =
      Quote(chromium) +
      " --headless --no-sandbox --disable-gpu --disable-background-networking"
      " --disable-component-update --disable-sync --no-first-run --virtual-time-budget=120000"
      " --user-data-dir=" + Quote(profile.string()) + " --dump-dom " +
      Quote("file://" + std::filesystem::absolute(html).string() + "#export") + " 2>/dev/null";
  std::string dom;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[65536];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) dom.append(buffer, n);
    pclose(pipe);
  }
  std::filesystem::remove_all(profile, ec);
  std::string error;
  const auto figures = ParseExportedFigures(dom, &error);
  if (!figures) {
    std::cerr << html.string() << ": error: " << error << '\n';
    return kExitDatabase;
  }
  for (const ExportedFigure& f : *figures) {
    std::string png;
    std::ofstream svg_out(dir / (f.id + ".svg"), std::ios::binary);
    svg_out << f.svg;
    std::ofstream png_out(dir / (f.id + ".png"), std::ios::binary);
    if (!DecodeBase64(f.png_base64, &png)) {
      std::cerr << "error: figure " << f.id << ": the PNG is not base64\n";
      return kExitDatabase;
    }
    png_out << png;
    if (!svg_out || !png_out) {
      std::cerr << dir.string() << ": error: cannot write figure " << f.id << '\n';
      return kExitDatabase;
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
  report_->add_option("--db", db_, "SQLite results database")->required();
  report_->add_option("--study", studies_, "The studies to report (repeatable; default: all)");
  report_->add_option("-o,--output", output_, "The HTML file to write")->required();
  report_->add_option("--figures", figures_,
                      "Also write every figure as SVG and PNG into this folder (renders with "
                      "headless Chromium)");
  report_->add_option("--metric", metrics_,
                      "Metrics to plot (repeatable; default: glow_lb, booster_gross_lb, "
                      "orbiter_gross_lb, staging_velocity_fps, staging_altitude_ft)");
  report_->add_option("--case", case_index_,
                      "The case (case_index) whose time histories are re-flown (default: the "
                      "base or the first converged case)")
      ->check(CLI::NonNegativeNumber);
  report_->add_option("--max-points", max_points_,
                      "Most points in a scatter, line or failure plot; larger studies are "
                      "thinned to every k-th case (default 2000)")
      ->check(CLI::Range(10, 1000000));
  report_->add_option("--title", title_, "Page title (default: the database file name)");
  report_->footer(cli::HelpFooter(
      "sssp report --db results.sqlite --study tw_isp_grid -o report.html --figures figures",
      {kExitBadInput, kExitDatabase}));
}

int ReportCommand::Run() const {
  if (!std::filesystem::exists(db_)) {
    std::cerr << db_ << ": error: no such database\n";
    return kExitBadInput;
  }
  const std::unique_ptr<ResultsStore> store = ResultsStore::OpenReadOnly(db_);
  if (!store->connection().read_only_note().empty())
    std::cerr << store->connection().read_only_note() << '\n';
  ReportOptions options;
  options.studies = studies_;
  options.metrics = metrics_;
  if (case_index_ >= 0) options.case_index = case_index_;
  options.max_points = max_points_;
  std::string error;
  const std::string title =
      title_.empty() ? "SSSP report: " + std::filesystem::path(db_).filename().string() : title_;
  const std::optional<Report> report = BuildReport(*store, title, options, &error);
  if (!report) {
    std::cerr << db_ << ": error: " << error << '\n';
    return kExitBadInput;
  }
  std::ofstream out(output_, std::ios::binary);
  out << report->html;
  out.close();
  if (!out) {
    std::cerr << output_ << ": error: cannot write the report\n";
    return kExitDatabase;
  }
  std::cout << "report: " << output_ << " (" << report->figures.size() << " figures, "
            << (report->html.size() + 512 * 1024) / (1024 * 1024) << " MB)\n";
  if (!figures_.empty()) return WriteFigures(output_, figures_);
  return 0;
}

}  // namespace sssp::sweep
