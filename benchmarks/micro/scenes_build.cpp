// World build and map load costs (Google Benchmark).
//
//   bench_scenes_build --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// BM_ForestGrid: the distance grid alone (band + EDT far field + free-block bitmap) of the
// default forest (seed 1). BM_ForestWorld: the whole World (grid, candidate lists, BVH, FCL).
// BM_LoadBigMap: loadSceneFile + buildWorld of a 100 x 100 x 10 m OctoMap at 0.1 m (a ground
// slab, 400 voxelised pillars and 200 voxelised rings; generated once into $OKR_BIG_MAP or
// /tmp/okr_big_map_100x100x10.bt); its peak_rss_MB counter is the process peak, so run it
// alone (--benchmark_filter=BigMap) for the load's own footprint.
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>
#include <sys/resource.h>

#include <cstdlib>
#include <fstream>

#include "collision/distance_grid.h"
#include "ompl_kino_ro/scenes/scene_generators.h"
#include "ompl_kino_ro/scenes/scene_io.h"

using namespace ompl_kino_ro::collision;
using namespace ompl_kino_ro::scenes;

namespace {

const Scene& forest() {
  static const Scene s = makeScene("forest", 1);
  return s;
}

double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in kB on Linux
}

void BM_ForestGrid(benchmark::State& state) {
  std::vector<detail::Primitive> prims;
  for (const auto& o : forest().obstacles) prims.push_back(detail::compilePrimitive(o));
  for (auto _ : state) {
    detail::DistanceGrid g;
    g.build(forest().bounds, prims, 0.3, 0.1, WorldOptions().max_grid_cells);
    benchmark::DoNotOptimize(g.bytes());
  }
}

void BM_ForestWorld(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(buildWorld(forest()));
}

std::string bigMapPath() {
  const char* env = std::getenv("OKR_BIG_MAP");
  return env ? env : "/tmp/okr_big_map_100x100x10.bt";
}

// Voxel centres inside a pillar (box with yaw) or a ring sphere grown by half a voxel.
void makeBigMap(const std::string& path) {
  const Scene f = makeScene("forest", 5,
                            {{"width", 100},
                             {"length", 100},
                             {"height", 10},
                             {"forest_length", 100},
                             {"pillars", 400},
                             {"rings", 200},
                             {"ring_z_min", 2},
                             {"ring_z_max", 8},
                             {"start_goal.start_y", -45},
                             {"start_goal.goal_y", 45}});
  const double res = 0.1;
  octomap::OcTree tree(res);
  auto mark = [&](double x, double y, double z) {
    if (x > -50 && x < 50 && y > -50 && y < 50 && z > 0 && z < 10)
      tree.updateNode(octomap::point3d(x, y, z), true, true);
  };
  for (double x = -50 + 0.5 * res; x < 50; x += res)
    for (double y = -50 + 0.5 * res; y < 50; y += res) {
      mark(x, y, 0.05);
      mark(x, y, 0.15);
    }
  for (const Obstacle& o : f.obstacles) {
    const detail::Primitive p = detail::compilePrimitive(o);
    const double grow = o.type == Obstacle::Type::kSphere ? 0.5 * res : 0.0;
    for (double x = std::floor((p.aabb.lo.x() - grow) / res) * res + 0.5 * res; x < p.aabb.hi.x() + grow; x += res)
      for (double y = std::floor((p.aabb.lo.y() - grow) / res) * res + 0.5 * res; y < p.aabb.hi.y() + grow; y += res)
        for (double z = std::max(0.05, std::floor((p.aabb.lo.z() - grow) / res) * res + 0.5 * res);
             z < std::min(10.0, p.aabb.hi.z() + grow); z += res)
          if (p.distance(Eigen::Vector3d(x, y, z)) <= grow) mark(x, y, z);
  }
  tree.updateInnerOccupancy();
  tree.prune();
  tree.writeBinary(path);
}

void BM_LoadBigMap(benchmark::State& state) {
  const std::string path = bigMapPath();
  if (!std::ifstream(path)) makeBigMap(path);
  std::size_t boxes = 0, grid_bytes = 0;
  double resolution = 0.0;
  for (auto _ : state) {
    const Scene s = loadSceneFile(path);
    const auto w = buildWorld(s);
    boxes = s.obstacles.size();
    grid_bytes = w->fastPathBytes();
    resolution = w->resolution();
  }
  state.counters["boxes"] = static_cast<double>(boxes);
  state.counters["fast_path_MB"] = static_cast<double>(grid_bytes) / 1e6;
  state.counters["grid_resolution_m"] = resolution;
  state.counters["peak_rss_MB"] = peakRssMb();
}

}  // namespace

BENCHMARK(BM_ForestGrid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForestWorld)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadBigMap)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
