// The cell-list pair list equals a brute-force search, on random points and on a
// solver's particles (fluid, walls, mirror and periodic ghosts) after it has run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "TestUtil.hpp"
#include "droplet_sph/core/CellGrid.hpp"

using namespace droplet_sph;

namespace {

std::vector<int32_t> row(const PairList& pl, size_t i) {
  std::vector<int32_t> v(pl.j.begin() + pl.start[i], pl.j.begin() + pl.start[i + 1]);
  std::sort(v.begin(), v.end());
  return v;
}

TEST(CellList, EqualsBruteForceOnRandomPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> r(3000);
  for (auto& p : r) p = Vec2(u(rng), 0.6 * u(rng));
  const Kernel k(KernelType::QuinticSpline, 0.012);
  CellGrid grid;
  grid.build(r, Vec2(-0.01, -0.01), Vec2(1.01, 0.61), k.support());
  PairListBuilder builder;
  PairList pl;
  const size_t rows = 2500;  // rows are a prefix, candidates are all points
  builder.build(r, rows, grid, k, [](size_t, int32_t) { return true; }, pl);
  const auto ref = bruteForceNeighbours(r, rows, k.support());
  size_t total = 0;
  for (size_t i = 0; i < rows; ++i) {
    ASSERT_EQ(row(pl, i), ref[i]) << "row " << i;
    total += ref[i].size();
  }
  EXPECT_GT(total, rows * 10);  // the check is not vacuous: ~27 neighbours each
  // Stored pair data are the kernel at the pair's distance.
  for (size_t k2 = 0; k2 < pl.pairs(); k2 += 97) {
    const double d = std::hypot(pl.dx[k2], pl.dy[k2]);
    // hypot and the builder's sqrt may differ in the last bit of d.
    EXPECT_NEAR(pl.W[k2], k.W(d), 1e-12 * k.W(0));
    EXPECT_NEAR(pl.Fr[k2], k.dWdr(d) / d, 1e-12 * std::abs(pl.Fr[k2]));
  }
}

TEST(CellList, SolverPairsEqualBruteForceWithWallsAndGhosts) {
  // Symmetry on the left, periodic top/bottom, a no-slip wall on the right; a drop that
  // has moved for a while so the lattice is disordered and particles were re-sorted.
  const std::string yaml = R"(
name: neighbours
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/25, kernel: wendland_c2, h_over_dx: 1.3, sort_interval: 7}
boundaries: {left: symmetry, right: no_slip, bottom: periodic, top: periodic}
phases:
  liquid: {rho0: 1, mu: 0.01, c0: 10}
  gas: {rho0: 0.5, mu: 0.01, c0: 10}
fill: gas
bodies: [{shape: circle, phase: liquid, center: [0.1, 0.25], radius: 0.12, velocity: [0.5, 0.8]}]
time: {dt: adaptive, end: 1}
)";
  Solver s(loadSceneText(yaml));
  test::runTo(s, 0.05);
  const ParticleSet& ps = s.particles();
  ASSERT_GT(ps.nGhost, 0u);
  ASSERT_GT(ps.nWall, 0u);
  const PairList& pl = s.pairs();
  const double rc = s.kernel().support();
  for (size_t i = 0; i < ps.nFluid + ps.nWall; ++i) {
    std::vector<int32_t> ref;
    for (size_t j = 0; j < ps.size(); ++j) {
      if (j == i || (ps.isWall(i) && ps.isWall(j))) continue;
      if ((ps.r[i] - ps.r[j]).squaredNorm() < rc * rc) ref.push_back(static_cast<int32_t>(j));
    }
    ASSERT_EQ(row(pl, i), ref) << "row " << i;
  }
}

}  // namespace
