#pragma once
// The options of the iterative process the regional optimizer and the refiners share (paper
// Alg. 3 and §III-D "Iterative Optimization Process"): solve, check, adjust or enlarge, repeat.
// Each user embeds one; the defaults are the regional optimizer's (the refiners raise
// max_iterations).

namespace ompl_kino_ro::optimization {

struct SolveLoopOptions {
  int max_iterations = 15;            ///< QP solves, enlargement re-solves included
  double enlarge_factor = 1.0 / 0.9;  ///< duration factor per time enlargement (> 1)
  int max_enlargements = 8;           ///< time enlargements at most

  /// Throws std::invalid_argument unless max_iterations >= 1, enlarge_factor > 1 and
  /// max_enlargements >= 0.
  void validate() const;
};

}  // namespace ompl_kino_ro::optimization
