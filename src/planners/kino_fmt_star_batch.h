#pragma once
// Internal: the state of KinoFMTstar's dynamic programming over the samples of one solve: every
// state (starts, goals, samples) with its mark (unvisited, open, closed), its cached backward
// neighbourhood, its tree node once connected; the position index of the neighbourhood queries,
// the open set ordered by cost-to-come, the tree of the connected states and the lazily checked
// edges that failed. A failed batch grows: new samples join as unvisited states and the tree is
// kept (kino_fmt_star_batch.cpp).

#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_set>
#include <utility>
#include <vector>

#include "ompl_kino_ro/planners/kino_fmt_star.h"
#include "planners/kino_tree.h"
#include "planners/position_index.h"

namespace ompl_kino_ro::planners {

struct KinoFMTstar::Batch {
  enum class Mark : std::uint8_t { kUnvisited, kOpen, kClosed };
  struct Neighbour {
    std::uint32_t id;
    double cost;  ///< J* of the steer between the two states
  };
  struct Candidate {
    std::uint32_t id;
    double bound;  ///< lower bound on J of the edge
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

  Batch(const collision::Bounds& bounds, double cell_size_m)
      : index(bounds, cell_size_m), unvisited(bounds, cell_size_m) {}

  static std::uint64_t edgeKey(std::uint32_t from, std::uint32_t to) {
    return (static_cast<std::uint64_t>(from) << 32) | to;
  }

  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> goal_ids;  ///< the goal vertices (not in the position index)
  std::size_t samples_added = 0;        ///< samples_[0, samples_added) are vertices
  PositionIndex index;                  ///< starts and samples (the backward queries)
  PositionIndex unvisited;              ///< the samples still unvisited (the forward queries)
  KinoTree tree;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
  /// Lazily checked edges (from, to) that failed (limits, collision, RO): checked once per solve.
  std::unordered_set<std::uint64_t> failed_edges;
  std::vector<Candidate> candidates;  ///< scratch of the neighbourhood queries
  TreeNode* goal = nullptr;           ///< the goal's tree node once it is taken from the open set
  TreeNode* closest = nullptr;
  double closest_distance = std::numeric_limits<double>::infinity();
  unsigned long ro_calls_at_start = 0;  ///< the connector's RO call count when the batch began
};

}  // namespace ompl_kino_ro::planners
