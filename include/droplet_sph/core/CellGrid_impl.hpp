// Template implementation of PairListBuilder::build (included by CellGrid.hpp).
#pragma once
#include <omp.h>

#include <algorithm>
#include <cmath>

namespace droplet_sph {

template <class Accept>
void PairListBuilder::build(const std::vector<Vec2>& r, size_t nRows, const CellGrid& grid,
                            const Kernel& kernel, Accept&& accept, PairList& out) {
  const int nThreads = omp_get_max_threads();
  if (static_cast<int>(buffers_.size()) < nThreads) buffers_.resize(nThreads);
  counts_.assign(nRows, 0);
  const double support2 = kernel.support() * kernel.support();
  std::vector<size_t> rowBegin(nThreads + 1);
  for (int t = 0; t <= nThreads; ++t) rowBegin[t] = nRows * t / nThreads;

#pragma omp parallel num_threads(nThreads)
  {
    const int t = omp_get_thread_num();
    Buffer& b = buffers_[t];
    b.clear();
    for (size_t i = rowBegin[t]; i < rowBegin[t + 1]; ++i) {
      const Vec2 ri = r[i];
      uint32_t count = 0;
      grid.forEachCandidate(ri, [&](int32_t j) {
        if (static_cast<size_t>(j) == i) return;
        const double ddx = ri.x() - r[j].x(), ddy = ri.y() - r[j].y();
        const double d2 = ddx * ddx + ddy * ddy;
        if (d2 >= support2 || !accept(i, j)) return;
        const double d = std::sqrt(d2);
        b.j.push_back(j);
        b.W.push_back(kernel.W(d));
        b.Fr.push_back(kernel.dWdr(d) / d);
        b.dx.push_back(ddx);
        b.dy.push_back(ddy);
        ++count;
      });
      counts_[i] = count;
    }
  }
  out.start.resize(nRows + 1);
  out.start[0] = 0;
  for (size_t i = 0; i < nRows; ++i) out.start[i + 1] = out.start[i] + counts_[i];
  const size_t total = out.start[nRows];
  out.j.resize(total);
  out.W.resize(total);
  out.Fr.resize(total);
  out.dx.resize(total);
  out.dy.resize(total);
#pragma omp parallel num_threads(nThreads)
  {
    const int t = omp_get_thread_num();
    const Buffer& b = buffers_[t];
    const size_t at = out.start[rowBegin[t]];
    std::copy(b.j.begin(), b.j.end(), out.j.begin() + at);
    std::copy(b.W.begin(), b.W.end(), out.W.begin() + at);
    std::copy(b.Fr.begin(), b.Fr.end(), out.Fr.begin() + at);
    std::copy(b.dx.begin(), b.dx.end(), out.dx.begin() + at);
    std::copy(b.dy.begin(), b.dy.end(), out.dy.begin() + at);
  }
}

}  // namespace droplet_sph
