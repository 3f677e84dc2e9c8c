// PCD v0.7 point clouds (PCL's format): header lines up to "DATA ascii|binary", then the points.
// Fields x, y, z must be single floats (TYPE F, SIZE 4 or 8, COUNT 1); other fields are skipped.
// "binary" records are packed field by field (sum of SIZE x COUNT bytes), little-endian.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "map_scene.h"

namespace ompl_kino_ro::scenes {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

struct PcdLayout {
  bool binary = false;
  std::size_t data_offset = 0;
  std::uint64_t points = 0;
  std::size_t record_bytes = 0;       // binary
  std::size_t values = 0;             // ascii values per line
  std::size_t offset[3] = {0, 0, 0};  // x, y, z: byte offset (binary) or value index (ascii)
  std::size_t size[3] = {4, 4, 4};
};

PcdLayout parseHeader(const std::vector<char>& buf, const std::string& path) {
  std::vector<std::string> fields, types;
  std::vector<long> sizes, counts;
  double width = -1, height = 1, points = -1;
  std::size_t pos = 0;
  for (int lines = 0;; ++lines) {
    if (pos >= buf.size()) fail(path, "truncated header (no DATA line)");
    if (lines > 1000) fail(path, "header too long (no DATA line)");
    const void* nl = std::memchr(buf.data() + pos, '\n', buf.size() - pos);
    const std::size_t end = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - buf.data()) : buf.size();
    std::string line(buf.data() + pos, end - pos);
    pos = nl ? end + 1 : end;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key, tok;
    ls >> key;
    auto numbers = [&](std::vector<long>& out) {
      while (ls >> tok) {
        char* e = nullptr;
        const long v = std::strtol(tok.c_str(), &e, 10);
        if (*e != '\0' || v <= 0 || v > 1'000'000) fail(path, "invalid " + key + " entry '" + tok + "'");
        out.push_back(v);
      }
    };
    auto scalar = [&](double& out) {
      if (!(ls >> out) || !(out >= 0) || out > 1e12 || out != std::floor(out)) fail(path, "invalid " + key);
    };
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS") {
      while (ls >> tok) fields.push_back(tok);
    } else if (key == "SIZE") {
      numbers(sizes);
    } else if (key == "TYPE") {
      while (ls >> tok) types.push_back(tok);
    } else if (key == "COUNT") {
      numbers(counts);
    } else if (key == "WIDTH") {
      scalar(width);
    } else if (key == "HEIGHT") {
      scalar(height);
    } else if (key == "POINTS") {
      scalar(points);
    } else if (key == "DATA") {
      ls >> tok;
      PcdLayout L;
      if (tok == "binary_compressed")
        fail(path, "DATA binary_compressed is not supported (save the cloud as binary or ascii)");
      if (tok != "ascii" && tok != "binary") fail(path, "unknown DATA format '" + tok + "' (ascii or binary)");
      L.binary = tok == "binary";
      L.data_offset = pos;
      if (fields.empty()) fail(path, "header has no FIELDS line");
      if (counts.empty()) counts.assign(fields.size(), 1);
      if (sizes.size() != fields.size() || types.size() != fields.size() || counts.size() != fields.size())
        fail(path, "FIELDS, SIZE, TYPE and COUNT disagree in length");
      if (width < 0 && points < 0) fail(path, "header has neither WIDTH nor POINTS");
      if (points < 0) points = width * height;
      if (width >= 0 && std::abs(width * height - points) > 0.5) fail(path, "POINTS differs from WIDTH x HEIGHT");
      if (points > 1e9) fail(path, "absurd cloud: more than 1e9 points");
      L.points = static_cast<std::uint64_t>(points);
      bool found[3] = {false, false, false};
      std::size_t bytes = 0, values = 0;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        for (int a = 0; a < 3; ++a)
          if (fields[i] == std::string(1, "xyz"[a])) {
            if (types[i] != "F" || (sizes[i] != 4 && sizes[i] != 8) || counts[i] != 1)
              fail(path, "field " + fields[i] + " must be TYPE F, SIZE 4 or 8, COUNT 1");
            found[a] = true;
            L.offset[a] = L.binary ? bytes : values;
            L.size[a] = static_cast<std::size_t>(sizes[i]);
          }
        bytes += static_cast<std::size_t>(sizes[i] * counts[i]);
        values += static_cast<std::size_t>(counts[i]);
      }
      if (!found[0] || !found[1] || !found[2]) fail(path, "the cloud has no x, y and z fields");
      L.record_bytes = bytes;
      L.values = values;
      return L;
    } else {
      fail(path, "unknown header line '" + key + "'");
    }
  }
}

// Calls f(p) for every finite point; throws on truncated or malformed data.
template <typename F>
void forEachPoint(const std::vector<char>& buf, const PcdLayout& L, const std::string& path, F&& f) {
  if (L.binary) {
    const std::size_t avail = buf.size() - L.data_offset;
    if (avail / L.record_bytes < L.points) {
      std::ostringstream m;
      m << "truncated: " << L.points << " points declared, the data holds " << avail / L.record_bytes;
      fail(path, m.str());
    }
    const char* rec = buf.data() + L.data_offset;
    for (std::uint64_t n = 0; n < L.points; ++n, rec += L.record_bytes) {
      Eigen::Vector3d p;
      for (int a = 0; a < 3; ++a) {
        if (L.size[a] == 4) {
          float v;
          std::memcpy(&v, rec + L.offset[a], 4);
          p[a] = v;
        } else {
          std::memcpy(&p[a], rec + L.offset[a], 8);
        }
      }
      if (p.allFinite()) f(p);
    }
    return;
  }
  // ascii: one point per non-empty line, L.values numbers each ("nan" allowed).
  std::size_t pos = L.data_offset;
  std::uint64_t n = 0;
  std::string line;
  while (n < L.points) {
    if (pos >= buf.size()) {
      std::ostringstream m;
      m << "truncated: " << L.points << " points declared, the data holds " << n;
      fail(path, m.str());
    }
    const void* nl = std::memchr(buf.data() + pos, '\n', buf.size() - pos);
    const std::size_t end = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - buf.data()) : buf.size();
    line.assign(buf.data() + pos, end - pos);
    pos = nl ? end + 1 : end;
    const char* c = line.c_str();
    while (*c == ' ' || *c == '\t' || *c == '\r') ++c;
    if (*c == '\0') continue;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t v = 0; v < L.values; ++v) {
      char* e = nullptr;
      const double x = std::strtod(c, &e);
      if (e == c) {
        std::ostringstream m;
        m << "malformed point " << n << ": expected " << L.values << " numbers";
        fail(path, m.str());
      }
      for (int a = 0; a < 3; ++a)
        if (L.offset[a] == v) p[a] = x;
      c = e;
    }
    ++n;
    if (p.allFinite()) f(p);
  }
}

}  // namespace

Scene loadPcd(const std::string& path, const MapLoadOptions& options) {
  const double res = options.pcd_resolution;
  if (!std::isfinite(res) || res < 1e-3 || res > 1e3) fail(path, "PCD voxel size must be in [0.001, 1000] m");
  const std::vector<char> buf = detail::readWholeFile(path);
  const PcdLayout L = parseHeader(buf, path);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::uint64_t finite = 0;
  forEachPoint(buf, L, path, [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    ++finite;
  });
  if (finite == 0) fail(path, "the cloud has no finite points");
  // Voxels floor(p / res): the cube [i res, (i + 1) res) holds p.
  const detail::VoxelRange r = detail::voxelRange(lo, hi + Eigen::Vector3d::Constant(1e-9 * res), res, path);
  const Eigen::Vector3d origin =
      res * Eigen::Vector3d(static_cast<double>(r.lo[0]), static_cast<double>(r.lo[1]), static_cast<double>(r.lo[2]));
  collision::VoxelMap vm(origin, res, r.hi[0] - r.lo[0] + 1, r.hi[1] - r.lo[1] + 1, r.hi[2] - r.lo[2] + 1);
  forEachPoint(buf, L, path, [&](const Eigen::Vector3d& p) {
    const long i = static_cast<long>(std::floor(p.x() / res)) - r.lo[0],
               j = static_cast<long>(std::floor(p.y() / res)) - r.lo[1],
               k = static_cast<long>(std::floor(p.z() / res)) - r.lo[2];
    if (i >= 0 && j >= 0 && k >= 0 && i < vm.nx() && j < vm.ny() && k < vm.nz()) vm.set(i, j, k);
  });
  const collision::Bounds extent{
      origin, origin + res * Eigen::Vector3d(static_cast<double>(vm.nx()), static_cast<double>(vm.ny()),
                                             static_cast<double>(vm.nz()))};
  return detail::sceneFromVoxels(vm, path, extent, options, "pcd");
}

}  // namespace ompl_kino_ro::scenes
