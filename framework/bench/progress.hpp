// Progress of a bench on stderr: on a terminal a bar redrawn in place, with the runs done, the
// rate and an ETA; otherwise (a log, CI) a plain line every 10% of the runs or every 30 s, so a
// log stays short and still shows that the bench is moving.
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace foresight {

class BenchProgress {
 public:
  /// `total` runs to do in this invocation; `interactive`: redraw a bar (a terminal).
  BenchProgress(std::ostream& out, std::uint64_t total, bool interactive);

  /// One more run finished; `not_completed` says whether it crashed, overran or failed.
  void run_finished(bool not_completed);
  /// The last line: the totals and the time taken.
  void finish(bool interrupted);

  /// "1:05" or "1:02:03" for a duration in seconds.
  static std::string clock_text(double seconds);

 private:
  void draw();
  double elapsed() const;

  std::ostream& out_;
  std::uint64_t total_;
  bool interactive_;
  std::uint64_t done_ = 0;
  std::uint64_t not_completed_ = 0;
  std::chrono::steady_clock::time_point started_;
  std::uint64_t last_reported_decile_ = 0;
  double last_report_time_ = 0.0;
};

}  // namespace foresight
