#pragma once
// The open set of the kinodynamic A*, as a focal search (Pearl & Kim's A*_ε): every entry has
// an admissible f = g + h and a guidance key; the next entry expanded is the one with the
// smallest guidance key among the FOCAL entries, those with f <= w · f_min. Any solution found
// before f_min exceeds incumbent / w therefore costs at most w times the optimum, whatever the
// guidance is (with w = 1 this is A* on f, the guidance only breaking ties).
//
// Entries live in one array; three binary heaps of indices order them: all entries by f (for
// f_min, the dead ones removed lazily from its top), the entries not yet in FOCAL by f (moved in
// when f_min, hence the bound, rises), and FOCAL by the guidance key. An entry is "done" once it
// has been popped or found dead; entries are never erased (memory: ~44 bytes each). The entries
// are a deque, so growing never copies them (doubling a vector of millions took tens of ms).

#include <cstdint>
#include <deque>
#include <limits>
#include <queue>
#include <vector>

namespace ompl_kino_ro::planners {

struct FocalEntry {
  double f = 0.0;      ///< g + h, h admissible
  double guide = 0.0;  ///< the ordering key within FOCAL
  double g = 0.0;
  std::uint32_t parent = 0;
  std::uint16_t primitive = 0;
  std::uint8_t repeat = 1;  ///< the primitive applied this many times in a row
  std::uint8_t level = 0;
  bool done = false;
};

class FocalOpenSet {
 public:
  explicit FocalOpenSet(double w) : w_(w) {}

  /// Empties the set (memory released) for a new search with bound w.
  void reset(double w) {
    w_ = w;
    bound_ = -std::numeric_limits<double>::infinity();
    std::deque<FocalEntry>().swap(entries_);
    by_f_ = FHeap(ByF{&entries_});
    pending_ = FHeap(ByF{&entries_});
    focal_ = GuideHeap(ByGuide{&entries_});
  }
  double weight() const { return w_; }

  void push(const FocalEntry& e) {
    const auto i = static_cast<std::uint32_t>(entries_.size());
    entries_.push_back(e);
    by_f_.push(i);
    if (e.f <= bound_)
      focal_.push(i);
    else
      pending_.push(i);
  }

  /// What pop() and fMin() found: a live entry, none left, or `stop()` answered true first.
  enum class Status { kReady, kEmpty, kStopped };

  /// The next entry to expand (marked done). `dead(e)` tells whether a queued entry has become
  /// useless (its cell expanded or a cheaper one queued). Discarding dead entries can take long
  /// (tens of thousands after a phase change), so `stop()` is polled every kStopPollPeriod of
  /// them; after kStopped the set is consistent and the next call goes on where this one stopped.
  template <class Dead, class Stop>
  Status pop(const Dead& dead, const Stop& stop, FocalEntry& out) {
    for (unsigned long discarded = 0;; ++discarded) {
      if (discarded % kStopPollPeriod == kStopPollPeriod - 1 && stop()) return Status::kStopped;
      const Status st = refresh(dead, stop);
      if (st != Status::kReady) return st;
      const std::uint32_t i = focal_.top();
      focal_.pop();
      FocalEntry& e = entries_[i];
      if (e.done) continue;
      e.done = true;
      if (dead(e)) continue;
      out = e;
      return Status::kReady;
    }
  }

  /// f_min over the live entries into `f` (+inf if none), polling `stop()` like pop().
  template <class Dead, class Stop>
  Status fMin(const Dead& dead, const Stop& stop, double& f) {
    const Status st = refresh(dead, stop);
    f = st == Status::kReady ? entries_[by_f_.top()].f : std::numeric_limits<double>::infinity();
    return st;
  }

  std::size_t size() const { return entries_.size(); }
  std::size_t bytes() const { return entries_.size() * (sizeof(FocalEntry) + 3 * sizeof(std::uint32_t)); }

 private:
  struct ByF {
    const std::deque<FocalEntry>* e;
    bool operator()(std::uint32_t a, std::uint32_t b) const {
      const FocalEntry &x = (*e)[a], &y = (*e)[b];
      if (x.f != y.f) return x.f > y.f;
      return a > b;
    }
  };
  struct ByGuide {
    const std::deque<FocalEntry>* e;
    bool operator()(std::uint32_t a, std::uint32_t b) const {
      const FocalEntry &x = (*e)[a], &y = (*e)[b];
      if (x.guide != y.guide) return x.guide > y.guide;
      if (x.g != y.g) return x.g < y.g;  // deeper first
      return a > b;                      // then older first
    }
  };
  using FHeap = std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, ByF>;
  using GuideHeap = std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, ByGuide>;

  // Dead entries discarded between two polls of the caller's stop().
  static constexpr unsigned long kStopPollPeriod = 256;

  // Drops dead entries from the top of the f-heap, raises the bound to w f_min and moves the
  // pending entries under it into FOCAL. kEmpty if no live entry is left; kStopped if stop()
  // answered true first (every step leaves the heaps consistent, so a later call resumes).
  template <class Dead, class Stop>
  Status refresh(const Dead& dead, const Stop& stop) {
    for (unsigned long n = 1; !by_f_.empty(); ++n) {
      FocalEntry& e = entries_[by_f_.top()];
      if (!e.done && !dead(e)) break;
      e.done = true;
      by_f_.pop();
      if (n % kStopPollPeriod == 0 && stop()) return Status::kStopped;
    }
    if (by_f_.empty()) return Status::kEmpty;
    bound_ = w_ * entries_[by_f_.top()].f;
    for (unsigned long n = 1; !pending_.empty() && entries_[pending_.top()].f <= bound_; ++n) {
      focal_.push(pending_.top());
      pending_.pop();
      if (n % kStopPollPeriod == 0 && stop()) return Status::kStopped;
    }
    // The live f_min entry is in FOCAL now (w >= 1); a guard against rounding in w * f.
    if (focal_.empty()) focal_.push(by_f_.top());
    return Status::kReady;
  }

  double w_;
  double bound_ = -std::numeric_limits<double>::infinity();
  std::deque<FocalEntry> entries_;
  FHeap by_f_{ByF{&entries_}};
  FHeap pending_{ByF{&entries_}};
  GuideHeap focal_{ByGuide{&entries_}};
};

}  // namespace ompl_kino_ro::planners
