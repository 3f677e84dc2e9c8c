// Shared pieces of the map loaders: file reading, voxel ranges, voxels -> scene.
#include "map_scene.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ompl_kino_ro::scenes::detail {

std::vector<char> readWholeFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) throw std::runtime_error(path + ": cannot open");
  const std::streamoff size = f.tellg();
  if (size < 0) throw std::runtime_error(path + ": cannot determine the file size");
  std::vector<char> data(static_cast<std::size_t>(size));
  f.seekg(0);
  if (size > 0 && !f.read(data.data(), size)) throw std::runtime_error(path + ": read failed");
  return data;
}

VoxelRange voxelRange(const Eigen::Vector3d& min, const Eigen::Vector3d& max, double res, const std::string& path) {
  VoxelRange r{};
  double total = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (!(std::abs(min[k]) <= 1e6 && std::abs(max[k]) <= 1e6))
      throw std::runtime_error(path + ": coordinates beyond 1e6 m");
    r.lo[k] = static_cast<long>(std::floor(min[k] / res));
    r.hi[k] = std::max(r.lo[k], static_cast<long>(std::ceil(max[k] / res)) - 1);
    total *= static_cast<double>(r.hi[k] - r.lo[k] + 1);
  }
  if (total > collision::VoxelMap::kMaxVoxels) {
    std::ostringstream m;
    m << path << ": absurd map: the occupied extent " << (max - min).transpose() << " m at " << res << " m needs "
      << total << " voxels (limit " << collision::VoxelMap::kMaxVoxels << ")";
    throw std::runtime_error(m.str());
  }
  return r;
}

Scene sceneFromVoxels(const collision::VoxelMap& voxels, const std::string& path, const collision::Bounds& extent,
                      const MapLoadOptions& options, const std::string& generator) {
  Scene s;
  const auto slash = path.find_last_of('/');
  s.name = slash == std::string::npos ? path : path.substr(slash + 1);
  s.generator = generator;
  s.seed = 0;
  s.resolution = voxels.voxelSize();
  s.robot_radius = options.robot_radius;
  s.bounds = options.bounds ? *options.bounds : extent;
  s.obstacles = voxels.toBoxes();
  s.parameters["derived.voxel_size"] = voxels.voxelSize();
  s.parameters["derived.occupied_voxels"] = static_cast<double>(voxels.count());
  s.parameters["derived.boxes"] = static_cast<double>(s.obstacles.size());
  try {
    validateScene(s);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return s;
}

}  // namespace ompl_kino_ro::scenes::detail
