// gas: none, the free-surface liquid: the scene key, the band of the lattice's flat surface,
// a flat surface at rest, the contact lines at the end of the first layer, the restart state.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "TestUtil.hpp"
#include "droplet_sph/core/Checkpoint.hpp"
#include "droplet_sph/core/SurfaceTension.hpp"

using namespace droplet_sph;

namespace {

Scene relax60(const Overrides& extra = {}) {
  Overrides o{{"gas", "none"}, {"resolution.dx", "0.5/30"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return loadSceneFile(test::sourcePath("config/scenes/relax60.yaml"), o);
}

TEST(FreeSurface, GasNoneEmptiesTheGasRegionAndDropsTheBackground) {
  const Scene two = loadSceneFile(test::sourcePath("config/scenes/relax60.yaml"), {{"resolution.dx", "0.5/30"}});
  const Scene one = relax60();
  EXPECT_FALSE(two.freeSurface);
  EXPECT_TRUE(one.freeSurface);
  EXPECT_EQ(two.fillPhase, kGas);
  EXPECT_EQ(one.fillPhase, -1);  // fill: gas -> nothing
  EXPECT_FALSE(one.phases[kGas].present);
  EXPECT_EQ(one.phases[kLiquid].background, 0.0);  // the outside is at p = 0
  EXPECT_EQ(one.liquidBackgroundDropped, 100.0);
  EXPECT_NE(backgroundNote(one).find("not used"), std::string::npos);
  // The same drop, without the gas's particles.
  Solver s2(two), s1(one);
  size_t liquid2 = 0;
  for (size_t i = 0; i < s2.particles().nFluid; ++i) liquid2 += s2.particles().phase[i] == kLiquid;
  EXPECT_EQ(s1.particles().nFluid, liquid2);
  for (size_t i = 0; i < s1.particles().nFluid; ++i) ASSERT_EQ(s1.particles().phase[i], kLiquid);
}

TEST(FreeSurface, AGasBodyIsAHoleAndTheErrorsNameTheKey) {
  const std::string yaml = R"(
name: holes
domain: {xmin: 0, xmax: 1, ymin: 0, ymax: 1}
resolution: {dx: 0.05}
boundaries: {left: no_slip, right: no_slip, bottom: no_slip, top: no_slip}
gas: none
phases:
  liquid: {rho0: 1, mu: 0.1, c0: 10}
fill: liquid
bodies:
  - {shape: circle, phase: gas, center: [0.5, 0.5], radius: 0.2}
surface_tension: {alpha: 1}
time: {dt: adaptive, end: 0.1}
)";
  const Scene s = loadSceneText(yaml);  // no phases.gas needed: the bubble is a hole
  Solver solver(s);
  for (size_t i = 0; i < solver.particles().nFluid; ++i)
    EXPECT_GE((solver.particles().r[i] - Vec2(0.5, 0.5)).norm(), 0.2);
  auto fails = [&](const Overrides& o, const std::string& key) {
    try {
      loadSceneText(yaml, o);
      ADD_FAILURE() << "no error for " << key;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  fails({{"gas", "air"}}, "gas");
  fails({{"fill", "gas"}}, "gas");  // only the hole is left: no liquid
  fails({{"wetting", "{model: three_phase, alpha_sl: 0.5, alpha_sg: 1}"}}, "wetting.model");
}

TEST(FreeSurface, TheFlatLatticeBandHoldsHalfTheColourStep) {
  // |gradC| integrated across a flat surface, the liquid's rows only: 1/2 of the full step
  // with the whole support (the outside's half is missing), less with the cut. Reference
  // values from an independent sum over the half lattice (quintic, h = dx: 0.4628 for the
  // outermost row, 0.5004 for all; h = 1.3 dx: 0.4958 for the outer two rows).
  for (const auto& [hOverDx, cut, expected] : {std::tuple{1.0, 0.97, 0.4628}, {1.0, 1.01, 0.5004}, {1.3, 0.97, 0.4958}}) {
    const double dx = 0.01;
    const Kernel k(KernelType::QuinticSpline, hOverDx * dx);
    double sigma0 = 0.0;
    for (int a = -6; a <= 6; ++a)
      for (int b = -6; b <= 6; ++b) sigma0 += k.W(dx * std::hypot(a, b));
    EXPECT_NEAR(freeSurfaceBand(k, dx, sigma0, cut), expected, 2e-4) << "h/dx " << hOverDx << " cut " << cut;
  }
}

TEST(FreeSurface, AFlatSurfaceAtRestStaysAtRest) {
  // A liquid layer on a floor, periodic in x: no curvature, so no surface force; the
  // continuity density starts at the lattice's and nothing may move.
  const std::string yaml = R"(
name: slab
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/25}
boundaries: {left: periodic, right: periodic, bottom: no_slip, top: free_slip}
gas: none
phases:
  liquid: {rho0: 1, mu: 0.05, c0: 20}
bodies:
  - {shape: box, phase: liquid, min: [0, 0], max: [0.5, 0.2]}
surface_tension: {alpha: 1}
time: {dt: adaptive, end: 0.5}
)";
  Solver s(loadSceneText(yaml));
  EXPECT_GT(s.interfaceParticles(), 0u);
  test::runTo(s, 0.5);
  double vmax = 0.0;
  for (size_t i = 0; i < s.particles().nFluid; ++i) vmax = std::max(vmax, s.particles().v[i].norm());
  // Round-off only (the layer is symmetric in x to the bit; 1e-9 of the capillary speed
  // alpha / mu = 20 would show any force that does not cancel).
  EXPECT_LT(vmax, 1e-9);
}

TEST(FreeSurface, ContactLinesAtTheEndsOfTheBase) {
  // A 60-degree cap on the floor: its base ends at x = +-a, a = R sin(60) with
  // R = sqrt(A / (t - sin t cos t)); the half drop's line (the symmetry plane mirrors the
  // other) within one dx of a.
  Solver s(relax60({{"bodies.0", "{shape: cap, phase: liquid, wall: bottom, at: 0, area: 0.09817, theta_deg: 60}"}}));
  std::vector<FirstLayer> layers;
  const std::vector<ContactLine> lines = findContactLines(s.particles(), s.scene(), s.wetting().walls(), &layers);
  const double t = kPi / 3, R = std::sqrt(0.09817 / (t - std::sin(t) * std::cos(t))), a = R * std::sin(t);
  int inside = 0;
  for (const ContactLine& cl : lines) {
    if (cl.point.x() < 0) continue;  // the mirror image
    ++inside;
    EXPECT_NEAR(cl.point.x(), a, s.scene().dx);
    EXPECT_GT(cl.towardGas.x(), 0.0);
  }
  EXPECT_EQ(inside, 1);
  // A layer across the whole floor ends at the side wall (no line on the floor) and its surface
  // meets that wall at its height (one line there, the gas above it).
  Solver slab(relax60({{"bodies.0", "{shape: box, phase: liquid, min: [0, 0], max: [0.5, 0.1]}"}}));
  const std::vector<ContactLine> slabLines = findContactLines(slab.particles(), slab.scene(), slab.wetting().walls());
  ASSERT_EQ(slabLines.size(), 1u);
  EXPECT_EQ(slab.wetting().walls()[slabLines[0].wall].side, kRight);
  EXPECT_NEAR(slabLines[0].point.y(), 0.1, slab.scene().dx);
  EXPECT_GT(slabLines[0].towardGas.y(), 0.0);
}

TEST(FreeSurface, TheCheckpointCarriesTheNumberDensities) {
  // The continuity's densities are state: a restart from the checkpoint file (written and
  // read back with HDF5) continues bit for bit.
  Solver a(relax60());
  for (int k = 0; k < 20; ++k) a.step();
  const std::string path = (std::filesystem::temp_directory_path() / ("fs_checkpoint_" + std::to_string(::getpid()) + ".h5")).string();
  writeCheckpoint(a, path);
  const Checkpoint c = readCheckpoint(path);
  std::filesystem::remove(path);
  SolverState st = c.state;
  ASSERT_TRUE(c.scene.freeSurface);
  ASSERT_EQ(st.sigma.size(), a.particles().nFluid);
  Solver b(c.scene);
  b.restore(st);
  for (int k = 0; k < 10; ++k) a.step(), b.step();
  for (size_t i = 0; i < a.particles().nFluid; ++i) {
    ASSERT_EQ(a.particles().r[i], b.particles().r[i]);
    ASSERT_EQ(a.particles().sigma[i], b.particles().sigma[i]);
  }
  st.sigma.clear();
  EXPECT_THROW(b.restore(st), std::invalid_argument);  // a two-phase state cannot continue it
}

}  // namespace
