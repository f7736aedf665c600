// Cell-list neighbour search (cell size = the search radius) and the pair list.
#pragma once
#include <cstdint>
#include <vector>

#include "droplet_sph/core/Kernels.hpp"
#include "droplet_sph/core/Types.hpp"

namespace droplet_sph {

// Uniform grid over a box; particles binned with a counting sort.
class CellGrid {
public:
  void build(const std::vector<Vec2>& r, const Vec2& lo, const Vec2& hi, double cellSize);
  // Only the geometry (for cellOf), no particles binned.
  void setBox(const Vec2& lo, const Vec2& hi, double cellSize);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int cellOf(const Vec2& p) const;
  // Calls f(j) for every particle j in the 3x3 cells around p.
  template <class F>
  void forEachCandidate(const Vec2& p, F&& f) const {
    const int cx = cellX(p.x()), cy = cellY(p.y());
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny_ - 1); ++y) {
      const int row = y * nx_;
      const int c0 = row + std::max(cx - 1, 0), c1 = row + std::min(cx + 1, nx_ - 1);
      for (uint32_t k = start_[c0]; k < start_[c1 + 1]; ++k) f(static_cast<int32_t>(sorted_[k]));
    }
  }

private:
  int cellX(double x) const { return std::min(std::max(static_cast<int>((x - lo_.x()) * inv_), 0), nx_ - 1); }
  int cellY(double y) const { return std::min(std::max(static_cast<int>((y - lo_.y()) * inv_), 0), ny_ - 1); }

  Vec2 lo_ = Vec2::Zero();
  double inv_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<uint32_t> start_;   // [nx*ny + 1]
  std::vector<uint32_t> sorted_;  // particle indices ordered by cell
  std::vector<int32_t> cellOfParticle_;
};

// Pairs (i, j) with r_ij < radius at the time of the build, for i in [0, nRows), in CSR
// form, each row's j ascending. The radius is the kernel support plus a skin, so the list
// stays valid while no particle has moved more than half the skin; refresh() recomputes
// the kernel of every pair from the current positions: W(r_ij) and F/r = (dW/dr)/r_ij, both
// exactly 0 beyond the support (r_i - r_j the passes take from the positions themselves:
// cheaper than storing it). Such a pair adds exactly nothing to any sum, and the rows' order
// does not depend on when the list was built: a run gives the same bits whether it rebuilds
// every step or only when the skin is used up. The two entries of a pair, (i, j) and (j, i),
// hold the same bits (r_ij^2 is exact either way round, and each row evaluates its own), on
// which the pairwise antisymmetry of the momentum equation rests.
struct PairList {
  std::vector<uint32_t> start;  // [nRows + 1]
  std::vector<int32_t> j;
  std::vector<double> W, Fr;
  double support2 = 0.0;  // kernel support squared
  size_t rows() const { return start.empty() ? 0 : start.size() - 1; }
  size_t pairs() const { return j.size(); }
  // Rows [0, splitRow) and [splitRow, rows()) are each divided among the threads as a static
  // OpenMP loop over them divides them (the solver's fluid rows and wall rows; a splitRow
  // past the last row: one range). Any split gives the same bits.
  void refresh(const std::vector<Vec2>& r, const Kernel& kernel, size_t splitRow = 0);
};

// Builds the pair list for rows [0, nRows) with the given radius (>= the kernel support),
// then refreshes it (splitRow: see PairList::refresh). `accept(i, j)` filters candidates
// (j != i is always required). OpenMP over rows; each thread gathers into its own buffer.
class PairListBuilder {
public:
  template <class Accept>
  void build(const std::vector<Vec2>& r, size_t nRows, const CellGrid& grid, const Kernel& kernel,
             double radius, Accept&& accept, PairList& out, size_t splitRow = 0);

private:
  // One per thread; aligned to a cache line so that the threads' push_backs do not false-share.
  struct alignas(64) Buffer {
    std::vector<int32_t> j;
  };
  std::vector<Buffer> buffers_;
  std::vector<uint32_t> counts_;
};

// Reference: all pairs by brute force (for tests).
std::vector<std::vector<int32_t>> bruteForceNeighbours(const std::vector<Vec2>& r, size_t nRows,
                                                       double radius);

}  // namespace droplet_sph

#include "droplet_sph/core/CellGrid_impl.hpp"
