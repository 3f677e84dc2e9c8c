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
// has been popped or found dead; entries are never erased (memory: ~44 bytes each).

#include <cstdint>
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
    std::vector<FocalEntry>().swap(entries_);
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

  /// The next entry to expand (marked done), or false when no live entry is left. `dead(e)`
  /// tells whether a queued entry has become useless (its cell expanded or a cheaper one queued).
  template <class Dead>
  bool pop(const Dead& dead, FocalEntry& out) {
    for (;;) {
      if (!refresh(dead)) return false;
      const std::uint32_t i = focal_.top();
      focal_.pop();
      FocalEntry& e = entries_[i];
      if (e.done) continue;
      e.done = true;
      if (dead(e)) continue;
      out = e;
      return true;
    }
  }

  /// f_min over the live entries (+inf if none).
  template <class Dead>
  double fMin(const Dead& dead) {
    return refresh(dead) ? entries_[by_f_.top()].f : std::numeric_limits<double>::infinity();
  }

  std::size_t size() const { return entries_.size(); }
  std::size_t bytes() const { return entries_.capacity() * (sizeof(FocalEntry) + 3 * sizeof(std::uint32_t)); }

 private:
  struct ByF {
    const std::vector<FocalEntry>* e;
    bool operator()(std::uint32_t a, std::uint32_t b) const {
      const FocalEntry &x = (*e)[a], &y = (*e)[b];
      if (x.f != y.f) return x.f > y.f;
      return a > b;
    }
  };
  struct ByGuide {
    const std::vector<FocalEntry>* e;
    bool operator()(std::uint32_t a, std::uint32_t b) const {
      const FocalEntry &x = (*e)[a], &y = (*e)[b];
      if (x.guide != y.guide) return x.guide > y.guide;
      if (x.g != y.g) return x.g < y.g;  // deeper first
      return a > b;                      // then older first
    }
  };
  using FHeap = std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, ByF>;
  using GuideHeap = std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, ByGuide>;

  // Drops dead entries from the top of the f-heap, raises the bound to w f_min and moves the
  // pending entries under it into FOCAL. False if no live entry is left.
  template <class Dead>
  bool refresh(const Dead& dead) {
    while (!by_f_.empty()) {
      FocalEntry& e = entries_[by_f_.top()];
      if (!e.done && !dead(e)) break;
      e.done = true;
      by_f_.pop();
    }
    if (by_f_.empty()) return false;
    bound_ = w_ * entries_[by_f_.top()].f;
    while (!pending_.empty() && entries_[pending_.top()].f <= bound_) {
      focal_.push(pending_.top());
      pending_.pop();
    }
    // The live f_min entry is in FOCAL now (w >= 1); a guard against rounding in w * f.
    if (focal_.empty()) focal_.push(by_f_.top());
    return true;
  }

  double w_;
  double bound_ = -std::numeric_limits<double>::infinity();
  std::vector<FocalEntry> entries_;
  FHeap by_f_{ByF{&entries_}};
  FHeap pending_{ByF{&entries_}};
  GuideHeap focal_{ByGuide{&entries_}};
};

}  // namespace ompl_kino_ro::planners
