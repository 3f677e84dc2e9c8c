#pragma once
// Internal: shared pieces of the map loaders (OctoMap, PCD).

#include <string>
#include <vector>

#include "collision/voxel_map.h"
#include "ompl_kino_ro/scenes/scene_io.h"

namespace ompl_kino_ro::scenes::detail {

/// The whole file, or std::runtime_error("<path>: cannot open" / "read failed").
std::vector<char> readWholeFile(const std::string& path);

/// A scene whose obstacles are the voxels' merged boxes, at the voxel resolution, with the
/// given default extent (replaced by options.bounds if set). Voxel maps carry no start/goal.
Scene sceneFromVoxels(const collision::VoxelMap& voxels, const std::string& path, const collision::Bounds& extent,
                      const MapLoadOptions& options, const std::string& generator);

/// Lattice-aligned voxel index range [lo, hi] (inclusive) of the cubes covering the extent
/// [min, max] of occupied space at `res`; throws std::runtime_error("<path>: ...") if the map
/// would exceed VoxelMap::kMaxVoxels or a coordinate exceeds 1e6 m.
struct VoxelRange {
  long lo[3], hi[3];
};
VoxelRange voxelRange(const Eigen::Vector3d& min, const Eigen::Vector3d& max, double res, const std::string& path);

}  // namespace ompl_kino_ro::scenes::detail
