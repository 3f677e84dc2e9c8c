#pragma once
// The search state of KinodynamicAstar (internal): nodes, the open set, the closed cells, the
// primitives, the goals and the incumbent solution.

#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <vector>

#include "ompl_kino_ro/collision/trajectory_checker.h"
#include "ompl_kino_ro/core/piecewise_trajectory.h"
#include "ompl_kino_ro/dynamics/triple_integrator.h"
#include "ompl_kino_ro/planners/kinodynamic_astar.h"
#include "planners/edge_connector.h"
#include "planners/focal_open_set.h"
#include "planners/geodesic_field.h"
#include "planners/jerk_primitives.h"
#include "planners/state_cell_table.h"

namespace ompl {
namespace base {
class State;
}
}  // namespace ompl

namespace ompl_kino_ro::planners {

struct KinodynamicAstar::Search {
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  static constexpr std::uint16_t kRootPrimitive = std::numeric_limits<std::uint16_t>::max();

  /// An expanded node (or a root): its exact state and how it was reached. Only expanded nodes
  /// are stored; a child waits in the open set as (parent, primitive) and gets its node when it
  /// is popped and its primitive passes the checks.
  struct Node {
    dynamics::KinoState x;
    double g = 0.0;  ///< J of the primitive chain from the root
    std::uint32_t parent = kNone;
    std::uint16_t primitive = kRootPrimitive;  ///< index into primitives
    std::uint8_t repeat = 1;                   ///< times the primitive is applied in a row
  };

  // Open-set entries (focal_open_set.h) are the child of `parent` by `primitive`, or, with
  // kRootPrimitive, the root `parent` itself.

  /// A child of the node being expanded, before the closed-set test (siblings that share a cell
  /// are reduced to the cheapest first, which saves table lookups).
  struct Child {
    StateCell cell;
    double g;
    std::uint16_t primitive;
    std::uint8_t repeat;
    std::uint8_t level;
  };

  /// The best solution so far: it outlives the search phase that found it.
  struct Incumbent {
    double cost = std::numeric_limits<double>::infinity();
    std::size_t goal = 0;
    dynamics::KinoState start;
    core::PiecewiseTrajectory trajectory;  ///< primitives (merged) + goal edge
  };

  Search(std::shared_ptr<const collision::World> world, const EdgeOptions& edge_options,
         const ClosedSetOptions& closed_set, double weight)
      : open(weight),
        connector(world, edge_options, false),
        checker(std::move(world)),
        cells(closed_set.position_cell_m, closed_set.velocity_cell_mps) {}

  std::vector<JerkPrimitive> primitives;
  std::deque<Node> nodes;  ///< a deque: growing never copies the nodes
  FocalOpenSet open;
  std::vector<Child> children;  ///< scratch of expand()
  EdgeConnector connector;      ///< the one-shot goal edges
  collision::TrajectoryChecker checker;
  StateCellTable cells;
  std::vector<dynamics::KinoState> goals;
  std::vector<std::unique_ptr<GeodesicField>> fields;  ///< per goal, with geodesic guidance
  Incumbent incumbent;
  std::uint32_t closest = kNone;  ///< expanded node nearest to the goal (approximate solutions)
  double closest_distance = std::numeric_limits<double>::infinity();
  ::ompl::base::State* scratch = nullptr;  ///< for the goal's distance test
  std::size_t roots = 0;                   ///< nodes[0, roots) are the start states
  bool done = false;                       ///< converged or exhausted: solve() only re-reports
  unsigned long iterations = 0;            ///< pops, for the termination-condition polling
  unsigned long phase_expansions = 0;      ///< expansions of the current phase
  bool fell_back = false;                  ///< the fallback phase has started
};

}  // namespace ompl_kino_ro::planners
