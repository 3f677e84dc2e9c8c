#pragma once
// Internal: the state of one KinoFMTstar batch: every state (starts, samples, goals) with its mark
// (unvisited, open, closed), its cached backward neighbourhood, its tree node once connected; the
// position index of the neighbourhood queries, the open set ordered by cost-to-come, and the tree
// of the connected states.

#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "ompl_kino_ro/planners/kino_fmt_star.h"
#include "planners/kino_tree.h"
#include "planners/position_index.h"

namespace ompl_kino_ro::planners {

struct KinoFMTstar::Batch {
  enum class Mark : std::uint8_t { kUnvisited, kOpenNew, kOpen, kClosed };
  struct Neighbour {
    std::uint32_t id;
    double cost;  ///< J* of the steer between the two states
  };
  struct Vertex {
    dynamics::KinoState x;
    bool start = false, goal = false;  ///< a goal is never a parent, a start never a target
    Mark mark = Mark::kUnvisited;
    TreeNode* node = nullptr;  ///< once connected
    bool backward_ready = false;
    std::vector<Neighbour> backward;  ///< states that reach this one with J* <= ρR (cached)
  };
  using OpenEntry = std::pair<double, std::uint32_t>;  // (cost-to-come, vertex)

  Batch(const collision::Bounds& bounds, double cell_size_m) : index(bounds, cell_size_m) {}

  std::vector<Vertex> vertices;
  PositionIndex index;
  KinoTree tree;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
  TreeNode* goal = nullptr;  ///< the goal's tree node once it is taken from the open set
  TreeNode* closest = nullptr;
  double closest_distance = std::numeric_limits<double>::infinity();
  unsigned long ro_calls_at_start = 0;  ///< the connector's RO call count when the batch began
};

}  // namespace ompl_kino_ro::planners
