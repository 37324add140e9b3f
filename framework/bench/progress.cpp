#include "bench/progress.hpp"

#include <fmt/format.h>

#include <cmath>

namespace foresight {
namespace {

constexpr int kBarWidth = 30;
constexpr double kPlainReportSeconds = 30.0;

}  // namespace

BenchProgress::BenchProgress(std::ostream& out, std::uint64_t total, bool interactive)
    : out_(out),
      total_(total),
      interactive_(interactive),
      started_(std::chrono::steady_clock::now()) {
  if (interactive_) draw();
}

double BenchProgress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

std::string BenchProgress::clock_text(double seconds) {
  const auto whole = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  if (whole >= 3600)
    return fmt::format("{}:{:02}:{:02}", whole / 3600, whole / 60 % 60, whole % 60);
  return fmt::format("{}:{:02}", whole / 60, whole % 60);
}

void BenchProgress::run_finished(bool not_completed) {
  ++done_;
  not_completed_ += not_completed ? 1 : 0;
  if (interactive_) {
    draw();
    return;
  }
  const std::uint64_t decile = total_ == 0 ? 10 : done_ * 10 / total_;
  if (decile > last_reported_decile_ || elapsed() - last_report_time_ >= kPlainReportSeconds) {
    last_reported_decile_ = decile;
    last_report_time_ = elapsed();
    const double eta =
        done_ == 0 ? 0.0
                   : elapsed() / static_cast<double>(done_) * static_cast<double>(total_ - done_);
    out_ << fmt::format("bench: {}/{} runs done ({}%), {} not completed, elapsed {}, ETA {}\n",
                        done_, total_, total_ == 0 ? 100 : done_ * 100 / total_, not_completed_,
                        clock_text(elapsed()), clock_text(eta))
         << std::flush;
  }
}

void BenchProgress::draw() {
  const double fraction =
      total_ == 0 ? 1.0 : static_cast<double>(done_) / static_cast<double>(total_);
  const int filled = static_cast<int>(fraction * kBarWidth);
  const double eta =
      done_ == 0 ? std::nan("")
                 : elapsed() / static_cast<double>(done_) * static_cast<double>(total_ - done_);
  out_ << fmt::format(
              "\r[{}{}] {}/{} {:3.0f}%  {}  ETA {}{}   ",
              std::string(static_cast<std::size_t>(filled), '#'),
              std::string(static_cast<std::size_t>(kBarWidth - filled), '.'), done_, total_,
              100.0 * fraction, clock_text(elapsed()), std::isnan(eta) ? "-" : clock_text(eta),
              not_completed_ == 0 ? "" : fmt::format("  ({} not completed)", not_completed_))
       << std::flush;
}

void BenchProgress::finish(bool interrupted) {
  if (interactive_) out_ << "\n";
  out_ << fmt::format("bench: {} {} of {} runs in {} ({} not completed)\n",
                      interrupted ? "interrupted after" : "finished", done_, total_,
                      clock_text(elapsed()), not_completed_)
       << std::flush;
}

}  // namespace foresight
