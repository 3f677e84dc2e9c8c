#pragma once
// The closed set of the kinodynamic A*: a hash table from (position, velocity) cells to the
// cheapest node seen in the cell and whether the cell has been expanded. Cells are centred on
// multiples of the cell size (so a state at rest is in the middle of its cell) and come in
// refinement levels: level l has edges position_cell / 2^l and velocity_cell / 2^floor(l/2) (the
// planner picks the level from the state's clearance). Velocity refined at the same rate as
// position multiplied the states near every obstacle face (corridor: 2 of 6 seeds solved in 4 s
// against 6 of 6; forest 2 of 6 against 5 of 6), velocity not refined at all lost the
// lateral-speed precision threading a gap needs. Open addressing with linear probing over a
// power-of-two array (no allocation per insert; the table doubles at half load), keys compared
// exactly, so two cells never share an entry.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace ompl_kino_ro::planners {

struct StateCell {
  std::int32_t index[7] = {0, 0, 0, 0, 0, 0, 0};  ///< position cell (3), velocity cell (3), level
  bool operator==(const StateCell& o) const {
    for (int k = 0; k < 7; ++k)
      if (index[k] != o.index[k]) return false;
    return true;
  }
};

struct CellEntry {
  StateCell cell;
  double best_g = std::numeric_limits<double>::infinity();  ///< cheapest g of a node created in the cell
  std::uint32_t node = std::numeric_limits<std::uint32_t>::max();
  bool used = false;
  bool closed = false;  ///< a node of the cell has been expanded
};

class StateCellTable {
 public:
  StateCellTable(double position_cell_m, double velocity_cell_mps)
      : inv_p_(1.0 / position_cell_m), inv_v_(1.0 / velocity_cell_mps) {
    entries_.resize(kInitialCapacity);
  }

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

  /// The entry of `cell`, created (unused fields at their defaults) if it is new. The reference
  /// stays valid until the next call.
  CellEntry& findOrInsert(const StateCell& cell) {
    if (2 * (size_ + 1) > entries_.size()) grow();
    CellEntry& e = probe(entries_, cell);
    if (!e.used) {
      e.used = true;
      e.cell = cell;
      ++size_;
    }
    return e;
  }

  /// The entry of `cell`, or nullptr.
  CellEntry* find(const StateCell& cell) {
    CellEntry& e = probe(entries_, cell);
    return e.used ? &e : nullptr;
  }

  /// Forgets every cell (memory released down to the initial table).
  void clear() {
    std::vector<CellEntry>(kInitialCapacity).swap(entries_);
    size_ = 0;
  }

  std::size_t size() const { return size_; }
  std::size_t bytes() const { return entries_.size() * sizeof(CellEntry); }

 private:
  static constexpr std::size_t kInitialCapacity = 1u << 16;

  static std::uint64_t hash(const StateCell& c) {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (int k = 0; k < 7; ++k) {
      h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.index[k])) + 0x9e3779b97f4a7c15ULL + (h << 6) +
           (h >> 2);
      h *= 0xff51afd7ed558ccdULL;
    }
    return h ^ (h >> 33);
  }

  static CellEntry& probe(std::vector<CellEntry>& table, const StateCell& cell) {
    const std::size_t mask = table.size() - 1;
    std::size_t i = hash(cell) & mask;
    while (table[i].used && !(table[i].cell == cell)) i = (i + 1) & mask;
    return table[i];
  }

  void grow() {
    std::vector<CellEntry> bigger(entries_.size() * 2);
    for (const CellEntry& e : entries_)
      if (e.used) probe(bigger, e.cell) = e;
    entries_.swap(bigger);
  }

  double inv_p_, inv_v_;
  std::vector<CellEntry> entries_;
  std::size_t size_ = 0;
};

}  // namespace ompl_kino_ro::planners
