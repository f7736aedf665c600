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
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nRows; ++i) {
    const Vec2 ri = r[i];
    for (uint32_t k = start[i]; k < start[i + 1]; ++k) {
      const double ddx = ri.x() - r[j[k]].x(), ddy = ri.y() - r[j[k]].y();
      const double d2 = ddx * ddx + ddy * ddy;
      dx[k] = ddx;
      dy[k] = ddy;
      if (d2 < support2) {
        const double d = std::sqrt(d2);
        W[k] = kernel.W(d);
        Fr[k] = kernel.dWdr(d) / d;
      } else {
        W[k] = 0.0;
        Fr[k] = 0.0;
      }
    }
  }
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
