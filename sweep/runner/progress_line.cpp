#include "sweep/runner/progress_line.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <ostream>

namespace sssp::sweep {
namespace {

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

std::string FormatDuration(double seconds) {
  char text[32];
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60)
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%lds", s);
  return text;
}

ProgressLine::ProgressLine(const RunOptions& options, std::int64_t total,
                           std::function<std::int64_t()> total_now)
    : options_(options),
      total_(total),
      total_now_(std::move(total_now)),
      start_(Clock::now()),
      last_(start_) {}

void ProgressLine::Update(std::int64_t done, std::int64_t failed, bool final) {
  if (!options_.progress) return;
  const Clock::time_point now = Clock::now();
  const double since = Seconds(now - last_);
  if (!final) {
    if (options_.progress_is_terminal && since < 0.25) return;
    if (!options_.progress_is_terminal &&
        (options_.progress_seconds <= 0 || since < options_.progress_seconds))
      return;
  }
  last_ = now;
  if (total_now_) {
    try {
      total_ = total_now_();
    } catch (const std::exception&) {
      // The count could not be read just now: the last one stands; the run goes on.
    }
  }
  // Cases registered between the count of `total` and the start of total_now's
  // count are claimed, and counted in `done`, too.
  total_ = std::max(total_, done);
  const double elapsed = Seconds(now - start_);
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  char text[160];
  std::snprintf(text, sizeof text, "%lld/%lld cases, %lld failed, %.1f cases/s, elapsed %s",
                static_cast<long long>(done), static_cast<long long>(total_),
                static_cast<long long>(failed), rate, FormatDuration(elapsed).c_str());
  std::string line = text;
  if (!final && rate > 0) line += ", ETA " + FormatDuration((total_ - done) / rate);
  std::ostream& out = *options_.progress;
  if (options_.progress_is_terminal) {
    out << '\r' << line << "\x1b[K";
    if (final) out << '\n';
  } else if (!final || done > 0) {
    out << "progress: " << line << '\n';
  }
  out.flush();
}

}  // namespace sssp::sweep
