#pragma once
// Internal: exact squared Euclidean distance transform of a 3-D grid of seeds, in cell units.
//
// Method: P. Felzenszwalb, D. Huttenlocher, "Distance Transforms of Sampled Functions",
// Theory of Computing 8 (2012): the 3-D transform separates into 1-D passes along x, y, z; each
// 1-D pass takes the lower envelope of the parabolas f(q) + (p - q)^2 in O(n).

#include <cstdint>
#include <vector>

namespace ompl_kino_ro::collision::detail {

/// Saturation value: "at least this many squared cells away".
constexpr std::uint16_t kEdtInfinity = 65535;

/// In place: on input, 0 marks a seed cell and kEdtInfinity any other cell; on output each cell
/// holds min over seeds of the squared index distance, saturated at kEdtInfinity (a saturated
/// value is a lower bound: the true value is >= kEdtInfinity). Index = x + nx (y + ny z).
void squaredEdt3d(std::vector<std::uint16_t>& grid, int nx, int ny, int nz);

/// The same on the sub-box of cells [x0, x0 + mx) x [y0, y0 + my) x [z0, z0 + mz) of an
/// nx x ny x nz array; cells outside the sub-box are neither read nor written.
void squaredEdt3dBox(std::uint16_t* grid, int nx, int ny, int x0, int y0, int z0, int mx, int my, int mz);

}  // namespace ompl_kino_ro::collision::detail
