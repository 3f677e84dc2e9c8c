#pragma once
// Progress lines for the commands that can take a while (bench, a long plan --time, scene --from a
// big map): what is being done, the time elapsed and, where it can be known, the time remaining, on
// stderr, at most once a second, from a background thread. --progress auto (the default) shows them
// only when stderr is a terminal (one line rewritten in place, cleared at the end); always shows
// them anyway (one line each time, for logs); never turns them off. Nothing is printed before the
// first second has passed, so a quick command stays silent.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "command.h"

namespace ompl_kino_ro::cli {

/// `--progress auto|always|never`.
Option progressOption();

/// Whether --progress asks for progress lines (auto: stderr is a terminal); UsageError for another value.
bool progressWanted(const Args& a);

class ProgressReporter {
 public:
  static constexpr double kDefaultPeriodS = 1.0;

  /// `command` starts each line ("plan", "bench frontend"); disabled: does nothing at all.
  ProgressReporter(bool enabled, std::string command, double period_s = kDefaultPeriodS);
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  /// Now doing `what`; budget_s > 0: it ends after that many seconds (the remaining time is the
  /// budget left). Clears the counts and the detail.
  void phase(const std::string& what, double budget_s = 0.0);
  /// `done` of `total` items finished (e.g. experiments); the remaining time is estimated from the
  /// rate so far.
  void count(long done, long total, const std::string& unit);
  /// A short text appended to each line ("best cost/rho 7.2"), set from any thread.
  void detail(const std::string& text);
  /// Call before the command writes a line of its own: on a terminal the progress line goes (the
  /// next one comes at the next tick).
  void clear();
  /// Stops the lines for good (the destructor does it too); call it before the command's summary.
  void finish();

  /// The line for the state now (for tests of the wording): "<command>: <what>[, i/n <unit>], <e>
  /// elapsed[, <r> remaining][; <detail>]".
  std::string line() const;

 private:
  void loop();
  void clearLocked();

  bool enabled_;
  bool terminal_;
  std::string command_;
  std::chrono::duration<double> period_;
  std::chrono::steady_clock::time_point start_, phase_start_;
  std::string what_, unit_, detail_;
  double budget_s_ = 0.0;
  long done_ = 0, total_ = 0;
  bool stop_ = false, showing_ = false;  // showing_: an in-place line is on the terminal
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::thread thread_;
};

/// "12 s", "3 min 05 s", "1 h 02 min".
std::string durationText(double seconds);

}  // namespace ompl_kino_ro::cli
