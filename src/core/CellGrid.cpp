#include "droplet_sph/core/CellGrid.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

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

void PairList::findMirrors() {
  const long nRows = static_cast<long>(rows());
  mirror.resize(j.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (long i = 0; i < nRows; ++i)
    for (uint32_t k = start[i]; k < start[i + 1]; ++k) {
      const int32_t other = j[k];
      mirror[k] = -1;
      if (other >= nRows) continue;
      // Row `other` is ascending: look i up in it.
      const auto first = j.begin() + start[other], last = j.begin() + start[other + 1];
      const auto at = std::lower_bound(first, last, static_cast<int32_t>(i));
      if (at != last && *at == i) mirror[k] = static_cast<int32_t>(at - j.begin());
    }
}

void PairList::refresh(const std::vector<Vec2>& r, const Kernel& kernel) {
  support2 = kernel.support() * kernel.support();
  if (mirror.size() != j.size()) findMirrors();  // a list filled by hand
  const long nRows = static_cast<long>(rows());
  if (nRows == 0) return;  // no rows, no start[0] to read the entry count from
  const double norm = kernel.norm(), gradNorm = kernel.gradNorm(), invH = kernel.invH(), s2 = support2;
  const uint32_t* row0 = start.data();
  const int32_t* nb0 = j.data();
  const Vec2* pos0 = r.data();
  double* w0 = W.data();
  double* fr0 = Fr.data();
  const int32_t* mirror0 = mirror.data();
  kernel.withShape([&](auto shape) {
#pragma omp parallel
    {
      // Each thread one contiguous range of rows with an equal share of the entries (rows
      // differ in cost: a wall row sees only fluid). A pair's twin entry is in a row a few
      // cell rows on, which the same thread then mostly holds, and the force pass (static
      // over the fluid rows) reads each row on the thread that wrote it. Interleaved chunks
      // of rows had the threads writing and reading each other's cache lines: relax60 at
      // 0.5/65 on 2 threads spent 1.69 s in this phase to t = 0.15 then, 0.97 s now.
      const long nt = omp_get_num_threads(), tid = omp_get_thread_num();
      const uint64_t total = row0[nRows];
      auto rowAt = [&](long t) {
        return static_cast<long>(std::lower_bound(row0, row0 + nRows, static_cast<uint32_t>(total * t / nt)) - row0);
      };
      const long first = rowAt(tid), last = tid + 1 == nt ? nRows : rowAt(tid + 1);
      // A row in blocks: gather the pairs it evaluates, evaluate them in a loop without
      // branches or indirection (the compiler vectorises it), scatter the values to both
      // entries of each pair.
      constexpr int kBlock = 64;
      alignas(64) double d2b[kBlock], wb[kBlock], frb[kBlock];
      uint32_t kb[kBlock];
      // The thread's own copies of the pointers and constants: read through the shared
      // (captured) ones, the loop reloaded them after every store (12% of its time).
      const int32_t* __restrict nb = nb0;
      const int32_t* __restrict twin = mirror0;
      const Vec2* __restrict pos = pos0;
      double* __restrict wOut = w0;
      double* __restrict frOut = fr0;
      const double cn = norm, cg = gradNorm, ci = invH, cs2 = s2;
      for (long i = first; i < last; ++i) {
        const double xi = pos[i].x(), yi = pos[i].y();
        uint32_t k = row0[i];
        const uint32_t end = row0[i + 1];
        while (k < end) {
          int n = 0;
          for (; k < end && n < kBlock; ++k) {
            if (twin[k] >= 0 && nb[k] < i) continue;  // the row of nb[k] (< i) writes this entry
            const double ddx = xi - pos[nb[k]].x(), ddy = yi - pos[nb[k]].y();
            d2b[n] = ddx * ddx + ddy * ddy;
            kb[n++] = k;
          }
          for (int t = 0; t < n; ++t) {
            const double d2 = d2b[t], d = std::sqrt(d2);
            double w, dw;
            shape(d * ci, w, dw);
            // The shape is 0 beyond the support anyway; the mask makes "in the support" mean
            // exactly |r_ij|^2 < support2.
            const double in = d2 < cs2 ? 1.0 : 0.0;
            wb[t] = in * (cn * w);
            frb[t] = in * (cg * dw / d);
          }
          for (int t = 0; t < n; ++t) {
            const uint32_t e = kb[t];
            const int32_t m = twin[e];
            wOut[e] = wb[t], frOut[e] = frb[t];
            if (m >= 0) wOut[m] = wb[t], frOut[m] = frb[t];
          }
        }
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
