// OctoMap .bt / .ot loader. liboctomap's readers trust their input: they recurse on whatever
// child bits they read, with no depth limit and no end-of-data check, so a truncated or corrupt
// file can make them read garbage, recurse without end or allocate without bound. We first walk
// the format ourselves (header, then the node stream, depth <= 16, inside the data, node count =
// header size) and only then let liboctomap build the tree, whose occupied leaves become voxels.
//
// Formats (octomap 1.9, OccupancyOcTreeBase::readBinaryNode / OcTreeBaseImpl::readNodesRecurs):
// - .bt: first line "# Octomap OcTree binary file", header lines (id, size, res), "data", then per
//   inner node 2 bytes = 8 two-bit child codes (bit 2i and 2i+1 of the pair's bytes): 00 unknown,
//   01 (bit 2i set) free leaf, 10 occupied leaf, 11 has children (its own 2 bytes follow, depth-first).
// - .ot: first line "# Octomap OcTree file", same header, then per node a 4-byte float (log-odds)
//   and a byte of child-exists bits, depth-first.
#include <octomap/OcTree.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <streambuf>

#include "map_scene.h"

namespace ompl_kino_ro::world {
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

// Depth-first walk of the node stream; counts nodes, checks depth and the end of the data.
class Walker {
 public:
  Walker(const std::vector<char>& buf, std::size_t begin, const std::string& path)
      : p_(reinterpret_cast<const unsigned char*>(buf.data()) + begin),
        end_(reinterpret_cast<const unsigned char*>(buf.data()) + buf.size()),
        path_(path) {}

  std::uint64_t nodes() const { return nodes_; }

  // .bt: the 2 bytes of the node at `depth` describe its children at depth + 1.
  void binary(int depth) {
    need(2, "binary tree data");
    const unsigned codes = static_cast<unsigned>(p_[0]) | (static_cast<unsigned>(p_[1]) << 8);
    p_ += 2;
    for (int i = 0; i < 8; ++i) {
      const unsigned c = (codes >> (2 * i)) & 3u;
      if (c == 0) continue;
      count();
      if (c == 3) {
        if (depth + 1 >= kTreeDepth) fail(path_, "corrupt tree data: a node below the maximum depth 16 has children");
        binary(depth + 1);
      }
    }
  }

  // .ot: a float value and a byte of child bits per node.
  void full(int depth) {
    need(5, "tree data");
    float value;
    std::memcpy(&value, p_, sizeof(float));
    if (!std::isfinite(value)) fail(path_, "corrupt tree data: non-finite node value");
    const unsigned children = p_[4];
    p_ += 5;
    for (int i = 0; i < 8; ++i) {
      if (!((children >> i) & 1u)) continue;
      if (depth + 1 > kTreeDepth) fail(path_, "corrupt tree data: a node below the maximum depth 16 has children");
      count();
      full(depth + 1);
    }
  }
  void count() {
    if (++nodes_ > kMaxNodes) fail(path_, "absurd tree: more than 4e8 nodes");
  }

 private:
  void need(std::size_t n, const char* what) {
    if (static_cast<std::size_t>(end_ - p_) < n) fail(path_, std::string("truncated ") + what);
  }
  const unsigned char* p_;
  const unsigned char* end_;
  const std::string& path_;
  std::uint64_t nodes_ = 1;  // the root
};

// A read-only std::streambuf over the file buffer (no copy).
struct MemoryBuffer : std::streambuf {
  MemoryBuffer(char* b, char* e) { setg(b, b, e); }
};

}  // namespace

Scene loadOctomap(const std::string& path, const MapLoadOptions& options) {
  std::vector<char> buf = detail::readWholeFile(path);
  std::string ext = path.size() >= 3 ? path.substr(path.size() - 3) : "";
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool binary = ext == ".bt";
  const Header h = parseHeader(buf, path, binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file");
  if (!h.id.empty() && h.id != "OcTree") fail(path, "unsupported octree type '" + h.id + "' (only OcTree)");
  if (h.size == 0) fail(path, "empty octree (size 0)");
  Walker walk(buf, h.data_offset, path);
  if (binary)
    walk.binary(0);
  else
    walk.full(0);
  if (walk.nodes() != h.size) {
    std::ostringstream m;
    m << "corrupt tree data: the header says " << h.size << " nodes, the data holds " << walk.nodes();
    fail(path, m.str());
  }

  // The data is well formed: let liboctomap read it.
  MemoryBuffer mb(buf.data(), buf.data() + buf.size());
  std::istream in(&mb);
  std::unique_ptr<octomap::OcTree> tree;
  if (binary) {
    tree = std::make_unique<octomap::OcTree>(h.res);
    if (!tree->readBinary(in)) fail(path, "liboctomap could not read the binary tree");
  } else {
    std::unique_ptr<octomap::AbstractOcTree> t(octomap::AbstractOcTree::read(in));
    auto* oc = dynamic_cast<octomap::OcTree*>(t.get());
    if (!oc) fail(path, "liboctomap could not read the tree as an OcTree");
    t.release();
    tree.reset(oc);
  }
  buf = {};

  // Occupied leaves (possibly pruned, larger than a voxel) -> voxels of the tree resolution.
  const double res = tree->getResolution();
  Eigen::Vector3d omin = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), omax = -omin;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    if (!tree->isNodeOccupied(*it)) continue;
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    const double half = 0.5 * it.getSize();
    omin = omin.cwiseMin(c - Eigen::Vector3d::Constant(half));
    omax = omax.cwiseMax(c + Eigen::Vector3d::Constant(half));
  }
  double x0, y0, z0, x1, y1, z1;
  tree->getMetricMin(x0, y0, z0);
  tree->getMetricMax(x1, y1, z1);
  Bounds extent{{x0, y0, z0}, {x1, y1, z1}};
  if (!(omin.array() <= omax.array()).all()) {  // no occupied leaf: an obstacle-free map
    omin = extent.min;
    omax = extent.min + Eigen::Vector3d::Constant(res);
  }
  const detail::VoxelRange r = detail::voxelRange(omin, omax, res, path);
  VoxelMap vm(
      res * Eigen::Vector3d(static_cast<double>(r.lo[0]), static_cast<double>(r.lo[1]), static_cast<double>(r.lo[2])),
      res, r.hi[0] - r.lo[0] + 1, r.hi[1] - r.lo[1] + 1, r.hi[2] - r.lo[2] + 1);
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    if (!tree->isNodeOccupied(*it)) continue;
    const long span = std::lround(it.getSize() / res);
    const long i0 = std::lround((it.getX() - 0.5 * it.getSize()) / res) - r.lo[0];
    const long j0 = std::lround((it.getY() - 0.5 * it.getSize()) / res) - r.lo[1];
    const long k0 = std::lround((it.getZ() - 0.5 * it.getSize()) / res) - r.lo[2];
    for (long k = std::max(0L, k0); k < std::min(vm.nz(), k0 + span); ++k)
      for (long j = std::max(0L, j0); j < std::min(vm.ny(), j0 + span); ++j)
        for (long i = std::max(0L, i0); i < std::min(vm.nx(), i0 + span); ++i) vm.set(i, j, k);
  }
  tree.reset();
  extent.min = extent.min.cwiseMin(vm.origin());
  extent.max = extent.max.cwiseMax(vm.origin() + res * Eigen::Vector3d(static_cast<double>(vm.nx()),
                                                                       static_cast<double>(vm.ny()),
                                                                       static_cast<double>(vm.nz())));
  return detail::sceneFromVoxels(vm, path, extent, options, binary ? "octomap_bt" : "octomap_ot");
}

}  // namespace ompl_kino_ro::world
