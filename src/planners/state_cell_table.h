#pragma once
// The closed set of the kinodynamic A*: a hash table from (position, velocity) cells to the
// cheapest node seen in the cell and whether the cell has been expanded. Cells are centred on
// multiples of the cell size (so a state at rest is in the middle of its cell) and come in
// refinement levels: level l has edges position_cell / 2^l and velocity_cell / 2^floor(l/2) (the
// planner picks the level from the state's clearance). Velocity refined at the same rate as
// position multiplied the states near every obstacle face (corridor: 2 of 6 seeds solved in 4 s
// against 6 of 6; forest 2 of 6 against 5 of 6), velocity not refined at all lost the
// lateral-speed precision threading a gap needs. Open addressing with linear probing over a
// power-of-two array (no allocation per insert), keys compared exactly, so two cells never share
// an entry. At half load the table doubles incrementally: the new table takes every new cell and
// each insert moves a few slots of the old one, so no single insert rehashes millions of cells
// (a one-shot rehash took 55 ms, longer than the planner may take to notice its deadline).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>

namespace ompl_kino_ro::planners {

struct StateCell {
  std::int32_t index[7] = {0, 0, 0, 0, 0, 0, 0};  ///< position cell (3), velocity cell (3), level
  bool operator==(const StateCell& o) const {
    for (int k = 0; k < 7; ++k)
      if (index[k] != o.index[k]) return false;
    return true;
  }
};

/// A slot of the table. All bytes zero is a free slot (the table's memory comes zeroed from
/// calloc); the other fields get their initial values when the slot is taken.
struct CellEntry {
  StateCell cell;
  double best_g;       ///< cheapest g of a node created in the cell (+inf when taken)
  std::uint32_t node;  ///< (kNoNode when taken)
  bool used;
  bool closed;  ///< a node of the cell has been expanded
  bool moved;   ///< (old table during a growth) the entry lives in the new table now
};

class StateCellTable {
 public:
  static constexpr std::uint32_t kNoNode = std::numeric_limits<std::uint32_t>::max();

  StateCellTable(double position_cell_m, double velocity_cell_mps)
      : inv_p_(1.0 / position_cell_m), inv_v_(1.0 / velocity_cell_mps), entries_(kInitialCapacity) {}

  StateCell cellOf(const Eigen::Vector3d& p, const Eigen::Vector3d& v, int level = 0) const {
    StateCell c;
    const double scale = static_cast<double>(1 << level);
    const double ip = inv_p_ * scale, iv = inv_v_ * static_cast<double>(1 << (level / 2));
    for (int k = 0; k < 3; ++k) {
      c.index[k] = static_cast<std::int32_t>(std::lround(p[k] * ip));
      c.index[3 + k] = static_cast<std::int32_t>(std::lround(v[k] * iv));
    }
    c.index[6] = level;
    return c;
  }

  /// The entry of `cell`, created (best_g = +inf, node = kNoNode, not closed) if it is new. The
  /// reference stays valid until the next call.
  CellEntry& findOrInsert(const StateCell& cell) {
    migrateSome();
    if (old_.empty() && 2 * (size_ + 1) > entries_.size()) startGrowth();
    CellEntry& e = probe(entries_, cell);
    if (e.used) return e;
    if (CellEntry* o = findOld(cell)) {  // not moved yet: move it now
      e = *o;
      o->moved = true;
      return e;
    }
    e = CellEntry{cell, std::numeric_limits<double>::infinity(), kNoNode, true, false, false};
    ++size_;
    return e;
  }

  /// The entry of `cell`, or nullptr.
  CellEntry* find(const StateCell& cell) {
    CellEntry& e = probe(entries_, cell);
    if (e.used) return &e;
    return findOld(cell);
  }

  /// Forgets every cell (memory released down to the initial table).
  void clear() {
    entries_ = Table(kInitialCapacity);
    old_ = Table();
    next_old_ = 0;
    size_ = 0;
  }

  std::size_t size() const { return size_; }
  std::size_t bytes() const { return (entries_.size() + old_.size()) * sizeof(CellEntry); }

 private:
  static constexpr std::size_t kInitialCapacity = 1u << 16;
  // Old-table slots moved per insert during a growth: the old table (N slots, N / 2 cells) is
  // empty after N / 4 inserts, long before the new one (2N slots) reaches half load at N cells.
  static constexpr std::size_t kSlotsMovedPerInsert = 4;

  // Slots in zeroed memory from calloc: the system maps large blocks lazily, so a table of
  // hundreds of MB costs nothing until its pages are touched (a vector's value-initialisation
  // would write all of it at once).
  class Table {
   public:
    Table() = default;
    explicit Table(std::size_t n) : data_(static_cast<CellEntry*>(std::calloc(n, sizeof(CellEntry)))), size_(n) {
      if (!data_) throw std::bad_alloc();
    }
    CellEntry& operator[](std::size_t i) { return data_.get()[i]; }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }

   private:
    struct Free {
      void operator()(CellEntry* p) const { std::free(p); }
    };
    std::unique_ptr<CellEntry, Free> data_;
    std::size_t size_ = 0;
  };

  static std::uint64_t hash(const StateCell& c) {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (int k = 0; k < 7; ++k) {
      h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.index[k])) + 0x9e3779b97f4a7c15ULL + (h << 6) +
           (h >> 2);
      h *= 0xff51afd7ed558ccdULL;
    }
    return h ^ (h >> 33);
  }

  // The slot of `cell` in `table`: its entry, or the free slot where it would go. Moved entries
  // of the old table stay "used", so the probe chains through them are kept.
  static CellEntry& probe(Table& table, const StateCell& cell) {
    const std::size_t mask = table.size() - 1;
    std::size_t i = hash(cell) & mask;
    while (table[i].used && !(table[i].cell == cell)) i = (i + 1) & mask;
    return table[i];
  }

  CellEntry* findOld(const StateCell& cell) {
    if (old_.empty()) return nullptr;
    CellEntry& o = probe(old_, cell);
    return o.used && !o.moved ? &o : nullptr;
  }

  void startGrowth() {
    Table bigger(entries_.size() * 2);
    old_ = std::move(entries_);
    entries_ = std::move(bigger);
    next_old_ = 0;
  }

  void migrateSome() {
    if (old_.empty()) return;
    const std::size_t end = std::min(old_.size(), next_old_ + kSlotsMovedPerInsert);
    for (; next_old_ < end; ++next_old_) {
      CellEntry& o = old_[next_old_];
      if (!o.used || o.moved) continue;
      probe(entries_, o.cell) = o;
      o.moved = true;
    }
    if (next_old_ == old_.size()) old_ = Table();
  }

  double inv_p_, inv_v_;
  Table entries_;
  Table old_;  // during a growth: the previous table, moved from slot next_old_ on
  std::size_t next_old_ = 0;
  std::size_t size_ = 0;
};

}  // namespace ompl_kino_ro::planners
