// The kinodynamic A*'s containers. StateCellTable grows incrementally (cells live in the old or
// the new table while it grows): every cell inserted stays findable with its values, across
// several growths, checked against a std::map. FocalOpenSet stops discarding dead entries when
// its stop predicate answers true and then resumes where it stopped, returning the same entries
// in the same order as a run that never stops.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

#include "planners/focal_open_set.h"
#include "planners/state_cell_table.h"

using namespace ompl_kino_ro::planners;

namespace {
StateCell cellOfKey(int k) {
  StateCell c;
  for (int i = 0; i < 7; ++i) c.index[i] = (k * (i + 3)) % 1009 - 500 + i * k;
  return c;
}
}  // namespace

TEST(StateCellTable, KeepsEveryCellAcrossIncrementalGrowths) {
  StateCellTable table(0.25, 0.5);
  std::map<int, double> expected;
  std::mt19937 rng(3);
  // 300k cells: the initial 65,536 slots double three times.
  for (int k = 0; k < 300000; ++k) {
    CellEntry& e = table.findOrInsert(cellOfKey(k));
    ASSERT_TRUE(e.used);
    ASSERT_EQ(e.best_g, std::numeric_limits<double>::infinity()) << "new cell " << k;
    ASSERT_EQ(e.node, StateCellTable::kNoNode);
    e.best_g = static_cast<double>(k);
    expected[k] = e.best_g;
    if (k % 7 == 0) {  // revisit an earlier cell: found (in either table) with its value, then updated
      const int j = static_cast<int>(rng() % static_cast<unsigned>(k + 1));
      CellEntry& again = table.findOrInsert(cellOfKey(j));
      ASSERT_EQ(again.best_g, expected[j]) << "cell " << j << " after " << k;
      again.best_g = expected[j] = expected[j] + 0.5;
      again.closed = true;
    }
  }
  EXPECT_EQ(table.size(), expected.size());
  for (const auto& [k, g] : expected) {
    const CellEntry* e = table.find(cellOfKey(k));
    ASSERT_NE(e, nullptr) << k;
    EXPECT_EQ(e->best_g, g) << k;
  }
  EXPECT_EQ(table.find(cellOfKey(-1)), nullptr);
  table.clear();
  EXPECT_EQ(table.size(), 0u);
  EXPECT_EQ(table.find(cellOfKey(5)), nullptr);
}

TEST(FocalOpenSet, StoppingWhileDiscardingResumesWithTheSameOrder) {
  // Entries with f = index; only every 1000th is live, so the set discards runs of 999 dead
  // entries between live ones (several polls of the stop predicate each).
  const auto fill = [](FocalOpenSet& open) {
    for (int i = 0; i < 20000; ++i) {
      FocalEntry e;
      e.f = e.guide = static_cast<double>(i);
      e.parent = static_cast<std::uint32_t>(i);
      open.push(e);
    }
  };
  const auto dead = [](const FocalEntry& e) { return e.parent % 1000 != 0; };
  FocalOpenSet reference(1.0), stopping(1.0);
  fill(reference);
  fill(stopping);
  std::vector<std::uint32_t> a, b;
  const auto never = [] { return false; };
  FocalEntry e;
  while (reference.pop(dead, never, e) == FocalOpenSet::Status::kReady) a.push_back(e.parent);
  int polls = 0, stops = 0;
  const auto often = [&polls] { return ++polls % 3 == 0; };  // stop at every third poll
  for (;;) {
    const FocalOpenSet::Status st = stopping.pop(dead, often, e);
    if (st == FocalOpenSet::Status::kEmpty) break;
    if (st == FocalOpenSet::Status::kStopped) {
      ++stops;
      continue;
    }
    b.push_back(e.parent);
  }
  EXPECT_EQ(a.size(), 20u);
  EXPECT_EQ(a, b);
  EXPECT_GT(stops, 0);
}
