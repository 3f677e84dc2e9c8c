// Scene files: JSON round trip, OctoMap .bt/.ot and PCD loading against liboctomap / the raw
// points, and malformed, truncated or absurd files (clear error naming the file, no crash).
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "ompl_kino_ro/scenes/scene_generators.h"
#include "ompl_kino_ro/scenes/scene_io.h"

using namespace ompl_kino_ro::collision;
using namespace ompl_kino_ro::scenes;

namespace {

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "okr_world_" + name; }

void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << bytes;
}

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// Loading must either succeed or throw std::runtime_error whose message starts with the path.
void expectCleanFailure(const std::string& path, bool may_succeed = false) {
  try {
    loadSceneFile(path);
    EXPECT_TRUE(may_succeed) << path << " loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
  }
}

// Is p inside one of the scene's (axis-aligned voxel) boxes?
bool insideBoxes(const Scene& s, const Eigen::Vector3d& p) {
  for (const auto& o : s.obstacles)
    if (((p - o.center).cwiseAbs() - 0.5 * o.size).maxCoeff() < 0) return true;
  return false;
}

octomap::OcTree sampleTree() {
  octomap::OcTree tree(0.1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0), z(0.0, 2.0);
  for (int i = 0; i < 3000; ++i) tree.updateNode(octomap::point3d(u(rng), u(rng), z(rng)), true, true);
  for (int i = 0; i < 3000; ++i) tree.updateNode(octomap::point3d(u(rng), u(rng), z(rng)), false, true);
  // A solid block: pruned into large leaves.
  for (double x = 1.0; x < 1.8; x += 0.05)
    for (double y = -2.0; y < -1.2; y += 0.05)
      for (double zz = 0.0; zz < 0.8; zz += 0.05) tree.updateNode(octomap::point3d(x, y, zz), true, true);
  tree.updateInnerOccupancy();
  tree.prune();
  return tree;
}

void compareWithTree(const Scene& s, const octomap::OcTree& tree) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-3.2, 3.2), z(-0.2, 2.2);
  int occupied = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), z(rng));
    const octomap::OcTreeNode* n = tree.search(p.x(), p.y(), p.z());
    const bool occ = n && tree.isNodeOccupied(n);
    occupied += occ;
    EXPECT_EQ(insideBoxes(s, p), occ) << p.transpose();
  }
  EXPECT_GT(occupied, 100);
}

}  // namespace

TEST(SceneIo, JsonRoundTripIsExact) {
  for (const auto& type : sceneTypes()) {
    const Scene s = type == "cave"
                        ? makeScene(type, 3, {{"length", 12}, {"start_goal.start_y", -4}, {"start_goal.goal_y", 4}})
                        : makeScene(type, 3);
    const std::string path = tempPath(type + ".json");
    saveSceneJson(s, path);
    const Scene t = loadSceneFile(path);
    ASSERT_EQ(t.obstacles.size(), s.obstacles.size()) << type;
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      EXPECT_EQ(t.obstacles[i].type, s.obstacles[i].type);
      EXPECT_EQ(t.obstacles[i].center, s.obstacles[i].center);
      EXPECT_EQ(t.obstacles[i].size, s.obstacles[i].size);
      EXPECT_EQ(t.obstacles[i].yaw, s.obstacles[i].yaw);
      EXPECT_EQ(t.obstacles[i].radius, s.obstacles[i].radius);
      EXPECT_EQ(t.obstacles[i].height, s.obstacles[i].height);
    }
    EXPECT_EQ(t.bounds.min, s.bounds.min);
    EXPECT_EQ(t.bounds.max, s.bounds.max);
    EXPECT_EQ(t.start, s.start);
    EXPECT_EQ(t.goal, s.goal);
    EXPECT_TRUE(t.has_start_goal);
    EXPECT_EQ(t.seed, s.seed);
    EXPECT_EQ(t.generator, s.generator);
    EXPECT_EQ(t.parameters, s.parameters);
    EXPECT_EQ(t.resolution, s.resolution);
    EXPECT_EQ(t.robot_radius, s.robot_radius);
  }
  EXPECT_EQ(loadOrGenerateScene("walls", 4).obstacles.size(), makeScene("walls", 4).obstacles.size());
}

TEST(SceneIo, BadJsonGivesAClearError) {
  const std::string good = R"({"bounds": {"min": [0, 0, 0], "max": [4, 4, 2]}, "resolution": 0.1, "robot_radius": 0.3,
    "start": [1, 1, 1], "goal": [3, 3, 1],
    "obstacles": [{"type": "box", "center": [2, 2, 1], "size": [0.5, 0.5, 2], "yaw": 0.3},
                  {"type": "cylinder", "center": [1, 3, 1], "radius": 0.2, "height": 2},
                  {"type": "sphere", "center": [3, 1, 1], "radius": 0.3}]})";
  const std::string path = tempPath("bad.json");
  writeFile(path, good);
  EXPECT_EQ(loadSceneFile(path).obstacles.size(), 3u);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"truncated", good.substr(0, good.size() / 2)},
      {"negative size",
       R"({"bounds": {"min": [0,0,0], "max": [4,4,2]}, "obstacles": [{"type": "box", "center": [1,1,1], "size": [-1,1,1]}]})"},
      {"NaN",
       R"({"bounds": {"min": [0,0,0], "max": [4,4,2]}, "obstacles": [{"type": "sphere", "center": [NaN,1,1], "radius": 1}]})"},
      {"huge number", R"({"bounds": {"min": [0,0,0], "max": [1e999,4,2]}, "obstacles": []})"},
      {"absurd grid",
       R"({"bounds": {"min": [0,0,0], "max": [10000,10000,100]}, "resolution": 0.001, "obstacles": []})"},
      {"inverted bounds", R"({"bounds": {"min": [0,0,0], "max": [-4,4,2]}, "obstacles": []})"},
      {"unknown type",
       R"({"bounds": {"min": [0,0,0], "max": [4,4,2]}, "obstacles": [{"type": "cone", "center": [1,1,1]}]})"},
      {"missing bounds", R"({"obstacles": []})"},
      {"wrong shape", R"({"bounds": {"min": [0,0], "max": [4,4,2]}, "obstacles": []})"},
      {"string number", R"({"bounds": {"min": [0,0,0], "max": [4,4,2]}, "resolution": "0.1", "obstacles": []})"},
      {"negative seed", R"({"bounds": {"min": [0,0,0], "max": [4,4,2]}, "seed": -3, "obstacles": []})"},
      {"start only", R"({"bounds": {"min": [0,0,0], "max": [4,4,2]}, "start": [1,1,1], "obstacles": []})"},
      {"not an object", R"([1, 2, 3])"},
      {"empty", ""},
  };
  for (const auto& [what, text] : cases) {
    writeFile(path, text);
    try {
      loadSceneFile(path);
      ADD_FAILURE() << what << ": loaded";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << what << ": " << e.what();
    }
  }
  // Random byte corruption never crashes.
  std::mt19937 rng(1);
  for (int i = 0; i < 300; ++i) {
    std::string t = good;
    for (int k = 0; k < 3; ++k) t[rng() % t.size()] = static_cast<char>(rng() % 256);
    writeFile(path, t);
    expectCleanFailure(path, true);
  }
  expectCleanFailure(tempPath("does_not_exist.json"));
  writeFile(tempPath("scene.xyz"), good);
  expectCleanFailure(tempPath("scene.xyz"));
}

TEST(SceneIo, OctomapBinaryAndFullMatchLiboctomap) {
  const octomap::OcTree tree = sampleTree();
  const std::string bt = tempPath("map.bt"), ot = tempPath("map.ot");
  ASSERT_TRUE(tree.writeBinaryConst(bt));
  ASSERT_TRUE(tree.write(ot));
  // .bt keeps only occupied/free per leaf (maximum-likelihood), .ot keeps log-odds: both must
  // agree with the tree's own occupancy test.
  const Scene sb = loadSceneFile(bt), so = loadSceneFile(ot);
  EXPECT_EQ(sb.resolution, 0.1);
  EXPECT_EQ(sb.generator, "octomap_bt");
  EXPECT_FALSE(sb.has_start_goal);
  compareWithTree(sb, tree);
  compareWithTree(so, tree);
  EXPECT_LT(sb.obstacles.size(), sb.parameters.at("derived.occupied_voxels"));  // merged into boxes
  double x0, y0, z0;
  tree.getMetricMin(x0, y0, z0);
  EXPECT_LE(sb.bounds.min.x(), x0 + 1e-9);
  EXPECT_NO_THROW(buildWorld(sb));
}

TEST(SceneIo, BrokenOctomapsGiveAClearError) {
  const octomap::OcTree tree = sampleTree();
  const std::string bt = tempPath("good.bt"), ot = tempPath("good.ot");
  tree.writeBinaryConst(bt);
  tree.write(ot);
  const std::string btdata = readFile(bt), otdata = readFile(ot);
  const std::string path_bt = tempPath("broken.bt"), path_ot = tempPath("broken.ot");
  // Truncated at many lengths.
  for (std::size_t cut : {std::size_t{0}, std::size_t{10}, std::size_t{40}, btdata.size() / 3, btdata.size() - 1}) {
    writeFile(path_bt, btdata.substr(0, cut));
    expectCleanFailure(path_bt);
  }
  for (std::size_t cut : {std::size_t{5}, std::size_t{60}, otdata.size() / 2, otdata.size() - 2}) {
    writeFile(path_ot, otdata.substr(0, cut));
    expectCleanFailure(path_ot);
  }
  // A depth bomb: every child "has children".
  const std::string header = "# Octomap OcTree binary file\nid OcTree\nsize 1000\nres 0.1\ndata\n";
  writeFile(path_bt, header + std::string(4096, '\xff'));
  expectCleanFailure(path_bt);
  // Absurd or missing resolution, wrong type, wrong node count.
  for (const std::string& h : {std::string("# Octomap OcTree binary file\nid OcTree\nsize 3\nres -0.1\ndata\n"),
                               std::string("# Octomap OcTree binary file\nid OcTree\nsize 3\nres nan\ndata\n"),
                               std::string("# Octomap OcTree binary file\nid OcTree\nsize 3\ndata\n"),
                               std::string("# Octomap OcTree binary file\nid ColorOcTree\nsize 3\nres 0.1\ndata\n"),
                               std::string("# Octomap OcTree binary file\nid OcTree\nsize 7\nres 0.1\ndata\n")}) {
    writeFile(path_bt, h + std::string("\x02\x00", 2));
    expectCleanFailure(path_bt);
  }
  // Random corruption of the node stream never crashes (it may still parse as a valid tree).
  std::mt19937 rng(4);
  for (int i = 0; i < 100; ++i) {
    std::string d = btdata;
    for (int k = 0; k < 4; ++k) d[d.size() / 2 + rng() % (d.size() / 2)] = static_cast<char>(rng());
    writeFile(path_bt, d);
    expectCleanFailure(path_bt, true);
  }
  // A tiny-resolution map spanning far: an absurd voxel grid.
  octomap::OcTree far(0.001);
  far.updateNode(octomap::point3d(0, 0, 0), true);
  far.updateNode(octomap::point3d(30, 30, 30), true);
  far.writeBinaryConst(path_bt);
  expectCleanFailure(path_bt);
}

TEST(SceneIo, PcdAsciiAndBinary) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 500; ++i) pts.push_back({u(rng), u(rng), 0.5 * u(rng)});
  // ascii, with an extra field and a NaN point
  std::string a =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 501\nHEIGHT "
      "1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 501\nDATA ascii\n";
  char line[200];
  for (const auto& p : pts) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g 7\n", p.x(), p.y(), p.z());
    a += line;
  }
  a += "nan nan nan 0\n";
  const std::string pa = tempPath("cloud_a.pcd");
  writeFile(pa, a);
  MapLoadOptions o;
  o.pcd_resolution = 0.2;
  const Scene sa = loadPcd(pa, o);
  // binary: x as double, y, z as float, with an rgb field in between
  std::string b =
      "VERSION 0.7\nFIELDS x rgb y z\nSIZE 8 4 4 4\nTYPE F U F F\nCOUNT 1 1 1 1\nWIDTH 500\nHEIGHT 1\nPOINTS 500\nDATA "
      "binary\n";
  for (const auto& p : pts) {
    const double x = p.x();
    const float y = static_cast<float>(p.y()), z = static_cast<float>(p.z());
    const std::uint32_t rgb = 0;
    b.append(reinterpret_cast<const char*>(&x), 8).append(reinterpret_cast<const char*>(&rgb), 4);
    b.append(reinterpret_cast<const char*>(&y), 4).append(reinterpret_cast<const char*>(&z), 4);
  }
  const std::string pb = tempPath("cloud_b.pcd");
  writeFile(pb, b);
  const Scene sb = loadPcd(pb, o);
  for (const Scene* s : {&sa, &sb}) {
    EXPECT_EQ(s->resolution, 0.2);
    for (const auto& p : pts) {
      // The voxel holding p (float-rounded coordinates) is an obstacle.
      const Eigen::Vector3d c = 0.2 * ((p / 0.2).array().floor() + 0.5).matrix();
      EXPECT_TRUE(insideBoxes(*s, c)) << p.transpose();
    }
    EXPECT_LE(s->parameters.at("derived.occupied_voxels"), 500);
  }
  EXPECT_EQ(sa.parameters.at("derived.occupied_voxels"), sb.parameters.at("derived.occupied_voxels"));
  // Broken clouds.
  writeFile(pb, b.substr(0, b.size() - 7));
  expectCleanFailure(pb);
  writeFile(pa, a.substr(0, a.size() / 2));
  expectCleanFailure(pa);
  writeFile(pa,
            "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2\n");
  expectCleanFailure(pa);
  writeFile(pa, "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA binary_compressed\nxxxx");
  expectCleanFailure(pa);
  writeFile(pa, "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA ascii\n0 0 0\n100000 100000 100000\n");
  o.pcd_resolution = 0.001;
  EXPECT_THROW(loadPcd(pa, o), std::runtime_error);  // 1e24 voxels
  writeFile(pa, "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\nabc def ghi\n");
  expectCleanFailure(pa);
  writeFile(pa, "FIELDS x y z\nSIZE 4 4 -4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 1 1\n");
  expectCleanFailure(pa);
  std::mt19937 rng2(8);
  for (int i = 0; i < 60; ++i) {
    std::string d = b;
    for (int k = 0; k < 3; ++k) d[rng2() % d.size()] = static_cast<char>(rng2());
    writeFile(pb, d);
    expectCleanFailure(pb, true);
  }
}
