// Template implementation of PairListBuilder::build (included by CellGrid.hpp).
#pragma once
#include <omp.h>

#include <algorithm>

namespace droplet_sph {

template <class Accept>
void PairListBuilder::build(const std::vector<Vec2>& r, size_t nRows, const CellGrid& grid,
                            const Kernel& kernel, double radius, Accept&& accept, PairList& out,
                            size_t splitRow) {
  const int nThreads = omp_get_max_threads();
  if (static_cast<int>(buffers_.size()) < nThreads) buffers_.resize(nThreads);
  counts_.assign(nRows, 0);
  const double radius2 = radius * radius;
  std::vector<size_t> rowBegin(nThreads + 1);
  for (int t = 0; t <= nThreads; ++t) rowBegin[t] = nRows * t / nThreads;

#pragma omp parallel num_threads(nThreads)
  {
    const int t = omp_get_thread_num();
    std::vector<int32_t>& b = buffers_[t].j;
    b.clear();
    for (size_t i = rowBegin[t]; i < rowBegin[t + 1]; ++i) {
      const Vec2 ri = r[i];
      const size_t first = b.size();
      grid.forEachCandidate(ri, [&](int32_t j) {
        if (static_cast<size_t>(j) == i) return;
        const double ddx = ri.x() - r[j].x(), ddy = ri.y() - r[j].y();
        if (ddx * ddx + ddy * ddy < radius2 && accept(i, j)) b.push_back(j);
      });
      std::sort(b.begin() + first, b.end());  // the canonical order (see PairList)
      counts_[i] = static_cast<uint32_t>(b.size() - first);
    }
  }
  out.start.resize(nRows + 1);
  out.start[0] = 0;
  for (size_t i = 0; i < nRows; ++i) out.start[i + 1] = out.start[i] + counts_[i];
  const size_t total = out.start[nRows];
  out.j.resize(total);
  out.W.resize(total);
  out.Fr.resize(total);
#pragma omp parallel num_threads(nThreads)
  {
    const int t = omp_get_thread_num();
    const std::vector<int32_t>& b = buffers_[t].j;
    std::copy(b.begin(), b.end(), out.j.begin() + out.start[rowBegin[t]]);
  }
  out.refresh(r, kernel, splitRow);
}

}  // namespace droplet_sph
