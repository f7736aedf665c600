#include "droplet_sph/core/CellGrid.hpp"

#include <algorithm>
#include <cmath>

namespace droplet_sph {

void CellGrid::setBox(const Vec2& lo, const Vec2& hi, double cellSize) {
  lo_ = lo;
  inv_ = 1.0 / cellSize;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) * inv_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) * inv_)));
}

void CellGrid::build(const std::vector<Vec2>& r, const Vec2& lo, const Vec2& hi, double cellSize) {
  setBox(lo, hi, cellSize);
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

void PairList::refresh(const std::vector<Vec2>& r, const Kernel& kernel, size_t splitRow) {
  support2 = kernel.support() * kernel.support();
  const long nRows = static_cast<long>(rows()), split = static_cast<long>(std::min(splitRow, rows()));
  const double norm = kernel.norm(), gradNorm = kernel.gradNorm(), invH = kernel.invH(), s2 = support2;
  const uint32_t* row0 = start.data();
  const int32_t* nb0 = j.data();
  const Vec2* pos0 = r.data();
  double* w0 = W.data();
  double* fr0 = Fr.data();
  kernel.withShape([&](auto shape) {
#pragma omp parallel
    {
      // The thread's own copies of the pointers and constants: read through the shared
      // (captured) ones, the loop reloaded them after every store (12% of its time).
      const int32_t* __restrict nb = nb0;
      const Vec2* __restrict pos = pos0;
      double* __restrict wOut = w0;
      double* __restrict frOut = fr0;
      const double cn = norm, cg = gradNorm, ci = invH, cs2 = s2;
      // A row in blocks: gather the squared distances, then evaluate them in a loop without
      // branches or indirection (the compiler vectorises it).
      auto evaluateRow = [&](long i) {
        constexpr uint32_t kBlock = 64;
        alignas(64) double d2b[kBlock];
        const double xi = pos[i].x(), yi = pos[i].y();
        for (uint32_t k0 = row0[i], end = row0[i + 1]; k0 < end; k0 += kBlock) {
          const int n = static_cast<int>(std::min(kBlock, end - k0));
          const int32_t* nbk = nb + k0;
          double* wk = wOut + k0;
          double* frk = frOut + k0;
          for (int t = 0; t < n; ++t) {
            const double ddx = xi - pos[nbk[t]].x(), ddy = yi - pos[nbk[t]].y();
            d2b[t] = ddx * ddx + ddy * ddy;
          }
          for (int t = 0; t < n; ++t) {
            const double d2 = d2b[t], d = std::sqrt(d2);
            double w, dw;
            shape(d * ci, w, dw);
            // The shape is 0 beyond the support anyway; the mask makes "in the support" mean
            // exactly |r_ij|^2 < support2.
            const double in = d2 < cs2 ? 1.0 : 0.0;
            wk[t] = in * (cn * w);
            frk[t] = in * (cg * dw / d);
          }
        }
      };
      // Each group of rows split as a static loop over it splits it: the density and force
      // passes over the fluid rows and the wall extrapolation over the wall rows, which read
      // these entries, are static loops too, and each thread then reads the cache lines it
      // wrote (the two-phase stress pass too where it has no wall rows). Any other split
      // cost: the same split taken in turn by whichever thread was free made relax60's
      // neighbour phase 1.3x longer on 2 threads (the lines moving between the cores). Each thread writes its own
      // rows' entries only: a pair that both its particles' rows hold is evaluated twice
      // (the same bits either way round), which cost no more than evaluating it once and
      // writing the other row's entry too (that wrote into the other thread's cache lines
      // and needed each entry's twin, found at every build).
#pragma omp for schedule(static) nowait
      for (long i = 0; i < split; ++i) evaluateRow(i);
#pragma omp for schedule(static) nowait
      for (long i = split; i < nRows; ++i) evaluateRow(i);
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
