#pragma once
// The data of the 3-D tab: everything the page draws, as one JSON object whose arrays are
// base64 strings of little-endian typed arrays (docs/cli.md, "view"). Voxel maps stay small: their
// merged voxel boxes go as uint16 lattice indices (12 bytes a box), other obstacles as float32.

#include <nlohmann/json.hpp>

#include "view_inputs.h"

namespace ompl_kino_ro::cli {

/// `vmax` (m/s) is the top of the speed colour scale.
nlohmann::json viewerData(const ViewInputs& in, double vmax);

}  // namespace ompl_kino_ro::cli
