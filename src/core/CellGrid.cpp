#include "droplet_sph/core/CellGrid.hpp"

#include <cmath>

namespace droplet_sph {

void CellGrid::build(const std::vector<Vec2>& r, const Vec2& lo, const Vec2& hi, double cellSize) {
  lo_ = lo;
  inv_ = 1.0 / cellSize;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) * inv_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) * inv_)));
  const size_t nCells = static_cast<size_t>(nx_) * ny_;
  start_.assign(nCells + 1, 0);
  cellOfParticle_.resize(r.size());
  for (size_t i = 0; i < r.size(); ++i) {
    const int c = cellOf(r[i]);
    cellOfParticle_[i] = c;
    ++start_[c + 1];
  }
  for (size_t c = 0; c < nCells; ++c) start_[c + 1] += start_[c];
  sorted_.resize(r.size());
  std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
  for (size_t i = 0; i < r.size(); ++i) sorted_[fill[cellOfParticle_[i]]++] = static_cast<uint32_t>(i);
}

int CellGrid::cellOf(const Vec2& p) const { return cellY(p.y()) * nx_ + cellX(p.x()); }

void PairList::refresh(const std::vector<Vec2>& r, const Kernel& kernel) {
  support2 = kernel.support() * kernel.support();
  const long nRows = static_cast<long>(rows());
  const double norm = kernel.norm(), gradNorm = kernel.gradNorm(), invH = kernel.invH(), s2 = support2;
  // Raw pointers, so that the loop keeps them in registers (the vectors' members would be
  // reloaded after every store).
  const uint32_t* __restrict row = start.data();
  const int32_t* __restrict nb = j.data();
  const Vec2* __restrict pos = r.data();
  double* __restrict wOut = W.data();
  double* __restrict frOut = Fr.data();
  kernel.withShape([&](auto shape) {
    // Dynamic: rows differ in cost (wall rows see only fluid), and a static split of the
    // cell-sorted rows gives one thread the drop and the other the gas (measured: 1.1x
    // instead of 1.8x on two threads).
#pragma omp parallel for schedule(dynamic, 128)
    for (long i = 0; i < nRows; ++i) {
      const double xi = pos[i].x(), yi = pos[i].y();
      for (uint32_t k = row[i]; k < row[i + 1]; ++k) {
        const double ddx = xi - pos[nb[k]].x(), ddy = yi - pos[nb[k]].y();
        const double d2 = ddx * ddx + ddy * ddy;
        // The shape is 0 beyond the support anyway; the explicit test makes "in the support"
        // mean exactly |r_ij|^2 < support2.
        const double d = std::sqrt(d2);
        double w, dw;
        shape(d * invH, w, dw);
        const bool in = d2 < s2;
        wOut[k] = in ? norm * w : 0.0;
        frOut[k] = in ? gradNorm * dw / d : 0.0;
      }
    }
  });
}

std::vector<std::vector<int32_t>> bruteForceNeighbours(const std::vector<Vec2>& r, size_t nRows,
                                                       double radius) {
  std::vector<std::vector<int32_t>> out(nRows);
  for (size_t i = 0; i < nRows; ++i)
    for (size_t j = 0; j < r.size(); ++j)
      if (j != i && (r[i] - r[j]).squaredNorm() < radius * radius) out[i].push_back(static_cast<int32_t>(j));
  return out;
}

}  // namespace droplet_sph
