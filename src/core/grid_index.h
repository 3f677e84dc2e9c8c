#pragma once
// Internal: the linear index of a cell (x, y, z) of a dense nx × ny × nz grid, x fastest
// ((z·ny + y)·nx + x), and its inverse. One definition for every grid the library searches or
// fills (the local A* lattice, the guide grid, the cave generator's voxel search). `Index` is the
// integer type of the caller's arrays (32-bit where the grid is small and the search hot).

namespace ompl_kino_ro::core {

template <class Index>
class GridIndex {
 public:
  GridIndex(Index nx, Index ny, Index nz) : nx_(nx), ny_(ny), nz_(nz) {}

  Index nx() const { return nx_; }
  Index ny() const { return ny_; }
  Index nz() const { return nz_; }
  Index size() const { return nx_ * ny_ * nz_; }
  bool contains(Index x, Index y, Index z) const { return x >= 0 && y >= 0 && z >= 0 && x < nx_ && y < ny_ && z < nz_; }
  Index index(Index x, Index y, Index z) const { return (z * ny_ + y) * nx_ + x; }
  /// The cell of linear index i.
  void cell(Index i, Index& x, Index& y, Index& z) const {
    x = i % nx_;
    y = (i / nx_) % ny_;
    z = i / (nx_ * ny_);
  }

 private:
  Index nx_, ny_, nz_;
};

}  // namespace ompl_kino_ro::core
