#include "progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace ompl_kino_ro::cli {
namespace {

constexpr double kSecondsPerMinute = 60.0, kSecondsPerHour = 3600.0;

double secondsBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

Option progressOption() {
  return {"progress", "auto|always|never",
          "progress lines on stderr, once a second, for a step that takes longer: auto shows them when stderr is a "
          "terminal (default)"};
}

bool progressWanted(const Args& a) {
  const std::string mode = a.get("progress", "auto");
  if (mode == "always") return true;
  if (mode == "never") return false;
  if (mode != "auto") throw UsageError("--progress must be auto, always or never (got '" + mode + "')");
  return isatty(STDERR_FILENO) != 0;
}

std::string durationText(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[48];
  if (s < kSecondsPerMinute)
    std::snprintf(buf, sizeof buf, "%ld s", s);
  else if (s < kSecondsPerHour)
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, (s / 60) % 60);
  return buf;
}

ProgressReporter::ProgressReporter(bool enabled, std::string command, double period_s)
    : enabled_(enabled),
      terminal_(isatty(STDERR_FILENO) != 0),
      command_(std::move(command)),
      period_(period_s),
      start_(std::chrono::steady_clock::now()),
      phase_start_(start_) {
  if (enabled_) thread_ = std::thread([this] { loop(); });
}

ProgressReporter::~ProgressReporter() { finish(); }

void ProgressReporter::finish() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  clearLocked();
}

void ProgressReporter::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  clearLocked();
}

void ProgressReporter::clearLocked() {
  if (!showing_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  showing_ = false;
}

void ProgressReporter::phase(const std::string& what, double budget_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  what_ = what;
  budget_s_ = budget_s;
  phase_start_ = std::chrono::steady_clock::now();
  done_ = total_ = 0;
  unit_.clear();
  detail_.clear();
}

void ProgressReporter::count(long done, long total, const std::string& unit) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = done;
  total_ = total;
  unit_ = unit;
}

void ProgressReporter::detail(const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  detail_ = text;
}

std::string ProgressReporter::line() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = secondsBetween(start_, now), in_phase = secondsBetween(phase_start_, now);
  std::string text = command_ + ": " + what_;
  if (total_ > 0) text += ", " + std::to_string(done_) + "/" + std::to_string(total_) + " " + unit_;
  text += ", " + durationText(elapsed) + " elapsed";
  if (budget_s_ > 0.0) {
    text += ", " + durationText(budget_s_ - in_phase) + " remaining";
  } else if (total_ > 0 && done_ > 0) {
    text += ", ~" + durationText(in_phase / static_cast<double>(done_) * static_cast<double>(total_ - done_)) +
            " remaining";
  }
  if (!detail_.empty()) text += "; " + detail_;
  return text;
}

void ProgressReporter::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, period_, [this] { return stop_; })) {
    lock.unlock();
    const std::string text = line();
    lock.lock();
    if (stop_) break;
    if (terminal_) {
      std::fprintf(stderr, "\r\033[K%s", text.c_str());  // one line, rewritten in place
      showing_ = true;
    } else {
      std::fprintf(stderr, "%s\n", text.c_str());
    }
    std::fflush(stderr);
  }
}

}  // namespace ompl_kino_ro::cli
