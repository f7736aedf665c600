// Hard cases that are cheap enough for CI; the rest run in bench/hard_cases.sh
// (results in bench/RESULTS.md). Each must stay finite and inside the walls, keep its mass,
// and reach the exact equilibrium within the stated tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "../core/TestUtil.hpp"
#include "droplet_sph/core/CapGeometry.hpp"

using namespace droplet_sph;

namespace {

struct HardRun {
  std::map<std::string, double> m;
  size_t maxPenetrations = 0;  // fluid particles past a wall surface, the most at any output time
  size_t reflections = 0;      // mirrored back from a wall's first particle layer over the run
  bool finite = true;
};

HardRun run(const std::string& file, const Overrides& o = {}) {
  const Scene scene = loadSceneFile(test::sourcePath("config/scenes/hard/" + file), o);
  std::vector<Diagnostics> history;
  HardRun r;
  r.m = test::runCaseMetrics(scene, nullptr, &history);  // throws BlowUpError on NaN / escape
  r.reflections = history.back().wallReflections;  // a running count
  for (const Diagnostics& d : history) {
    r.maxPenetrations = std::max(r.maxPenetrations, d.wallPenetrations);
    r.finite = r.finite && std::isfinite(d.kineticEnergyLiquid) && std::isfinite(d.maxSpeed);
  }
  std::cout << file << ": angle fit " << r.m.at("contact_angle_fit_deg") << " (exact "
            << r.m.at("contact_angle_fit_deg_exact") << "), D/D0 " << r.m.at("spread_factor") << " (exact "
            << r.m.at("spread_factor_exact") << ")\n";
  return r;
}

// The share of fluid particles whose nearest fluid neighbour is nearer than half a spacing.
double pairedShare(const Solver& s) {
  const ParticleSet& ps = s.particles();
  const PairList& pairs = s.pairs();
  const double near2 = 0.25 * s.scene().dx * s.scene().dx;
  size_t paired = 0;
  for (size_t i = 0; i < ps.nFluid; ++i) {
    bool p = false;
    for (uint32_t n = pairs.start[i]; n < pairs.start[i + 1] && !p; ++n)
      p = static_cast<size_t>(pairs.j[n]) < ps.nFluid && (ps.r[i] - ps.r[pairs.j[n]]).squaredNorm() < near2;
    paired += p;
  }
  return double(paired) / ps.nFluid;
}

TEST(HardCases, TheCapsKernelKeepsItsParticlesApart) {
  // The static cap (config/scenes/cap_static.yaml, 0.5/20) to t = 12. The quintic spline at
  // h = 1.6 dx puts the lattice's neighbours at q = 0.625, inside its gradient's peak (q =
  // 0.759): there a pair's repulsion weakens as the two close and particles fall together in
  // pairs (Scene.cpp, kernelNote): about a quarter of the fluid here by t = 12, more than
  // half at 0.5/30-45, where runs blow up at t = 28-37 once a pair coincides (r_ij = 0).
  // Wendland C4 at h = 2.4 dx (the same support, 4.8 dx; the scene's) keeps every particle
  // more than 0.75 dx from its nearest neighbour. Bounds: none paired with Wendland; more than
  // a tenth with the quintic, so that the measure is seen to detect pairing.
  Solver* s = nullptr;
  const Overrides common{{"resolution.dx", "0.5/20"}, {"time.end", "12"}, {"time.rest", ""}};
  const Scene wendland = loadSceneFile(test::sourcePath("config/scenes/cap_static.yaml"), common);
  EXPECT_EQ(kernelNote(wendland), "");
  test::runCaseMetrics(wendland, &s);
  const double wendlandShare = pairedShare(*s);
  Overrides quinticSet = common;
  quinticSet.push_back({"resolution.kernel", "quintic"});
  quinticSet.push_back({"resolution.h_over_dx", "1.6"});
  const Scene quintic = loadSceneFile(test::sourcePath("config/scenes/cap_static.yaml"), quinticSet);
  EXPECT_NE(kernelNote(quintic).find("h_over_dx = 1.6 with kernel quintic"), std::string::npos) << kernelNote(quintic);
  test::runCaseMetrics(quintic, &s);
  const double quinticShare = pairedShare(*s);
  std::cout << "paired within dx/2 at t = 12: wendland_c4 h 2.4 dx " << wendlandShare << ", quintic h 1.6 dx "
            << quinticShare << "\n";
  EXPECT_EQ(wendlandShare, 0.0);
  EXPECT_GT(quinticShare, 0.1);
}

TEST(HardCases, Coarse25Relax60) {
  // relax60 at dx = 0.5/25 (12.5 particles per radius). Measured with eq12 and the Hu-Adams
  // tensor: 61.2 degrees, D/D0 +1.7%; with the defaults since 2026-12-20 (line force,
  // Lafaurie's tensor): 62.87, -3.0%. Within 1.5 degrees from 0.5/45 on (bench/RESULTS.md);
  // at half that resolution 3 degrees and 4% are allowed.
  const HardRun r = run("coarse25.yaml");
  EXPECT_NEAR(r.m.at("contact_angle_fit_deg"), 60.0, 3.0);
  EXPECT_NEAR(r.m.at("spread_factor") / r.m.at("spread_factor_exact"), 1.0, 0.04);
  EXPECT_EQ(r.maxPenetrations, 0u);
  EXPECT_EQ(r.reflections, 0u);
  EXPECT_TRUE(r.finite);
}

TEST(HardCases, Corner60ReachesTheCornerCap) {
  // A quarter drop in the corner of two no-slip walls, 60 degrees on both, at dx = 0.5/30:
  // the exact equilibrium (Analysis exactCornerCap) wets 0.2889 of each wall. Measured with
  // eq12: 59.0 degrees, D/D0 +1.3% here; 56.0 degrees, +3.5% at 0.5/45 (bench, not monotone in
  // dx); with the defaults since 2026-12-20: 59.87, -1.3% here.
  // Tolerances 5 degrees and 6%: the 0.5/45 miss with room.
  const HardRun r = run("corner60.yaml", {{"resolution.dx", "0.5/30"}});
  EXPECT_NEAR(r.m.at("spread_factor_exact"), 0.2889 / 0.5, 0.01);  // the lattice area is ~1% off
  EXPECT_NEAR(r.m.at("contact_angle_fit_deg"), 60.0, 5.0);
  EXPECT_NEAR(r.m.at("spread_factor") / r.m.at("spread_factor_exact"), 1.0, 0.06);
  EXPECT_EQ(r.maxPenetrations, 0u);
  EXPECT_EQ(r.reflections, 0u);
  EXPECT_TRUE(r.finite);
}

TEST(HardCases, BandScalingHolds30DegreesThatEq12AloneCannot) {
  // theta_D = 30 on the wide domain of theta15.yaml at 0.5/30, to t = 8. With eq. 12 as
  // written the rest at theta_D is unstable below 45 degrees (bench/RESULTS.md, contact-angle
  // range) and the drop stalls at 39.7 degrees; with wetting.band_scaling (which needs closure
  // eq12, set here) it came to 27.3 degrees with the Hu-Adams tensor, 29.1 and D/D0 +4.0% with
  // Lafaurie's (the default since 2026-12-20); Hu-Adams' D/D0 +5.3% (0.5/45: 29.9, +3.5%; the line still creeps: D/D0 2.13 -> 2.19 from
  // t = 6.4 to 8 there).
  // Tolerances 4.5 degrees and 8%: the measured misses with room, and far from the 10 degrees
  // and -15% that eq. 12 alone gives.
  const HardRun r = run("theta15.yaml", {{"resolution.dx", "0.5/30"}, {"wetting.theta_deg", "30"},
                                         {"wetting.closure", "eq12"}, {"wetting.band_scaling", "true"}});
  EXPECT_NEAR(r.m.at("contact_angle_fit_deg"), 30.0, 4.5);
  EXPECT_NEAR(r.m.at("spread_factor") / r.m.at("spread_factor_exact"), 1.0, 0.08);
  EXPECT_EQ(r.maxPenetrations, 0u);
  EXPECT_EQ(r.reflections, 0u);
  EXPECT_TRUE(r.finite);
}

}  // namespace
