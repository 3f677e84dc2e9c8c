// OctoMap .bt / .ot loader: our own validating decoder of liboctomap's two file formats.
//
// Why not liboctomap's readers: they trust their input (they recurse on whatever child bits they
// read, with no depth limit and no end-of-data check), so a truncated or corrupt file makes them
// read garbage, recurse without end or allocate without bound; and their pointer tree costs
// ~50-100 bytes per node, which large maps cannot afford next to the World. Here two walks of the
// byte stream (validate and measure, then fill) turn the occupied leaves straight into voxels.
// The tests write files with liboctomap and compare our occupancy with liboctomap's own
// (tests/scenes/scene_io_test.cpp).
//
// Formats (octomap 1.9, OccupancyOcTreeBase::readBinaryNode / OcTreeBaseImpl::readNodesRecurs):
// - .bt: first line "# Octomap OcTree binary file", header lines (id, size, res), "data", then per
//   inner node 2 bytes = 8 two-bit child codes (bit 2i and 2i+1 of the pair's bytes): 00 unknown,
//   01 (bit 2i set) free leaf, 10 occupied leaf, 11 has children (its own 2 bytes follow, depth-first).
// - .ot: first line "# Octomap OcTree file", same header, then per node a 4-byte float (log-odds)
//   and a byte of child-exists bits, depth-first.
#include <cctype>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "map_scene.h"

namespace ompl_kino_ro::scenes {
namespace {

constexpr int kTreeDepth = 16;
constexpr std::uint64_t kMaxNodes = 400'000'000;

struct Header {
  std::string id;
  std::uint64_t size = 0;
  double res = 0.0;
  std::size_t data_offset = 0;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

Header parseHeader(const std::vector<char>& buf, const std::string& path, const std::string& magic) {
  Header h;
  std::size_t pos = 0;
  auto nextLine = [&](std::string& line) {
    if (pos >= buf.size()) return false;
    const void* nl = std::memchr(buf.data() + pos, '\n', buf.size() - pos);
    const std::size_t end = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - buf.data()) : buf.size();
    line.assign(buf.data() + pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = nl ? end + 1 : end;
    return true;
  };
  std::string line;
  if (!nextLine(line) || line.compare(0, magic.size(), magic) != 0)
    fail(path, "not an OctoMap file (first line is not '" + magic + "')");
  bool have_res = false, have_size = false;
  for (int lines = 0; nextLine(line); ++lines) {
    if (lines > 1000) fail(path, "header too long (no 'data' line)");
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "data") {
      h.data_offset = pos;
      if (!have_res) fail(path, "header has no 'res' line");
      if (!have_size) fail(path, "header has no 'size' line");
      return h;
    }
    if (key == "id") {
      ls >> h.id;
    } else if (key == "size") {
      double v = -1;
      ls >> v;
      if (!ls || !(v >= 0) || v > 1e15 || v != std::floor(v)) fail(path, "invalid 'size' in the header");
      h.size = static_cast<std::uint64_t>(v);
      have_size = true;
    } else if (key == "res") {
      ls >> h.res;
      if (!ls || !std::isfinite(h.res) || h.res < 1e-4 || h.res > 1e3)
        fail(path, "invalid resolution in the header (expected a finite 'res' in [1e-4, 1000] m)");
      have_res = true;
    }
  }
  fail(path, "truncated header (no 'data' line)");
}

// Depth-first walk of the node stream: checks depth, the end of the data and the node count,
// and reports every leaf as (level, key of its low corner, occupied). A node at level L covers
// keys [k, k + 2^(16 - L)) per axis; child i adds half of that on x if bit 0 of i is set, on y
// for bit 1, on z for bit 2 (octomap's computeChildIdx). Recursion depth <= 16.
class Walker {
 public:
  using Leaf = std::function<void(int level, const std::uint32_t key[3], bool occupied)>;

  Walker(const std::vector<char>& buf, std::size_t begin, const std::string& path, Leaf leaf)
      : p_(reinterpret_cast<const unsigned char*>(buf.data()) + begin),
        end_(reinterpret_cast<const unsigned char*>(buf.data()) + buf.size()),
        path_(path),
        leaf_(std::move(leaf)) {}

  std::uint64_t nodes() const { return nodes_; }

  // .bt: the 2 bytes of the node describe its 8 children.
  void binary(int level, const std::uint32_t key[3]) {
    need(2, "binary tree data");
    const unsigned codes = static_cast<unsigned>(p_[0]) | (static_cast<unsigned>(p_[1]) << 8);
    p_ += 2;
    for (int i = 0; i < 8; ++i) {
      const unsigned c = (codes >> (2 * i)) & 3u;
      if (c == 0) continue;  // unknown
      count();
      std::uint32_t k[3];
      child(level, key, i, k);
      if (c == 3) {
        if (level + 1 >= kTreeDepth) fail(path_, "corrupt tree data: a node at the maximum depth 16 has children");
        binary(level + 1, k);
      } else {
        leaf_(level + 1, k, c == 2);  // 01: free (bit 2i), 10: occupied (bit 2i + 1)
      }
    }
  }

  // .ot: per node a float log-odds value and a byte of child-exists bits.
  void full(int level, const std::uint32_t key[3], float occupied_log_odds) {
    need(5, "tree data");
    float value;
    std::memcpy(&value, p_, sizeof(float));
    if (!std::isfinite(value)) fail(path_, "corrupt tree data: non-finite node value");
    const unsigned children = p_[4];
    p_ += 5;
    if (children == 0) {
      leaf_(level, key, value >= occupied_log_odds);
      return;
    }
    if (level + 1 > kTreeDepth) fail(path_, "corrupt tree data: a node at the maximum depth 16 has children");
    for (int i = 0; i < 8; ++i) {
      if (!((children >> i) & 1u)) continue;
      count();
      std::uint32_t k[3];
      child(level, key, i, k);
      full(level + 1, k, occupied_log_odds);
    }
  }

 private:
  static void child(int level, const std::uint32_t key[3], int i, std::uint32_t out[3]) {
    const std::uint32_t half = 1u << (kTreeDepth - level - 1);
    for (int a = 0; a < 3; ++a) out[a] = key[a] + (((i >> a) & 1) ? half : 0u);
  }
  void count() {
    if (++nodes_ > kMaxNodes) fail(path_, "absurd tree: more than 4e8 nodes");
  }
  void need(std::size_t n, const char* what) {
    if (static_cast<std::size_t>(end_ - p_) < n) fail(path_, std::string("truncated ") + what);
  }
  const unsigned char* p_;
  const unsigned char* end_;
  const std::string& path_;
  Leaf leaf_;
  std::uint64_t nodes_ = 1;  // the root
};

}  // namespace

Scene loadOctomap(const std::string& path, const MapLoadOptions& options) {
  const std::vector<char> buf = detail::readWholeFile(path);
  std::string ext = path.size() >= 3 ? path.substr(path.size() - 3) : "";
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool binary = ext == ".bt";
  const Header h = parseHeader(buf, path, binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file");
  if (!h.id.empty() && h.id != "OcTree") fail(path, "unsupported octree type '" + h.id + "' (only OcTree)");
  if (h.size == 0) fail(path, "empty octree (size 0)");
  // liboctomap's default occupancy threshold (probability 0.5 = log-odds 0); a leaf is occupied
  // iff its log-odds is >= it (AbstractOccupancyOcTree::isNodeOccupied).
  constexpr float kOccupied = 0.0f;
  const std::uint32_t root[3] = {0, 0, 0};
  auto walk = [&](const Walker::Leaf& leaf) {
    Walker w(buf, h.data_offset, path, leaf);
    if (binary)
      w.binary(0, root);
    else
      w.full(0, root, kOccupied);
    return w.nodes();
  };

  // Pass 1: validate, count, and find the key extents of the occupied and of all known leaves.
  std::int64_t occ_lo[3], occ_hi[3], all_lo[3], all_hi[3];
  for (int a = 0; a < 3; ++a) {
    occ_lo[a] = all_lo[a] = std::numeric_limits<std::int64_t>::max();
    occ_hi[a] = all_hi[a] = std::numeric_limits<std::int64_t>::min();
  }
  const std::uint64_t nodes = walk([&](int level, const std::uint32_t key[3], bool occupied) {
    const std::int64_t span = std::int64_t{1} << (kTreeDepth - level);
    for (int a = 0; a < 3; ++a) {
      all_lo[a] = std::min<std::int64_t>(all_lo[a], key[a]);
      all_hi[a] = std::max<std::int64_t>(all_hi[a], key[a] + span);
      if (occupied) {
        occ_lo[a] = std::min<std::int64_t>(occ_lo[a], key[a]);
        occ_hi[a] = std::max<std::int64_t>(occ_hi[a], key[a] + span);
      }
    }
  });
  if (nodes != h.size) {
    std::ostringstream m;
    m << "corrupt tree data: the header says " << h.size << " nodes, the data holds " << nodes;
    fail(path, m.str());
  }
  if (all_lo[0] > all_hi[0]) fail(path, "the octree has no known leaves");
  // Key k is the cell [(k - 32768) res, (k - 32767) res) (octomap's keyToCoord minus half a cell).
  const double res = h.res;
  auto coord = [&](std::int64_t k) { return static_cast<double>(k - 32768) * res; };
  collision::Bounds extent{{coord(all_lo[0]), coord(all_lo[1]), coord(all_lo[2])},
                           {coord(all_hi[0]), coord(all_hi[1]), coord(all_hi[2])}};
  if (occ_lo[0] > occ_hi[0])  // no occupied leaf: an obstacle-free map, one empty voxel
    for (int a = 0; a < 3; ++a) {
      occ_lo[a] = all_lo[a];
      occ_hi[a] = all_lo[a] + 1;
    }
  const double total = static_cast<double>(occ_hi[0] - occ_lo[0]) * static_cast<double>(occ_hi[1] - occ_lo[1]) *
                       static_cast<double>(occ_hi[2] - occ_lo[2]);
  if (total > collision::VoxelMap::kMaxVoxels) {
    std::ostringstream m;
    m << "absurd map: the occupied extent needs " << total << " voxels of " << res << " m (limit "
      << collision::VoxelMap::kMaxVoxels << ")";
    fail(path, m.str());
  }
  collision::VoxelMap vm(Eigen::Vector3d(coord(occ_lo[0]), coord(occ_lo[1]), coord(occ_lo[2])), res,
                         occ_hi[0] - occ_lo[0], occ_hi[1] - occ_lo[1], occ_hi[2] - occ_lo[2]);

  // Pass 2: mark the occupied leaves (a pruned leaf covers span^3 voxels: span^2 runs along x).
  walk([&](int level, const std::uint32_t key[3], bool occupied) {
    if (!occupied) return;
    const long span = 1L << (kTreeDepth - level);
    const long i0 = key[0] - occ_lo[0], j0 = key[1] - occ_lo[1], k0 = key[2] - occ_lo[2];
    for (long k = k0; k < k0 + span; ++k)
      for (long j = j0; j < j0 + span; ++j) vm.setRun(i0, j, k, span);
  });
  return detail::sceneFromVoxels(vm, path, extent, options, binary ? "octomap_bt" : "octomap_ot");
}

}  // namespace ompl_kino_ro::scenes
