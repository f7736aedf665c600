// The frames the recorder and the node take of a run: every particle, or for display a
// decimated subset (the node's ~max_cloud_points).
#include <gtest/gtest.h>

#include "droplet_sph/core/Recorder.hpp"
#include "TestUtil.hpp"

using namespace droplet_sph;

TEST(Frames, DecimatedFrameTakesEveryKthParticleAndCoversTheDomain) {
  const Scene scene = loadSceneFile(test::sourcePath("config/scenes/relax60.yaml"));
  const Solver solver(scene);
  const ParticleSet& ps = solver.particles();
  const size_t n = ps.nFluid + ps.nWall;
  const Frame all = makeFrame(solver), none = makeFrame(solver, n);
  ASSERT_EQ(all.x.size(), n);
  EXPECT_EQ(none.x, all.x);  // at the limit: all of them
  const size_t limit = 1000, k = (n + limit - 1) / limit;
  const Frame few = makeFrame(solver, limit);
  ASSERT_LE(few.x.size(), limit);
  ASSERT_EQ(few.x.size(), (n + k - 1) / k);
  for (size_t j = 0; j < few.x.size(); ++j) {
    EXPECT_EQ(few.x[j], all.x[j * k]);
    EXPECT_EQ(few.id[j], all.id[j * k]);
    EXPECT_EQ(few.phase[j], all.phase[j * k]);
  }
  // The fluid is sorted by cell: the subset's liquid spans the drop (its extent within
  // k dx of the whole liquid's on each side).
  double lo = 1e9, hi = -1e9, fewLo = 1e9, fewHi = -1e9;
  for (size_t i = 0; i < n; ++i)
    if (all.phase[i] == kLiquid) lo = std::min(lo, all.x[i]), hi = std::max(hi, all.x[i]);
  for (size_t j = 0; j < few.x.size(); ++j)
    if (few.phase[j] == kLiquid) fewLo = std::min(fewLo, few.x[j]), fewHi = std::max(fewHi, few.x[j]);
  EXPECT_LT(fewLo - lo, k * scene.dx);
  EXPECT_LT(hi - fewHi, k * scene.dx);
}
