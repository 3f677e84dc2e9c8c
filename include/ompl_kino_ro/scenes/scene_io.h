#pragma once
// Scene files: our JSON format (docs/scene-format.md), OctoMap .bt/.ot
// and PCD point clouds (ASCII and binary). Maps load as voxel obstacles at their own resolution
// (merged exactly into boxes, voxel_map.h).
//
// Every loader throws std::runtime_error whose message starts with the file name and says what
// is wrong ("maps/x.pcd: truncated: 1200 points declared, data holds 1187"); malformed,
// truncated or absurd input (negative sizes, NaN, a 10^12-voxel grid) never crashes.

#include <optional>
#include <string>

#include "ompl_kino_ro/scenes/scene.h"

namespace ompl_kino_ro::scenes {

/// JSON text of a scene (numbers round-trip exactly).
std::string sceneToJson(const Scene& scene);
/// Parses and validates a scene; `origin` names the source in error messages.
Scene sceneFromJson(const std::string& text, const std::string& origin = "<json>");

void saveSceneJson(const Scene& scene, const std::string& path);
Scene loadSceneJson(const std::string& path);

struct MapLoadOptions {
  /// Voxel edge (m) for PCD clouds, which carry no resolution (OctoMaps use their own).
  double pcd_resolution = 0.1;
  /// Scene bounds; default: the map's extent (OctoMap: all known nodes; PCD: the occupied voxels).
  std::optional<collision::Bounds> bounds;
  double robot_radius = 0.3;  ///< m, recorded in the scene
};

/// OctoMap .bt (binary) or .ot (full) file. The data is validated by our own walk of the
/// format before liboctomap reads it (liboctomap has no depth or length checks).
Scene loadOctomap(const std::string& path, const MapLoadOptions& options = {});
/// PCD v0.7 point cloud (DATA ascii or binary; fields x y z of type F, size 4 or 8; NaN points
/// are skipped). Each point marks the voxel floor(p / pcd_resolution) as occupied.
Scene loadPcd(const std::string& path, const MapLoadOptions& options = {});

/// By extension (case-insensitive): .json, .bt, .ot, .pcd.
Scene loadSceneFile(const std::string& path, const MapLoadOptions& options = {});

/// The CLI's `--scene NAME|FILE` (docs/cli.md): a built-in scene type (scene_generators.h) generated with
/// `seed`, or else a file loaded by its extension.
Scene loadOrGenerateScene(const std::string& name_or_path, unsigned long seed);

}  // namespace ompl_kino_ro::scenes
