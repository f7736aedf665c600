// The cell-list pair list equals a brute-force search, on random points and on a
// solver's particles (fluid, walls, mirror and periodic ghosts) after it has run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <omp.h>

#include "TestUtil.hpp"
#include "droplet_sph/core/CellGrid.hpp"

using namespace droplet_sph;

namespace {

// Symmetry on the left, periodic top/bottom, a no-slip wall on the right; a drop flying
// through all of them, re-sorted every 7 steps.
const char* kFlyingDrop = R"(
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

bool inSupport(const PairList& pl, const std::vector<Vec2>& r, size_t i, size_t k) {
  return (r[i] - r[pl.j[k]]).squaredNorm() < pl.support2;
}

// Row i's neighbours within the kernel support (the list may hold a skin beyond it).
std::vector<int32_t> row(const PairList& pl, const std::vector<Vec2>& r, size_t i) {
  std::vector<int32_t> v;
  for (uint32_t k = pl.start[i]; k < pl.start[i + 1]; ++k)
    if (inSupport(pl, r, i, k)) v.push_back(pl.j[k]);
  return v;
}

// n points uniform in the unit square (seeded), and the pair list of their first `rows` rows
// within `radius`, every candidate accepted.
std::vector<Vec2> randomPoints(unsigned seed, size_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> r(n);
  for (auto& p : r) p = Vec2(u(rng), u(rng));
  return r;
}

PairList pairsOf(const std::vector<Vec2>& r, size_t rows, const Kernel& k, double radius) {
  CellGrid grid;
  grid.build(r, Vec2(-0.01, -0.01), Vec2(1.01, 1.01), radius);
  PairListBuilder builder;
  PairList pl;
  builder.build(r, rows, grid, k, radius, [](size_t, int32_t) { return true; }, pl);
  return pl;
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
  builder.build(r, rows, grid, k, k.support(), [](size_t, int32_t) { return true; }, pl);
  const auto ref = bruteForceNeighbours(r, rows, k.support());
  size_t total = 0;
  for (size_t i = 0; i < rows; ++i) {
    ASSERT_EQ(row(pl, r, i), ref[i]) << "row " << i;
    total += ref[i].size();
  }
  EXPECT_GT(total, rows * 10);  // the check is not vacuous: ~27 neighbours each
  // Stored pair data are the kernel at the pair's distance.
  for (size_t i = 0; i < rows; i += 7)
    for (uint32_t k2 = pl.start[i]; k2 < pl.start[i + 1]; ++k2) {
    const double d = (r[i] - r[pl.j[k2]]).norm();
    EXPECT_NEAR(pl.W[k2], k.W(d), 1e-12 * k.W(0));
    EXPECT_NEAR(pl.Fr[k2], k.dWdr(d) / d, 1e-12 * std::abs(pl.Fr[k2]));
    }
}

TEST(CellList, SkinPairsAreAscendingAndWeighNothing) {
  // A radius 1.25 x the support: rows ascending (the canonical order), every pair within
  // the radius present, and those beyond the support with W = F/r = 0 exactly.
  const std::vector<Vec2> r = randomPoints(11, 2000);
  const Kernel k(KernelType::WendlandC2, 0.02);
  const double radius = 1.25 * k.support();
  const PairList pl = pairsOf(r, r.size(), k, radius);
  const auto ref = bruteForceNeighbours(r, r.size(), radius);
  size_t beyond = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    const std::vector<int32_t> all(pl.j.begin() + pl.start[i], pl.j.begin() + pl.start[i + 1]);
    ASSERT_EQ(all, ref[i]) << "row " << i;  // brute force gives ascending j too
    for (uint32_t n = pl.start[i]; n < pl.start[i + 1]; ++n) {
      if (inSupport(pl, r, i, n)) continue;
      ++beyond;
      ASSERT_EQ(pl.W[n], 0.0);
      ASSERT_EQ(pl.Fr[n], 0.0);
    }
  }
  EXPECT_GT(beyond, r.size());  // the skin holds pairs: ~0.56 of the support's count
}

TEST(CellList, RefreshEvaluatesRowsLongerThanItsBlock) {
  // PairList::refresh evaluates a row in blocks of 64 pairs: rows of ~90 pairs (several
  // blocks), every entry must be the kernel at the pair's distance (to round-off: the same
  // operations in another order of evaluation would still be within a few ulps), and the two
  // entries of a pair, (i, j) and (j, i), the same bits (each row evaluates its own: the
  // momentum's pairwise antisymmetry rests on it).
  const std::vector<Vec2> r = randomPoints(5, 2000);
  const Kernel k(KernelType::WendlandC2, 0.06);  // support 0.12: ~90 neighbours a row
  const PairList pl = pairsOf(r, r.size(), k, k.support());
  size_t longRows = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    longRows += pl.start[i + 1] - pl.start[i] > 64;
    for (uint32_t n = pl.start[i]; n < pl.start[i + 1]; ++n) {
      const double d = (r[i] - r[pl.j[n]]).norm();
      ASSERT_NEAR(pl.W[n], k.W(d), 1e-14 * k.W(0)) << "row " << i << " entry " << n;
      ASSERT_NEAR(pl.Fr[n], k.dWdr(d) / d, 1e-14 * std::abs(k.dWdr(d) / d)) << "row " << i << " entry " << n;
      const int32_t j = pl.j[n];
      const auto first = pl.j.begin() + pl.start[j], last = pl.j.begin() + pl.start[j + 1];
      const auto twin = std::lower_bound(first, last, static_cast<int32_t>(i));
      ASSERT_TRUE(twin != last && *twin == static_cast<int32_t>(i)) << "row " << j << " lacks " << i;
      const size_t m = twin - pl.j.begin();
      ASSERT_EQ(pl.W[n], pl.W[m]) << "pair " << i << ", " << j;
      ASSERT_EQ(pl.Fr[n], pl.Fr[m]) << "pair " << i << ", " << j;
    }
  }
  EXPECT_GT(longRows, r.size() / 2);  // the check is not vacuous: most rows span two blocks
}

TEST(CellList, RefreshGivesTheSameBitsForAnySplit) {
  // refresh(r, kernel, splitRow) divides rows [0, splitRow) and [splitRow, rows()) among the
  // threads separately (the solver: fluid rows, wall rows); the entries must not depend on it,
  // nor on the thread count: each is one row's own evaluation. Compared bit for bit.
  const std::vector<Vec2> r = randomPoints(7, 1500);
  const Kernel k(KernelType::QuinticSpline, 0.02);
  const int maxThreads = omp_get_max_threads();
  omp_set_num_threads(1);
  const PairList ref = pairsOf(r, 1000, k, 1.05 * k.support());
  ASSERT_GT(ref.pairs(), 10000u);
  for (int threads : {1, 2, 3})
    for (size_t split : {size_t(0), size_t(1), size_t(617), size_t(1000), size_t(5000)}) {
      omp_set_num_threads(threads);
      PairList pl = ref;
      std::fill(pl.W.begin(), pl.W.end(), -1.0);
      std::fill(pl.Fr.begin(), pl.Fr.end(), -1.0);
      pl.refresh(r, k, split);
      for (size_t n = 0; n < ref.pairs(); ++n) {
        ASSERT_EQ(pl.W[n], ref.W[n]) << threads << " threads, split " << split << ", entry " << n;
        ASSERT_EQ(pl.Fr[n], ref.Fr[n]) << threads << " threads, split " << split << ", entry " << n;
      }
    }
  omp_set_num_threads(maxThreads);
}

TEST(CellList, RefreshOfAnEmptyListDoesNothing) {
  // No rows (an empty start array): refresh must not read start[0] or any row.
  const Kernel k(KernelType::QuinticSpline, 0.01);
  PairList pl;
  pl.refresh({}, k);
  EXPECT_EQ(pl.pairs(), 0u);
  EXPECT_EQ(pl.rows(), 0u);
}

TEST(CellList, SolverPairsEqualBruteForceWithWallsAndGhosts) {
  // The flying drop after it has moved for a while: the lattice is disordered and the
  // particles were re-sorted.
  Solver s(loadSceneText(kFlyingDrop));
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
    ASSERT_EQ(row(pl, ps.r, i), ref) << "row " << i;
  }
}

}  // namespace

namespace {

// Runs `steps` steps at the given skin and returns the final state.
SolverState runWithSkin(const Scene& base, double skin, int steps) {
  Scene scene = base;
  scene.skin = skin;
  Solver s(scene);
  for (int i = 0; i < steps; ++i) s.step();
  return s.state();
}

void expectBitIdentical(const SolverState& a, const SolverState& b) {
  ASSERT_EQ(a.r.size(), b.r.size());
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.dt, b.dt);
  size_t differ = 0;
  for (size_t i = 0; i < a.r.size(); ++i)
    differ += a.r[i] != b.r[i] || a.v[i] != b.v[i] || a.a[i] != b.a[i] || a.id[i] != b.id[i];
  EXPECT_EQ(differ, 0u) << "particles whose state differs in any bit";
}

TEST(CellList, ResultsDoNotDependOnTheSkin) {
  // The skin only changes when the list is rebuilt, never the result (PairList): skin 0
  // (rebuilt every step) and skin 0.3 (rebuilt when used up or after a re-sort) must give the
  // same bits. Case 1: the corrected wetting model with surface tension, a symmetry plane and
  // walls (relax60 at 0.5/25). Case 2: a drop flying through periodic sides (wraps) past a
  // symmetry plane and a wall, re-sorted every 7 steps.
  const Scene wetting = loadSceneFile(test::sourcePath("config/scenes/relax60.yaml"), {{"resolution.dx", "0.5/25"}});
  const Scene flying = loadSceneText(kFlyingDrop);
  expectBitIdentical(runWithSkin(wetting, 0.0, 400), runWithSkin(wetting, 0.3, 400));
  expectBitIdentical(runWithSkin(flying, 0.0, 300), runWithSkin(flying, 0.3, 300));
}

}  // namespace
