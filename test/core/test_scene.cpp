// Scene loading: a valid scene and the shipped scenes load; --set overrides apply; every
// kind of bad input gives a one-line SceneError naming the key, the value and what is allowed.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "TestUtil.hpp"
#include "droplet_sph/core/Analysis.hpp"

using namespace droplet_sph;

namespace {

const char* kValid = R"(
name: valid
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/50, kernel: wendland_c4, h_over_dx: 1.5}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1000, mu: 0.001, c0: 20}
  gas: {rho0: 1.2, mu: 1.8e-5, P0: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0, 0.1], radius: 0.1, velocity: [0, -1]}
gravity: [0, -9.8]
time: {dt: 1e-5, end: 0.2}
output: {interval: 0.01, frame_interval: 0.05}
)";

TEST(Scene, LoadsValidSceneWithDerivedValues) {
  const Scene s = loadSceneText(kValid);
  EXPECT_EQ(s.name, "valid");
  EXPECT_DOUBLE_EQ(s.dx, 0.01);
  EXPECT_EQ(s.kernel, KernelType::WendlandC4);
  EXPECT_DOUBLE_EQ(s.h(), 0.015);
  EXPECT_EQ(s.boundary[kLeft], BoundaryType::Symmetry);
  EXPECT_EQ(s.boundary[kBottom], BoundaryType::NoSlip);
  EXPECT_DOUBLE_EQ(s.phases[kLiquid].P0, 1000 * 20.0 * 20.0 / 7.0);  // P0 = rho0 c0^2 / gamma
  EXPECT_DOUBLE_EQ(s.phases[kGas].gamma, 1.4);                      // default for the gas
  EXPECT_DOUBLE_EQ(s.phases[kGas].c0, std::sqrt(1.4 * 100 / 1.2));
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_DOUBLE_EQ(s.bodies[0].velocity.y(), -1.0);
  ASSERT_TRUE(s.fixedDt.has_value());
  EXPECT_DOUBLE_EQ(*s.fixedDt, 1e-5);
  EXPECT_DOUBLE_EQ(s.gravity.y(), -9.8);
}

TEST(Scene, OverridesApplyToNestedKeysAndListItems) {
  const Scene s = loadSceneText(kValid, {{"phases.liquid.mu", "0.5"},
                                         {"bodies.0.radius", "0.2"},
                                         {"time.dt", "adaptive"},
                                         {"resolution.dx", "0.5/25"}});
  EXPECT_DOUBLE_EQ(s.phases[kLiquid].mu, 0.5);
  EXPECT_DOUBLE_EQ(s.bodies[0].radius, 0.2);
  EXPECT_FALSE(s.fixedDt.has_value());
  EXPECT_DOUBLE_EQ(s.dx, 0.02);
  EXPECT_NE(s.text.find("0.2"), std::string::npos);  // the stored text has the overrides
  EXPECT_EQ(parseOverride("a.b=c=d"), (std::pair<std::string, std::string>{"a.b", "c=d"}));
  EXPECT_THROW(parseOverride("novalue"), SceneError);
}

TEST(Scene, ShippedScenesLoad) {
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(test::sourcePath("config/scenes"))) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadSceneFile(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 1);
}

struct Bad {
  const char* what;
  Overrides sets;
  const char* yaml;          // replaces the valid scene when set
  std::vector<const char*> mustContain;  // substrings of the message
};

class BadScene : public ::testing::TestWithParam<Bad> {};

TEST_P(BadScene, IsRejectedWithAOneLineMessage) {
  const Bad& b = GetParam();
  try {
    loadSceneText(b.yaml ? b.yaml : kValid, b.sets);
    FAIL() << b.what << ": no error";
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    for (const char* s : b.mustContain) EXPECT_NE(msg.find(s), std::string::npos) << b.what << ": " << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, BadScene,
    ::testing::Values(
        Bad{"negative dx", {{"resolution.dx", "-0.01"}}, nullptr, {"resolution.dx", "-0.01", "allowed range"}},
        Bad{"dx not dividing the domain", {{"resolution.dx", "0.03"}}, nullptr, {"resolution.dx", "multiple"}},
        Bad{"missing key", {}, "domain: {xmax: 1, ymax: 1}\nresolution: {dx: 0.1}\n", {"boundaries", "missing"}},
        Bad{"unknown key", {{"phases.liquid.muu", "1"}}, nullptr, {"phases.liquid.muu", "unknown key", "mu"}},
        Bad{"unknown top-level key", {{"gravityy", "[0, 1]"}}, nullptr, {"gravityy", "unknown key"}},
        Bad{"wrong type", {{"phases.liquid.rho0", "heavy"}}, nullptr, {"phases.liquid.rho0", "heavy", "number"}},
        Bad{"unknown phase", {{"bodies.0.phase", "oil"}}, nullptr, {"bodies.0.phase", "oil", "liquid, gas"}},
        Bad{"drop outside domain", {{"bodies.0.center", "[2, 0.1]"}}, nullptr, {"bodies.0.center", "inside the domain"}},
        Bad{"unknown kernel", {{"resolution.kernel", "cubic"}}, nullptr, {"resolution.kernel", "cubic", "quintic"}},
        Bad{"unknown boundary", {{"boundaries.top", "sticky"}}, nullptr, {"boundaries.top", "sticky", "no_slip"}},
        Bad{"one-sided periodic", {{"boundaries.left", "periodic"}}, nullptr, {"boundaries.right", "periodic"}},
        Bad{"both c0 and P0", {{"phases.liquid.P0", "10"}}, nullptr, {"phases.liquid", "exactly one of c0 or P0"}},
        Bad{"negative viscosity", {{"phases.gas.mu", "-1"}}, nullptr, {"phases.gas.mu", "-1", "[0, inf]"}},
        Bad{"gamma out of range", {{"phases.liquid.gamma", "20"}}, nullptr, {"phases.liquid.gamma", "20", "[1, 10]"}},
        Bad{"h/dx out of range", {{"resolution.h_over_dx", "0.1"}}, nullptr, {"resolution.h_over_dx", "[0.5, 5]"}},
        Bad{"h/dx above range", {{"resolution.h_over_dx", "5.5"}}, nullptr, {"resolution.h_over_dx", "[0.5, 5]"}},
        Bad{"xmax below xmin", {{"domain.xmax", "-1"}}, nullptr, {"domain.xmax", "-1"}},
        Bad{"gravity not a vector", {{"gravity", "9.8"}}, nullptr, {"gravity", "two numbers"}},
        Bad{"fill phase undefined", {{"fill", "gas"}, {"phases.gas", "~"}}, nullptr, {"fill", "not defined"}},
        Bad{"bad dt", {{"time.dt", "0"}}, nullptr, {"time.dt", "allowed range"}},
        Bad{"radius below two dx", {{"bodies.0.radius", "0.001"}}, nullptr, {"bodies.0.radius", "2 dx"}},
        Bad{"bad list index in --set", {{"bodies.3.radius", "0.1"}}, nullptr, {"bodies.3.radius", "index"}},
        Bad{"not YAML", {}, "domain: [unclosed", {"not valid YAML"}},
        Bad{"non-numeric fraction", {{"resolution.dx", "0.5/x"}}, nullptr, {"resolution.dx", "0.5/x"}},
        Bad{"frames flag not boolean", {{"output.frames", "maybe"}}, nullptr, {"output.frames", "true or false"}},
        Bad{"band scaling not boolean", {{"surface_tension.alpha", "1"}, {"wetting.model", "corrected"}, {"wetting.theta_deg", "60"}, {"wetting.band_scaling", "maybe"}}, nullptr, {"wetting.band_scaling", "true or false"}},
        Bad{"line force on the liquid with eq. 12", {{"surface_tension.alpha", "1"}, {"wetting", "{model: corrected, theta_deg: 60, closure: eq12, line_force_on: liquid}"}}, nullptr, {"wetting.line_force_on", "'liquid'", "closure: line_force"}},
        Bad{"unknown line force phase", {{"surface_tension.alpha", "1"}, {"wetting", "{model: corrected, theta_deg: 60, line_force_on: gas}"}}, nullptr, {"wetting.line_force_on", "'gas'", "fluid, liquid"}},
        Bad{"line force reach out of range", {{"surface_tension.alpha", "1"}, {"wetting", "{model: corrected, theta_deg: 60, line_force_reach: 0.5}"}}, nullptr, {"wetting.line_force_reach", "0.5", "[1, 3]"}},
        Bad{"not a number", {{"phases.liquid.mu", "nan"}}, nullptr, {"phases.liquid.mu", "nan", "allowed range"}},
        Bad{"newline inside a value", {{"resolution.kernel", "\"cu\\nbic\""}}, nullptr, {"resolution.kernel", "'cu\\nbic'"}},
        Bad{"stress form at a free surface", {{"surface_tension.alpha", "1"}, {"gas", "none"}, {"surface_tension.form", "stress"}}, nullptr, {"surface_tension.form", "use curvature"}},
        Bad{"tensor with the curvature form", {{"surface_tension.alpha", "1"}, {"surface_tension.form", "curvature"}, {"surface_tension.tensor", "lafaurie"}}, nullptr, {"surface_tension.tensor", "form: stress only"}},
        Bad{"transport background at a free surface", {{"resolution.background_force", "transport"}, {"gas", "none"}}, nullptr, {"resolution.background_force", "'transport'", "two phases"}},
        Bad{"transport with two backgrounds", {{"resolution.background_force", "transport"}, {"phases.liquid.background", "10"}, {"phases.gas.background", "20"}}, nullptr, {"resolution.background_force", "one background pressure", "= 10", "= 20"}},
        Bad{"unknown background force", {{"resolution.background_force", "drift"}}, nullptr, {"resolution.background_force", "'drift'", "momentum", "transport"}},
        Bad{"three_phase with the curvature form", {{"surface_tension", "{alpha: 1, form: curvature}"}, {"wetting", "{model: three_phase, alpha_sl: 0.5, alpha_sg: 0.5}"}}, nullptr, {"wetting.model", "form: stress"}},
        Bad{"eq. 14's keys with the exact mode", {{"surface_tension.alpha", "1"}, {"velocity_field", "{type: mode2_exact, amplitude: 0.03, center: [0, 0.1], V0: 5}"}}, nullptr, {"velocity_field.V0", "unknown key"}},
        Bad{"the exact mode without viscosity", {{"surface_tension.alpha", "1"}, {"phases.gas.mu", "0"}, {"velocity_field", "{type: mode2_exact, amplitude: 0.03, center: [0, 0.1]}"}}, nullptr, {"velocity_field.type", "mu > 0"}},
        Bad{"the exact mode's amplitude too large", {{"surface_tension.alpha", "1"}, {"velocity_field", "{type: mode2_exact, amplitude: 0.7, center: [0, 0.1]}"}}, nullptr, {"velocity_field.amplitude", "0.7"}},
        Bad{"too many particles", {{"resolution.dx", "0.5/50000"}}, nullptr, {"resolution.dx", "2.5e+09 particles", "1.5e+07"}}),
    [](const ::testing::TestParamInfo<Bad>& info) {
      std::string name = info.param.what;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(Scene, FuzzFindingsGiveOneLineErrors) {
  // Inputs libFuzzer found to break the one-line rule (bench/fuzz_scenes.sh), kept so that
  // they stay fixed: each must load or give a one-line SceneError.
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("test/fuzz_regressions"))) {
    ++n;
    try {
      loadSceneFile(e.path().string());
    } catch (const SceneError& err) {
      EXPECT_EQ(std::string(err.what()).find('\n'), std::string::npos) << e.path() << ": " << err.what();
    }
  }
  EXPECT_GE(n, 1);
}

TEST(Scene, MissingFileIsAClearError) {
  try {
    loadSceneFile("/nonexistent/scene.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml"), std::string::npos);
  }
}

}  // namespace

TEST(Scene, AQuinticWiderThanItsGradientsPeakIsNoted) {
  // dx / h < 0.759 (the quintic's |dW/dq| peak) pairs particles: h/dx 1.3 is outside it, 1.35
  // inside; a Wendland kernel is noted at no width.
  auto note = [](const char* kernel, const char* hdx) {
    return kernelNote(loadSceneText(kValid, {{"resolution.kernel", kernel}, {"resolution.h_over_dx", hdx}}));
  };
  EXPECT_EQ(note("quintic", "1.3"), "");
  EXPECT_NE(note("quintic", "1.35").find("resolution.h_over_dx = 1.35 with kernel quintic puts the nearest neighbours "
                                         "at q = 0.740741, inside the kernel gradient's peak"),
            std::string::npos)
      << note("quintic", "1.35");
  EXPECT_EQ(note("wendland_c4", "2.4"), "");
  EXPECT_EQ(note("wendland_c2", "3"), "");
}

// The cap-base note: cap_static.yaml's cap (A = 0.09817477) at theta_D = 160 has R = 0.17756
// and a base half-width R sin 20 = 0.060729; at 0.5/45 that is 0.060729 / (4.8 dx) = 1.1387
// supports of Wendland C4 at h = 2.4 dx, under 2: noted, with dx <= 0.5/45 * 1.1387 / 2 =
// 0.006326. At 0.5/90 (2.28 supports) it is not. The note reads theta_D, not the start angle:
// a cap started at 160 and held at 60 (half-width 0.346, 6.5 supports) draws none.
TEST(Scene, ACapBaseNarrowerThanTwoKernelSupportsIsNoted) {
  const std::string cap = test::sourcePath("config/scenes/cap_static.yaml");
  auto note = [&](const char* theta, const char* start, const char* dx) {
    return capBaseNote(loadSceneFile(cap, {{"wetting.theta_deg", theta}, {"bodies.0.theta_deg", start},
                                           {"resolution.dx", dx}}));
  };
  const std::string narrow = note("160", "150", "0.5/45");
  EXPECT_NE(narrow.find("bodies.0: at theta_D = 160 degrees the cap's base half-width 0.06073 is 1.14 kernel "
                        "supports, under 2"),
            std::string::npos) << narrow;
  EXPECT_NE(narrow.find("use resolution.dx <= 0.006326"), std::string::npos) << narrow;
  EXPECT_EQ(note("160", "150", "0.5/90"), "");
  EXPECT_EQ(note("60", "160", "0.5/45"), "");
}

// The background-pressure note: the rod at 0.5/30 (alpha / h = 60 < 100) has none; at 0.5/120
// (alpha / h = 240 > 100) it names the key, the value and what to use (1.5 alpha / h = 360).
TEST(Scene, BackgroundBelowTheSurfaceStressIsNoted) {
  const std::string rod = test::sourcePath("config/scenes/rod.yaml");
  EXPECT_EQ(backgroundNote(loadSceneFile(rod)), "");
  const std::string note = backgroundNote(loadSceneFile(rod, {{"resolution.dx", "0.5/120"}}));
  EXPECT_NE(note.find("phases.liquid.background = 100 is below the surface-stress scale alpha / h = 240"),
            std::string::npos) << note;
  EXPECT_NE(note.find("use at least 360"), std::string::npos) << note;
  EXPECT_EQ(backgroundNote(loadSceneFile(rod, {{"resolution.dx", "0.5/120"},
                                               {"phases.liquid.background", "360"},
                                               {"phases.gas.background", "360"}})), "");
}

// `background: auto` is 1.5 alpha / h at the scene's final h: the rod (alpha 1) at 0.5/120 and
// h = 1.6 dx gives 1.5 * 120 / (0.5 * 1.6) = 225 in both phases, so a refined scene keeps its
// balance (and draws no note); without surface tension there is no alpha / h to scale by.
TEST(Scene, AutoBackgroundScalesWithAlphaOverH) {
  const std::string rod = test::sourcePath("config/scenes/rod.yaml");
  const Scene s = loadSceneFile(rod, {{"resolution.dx", "0.5/120"}, {"resolution.h_over_dx", "1.6"},
                                      {"phases.liquid.background", "auto"}, {"phases.gas.background", "auto"}});
  EXPECT_NEAR(s.phases[kLiquid].background, 225.0, 1e-9);
  EXPECT_NEAR(s.phases[kGas].background, 225.0, 1e-9);
  EXPECT_EQ(backgroundNote(s), "");
  // The same refusal with gas: none, where the liquid's background is set aside for its note.
  for (const char* gas : {"particles", "none"}) {
    try {
      loadSceneFile(rod, {{"gas", gas}, {"surface_tension", "null"}, {"wetting", "null"}, {"phases.liquid.background", "auto"}});
      ADD_FAILURE() << "auto without surface tension was accepted, gas: " << gas;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("phases.liquid.background = 'auto': needs surface_tension"), std::string::npos)
          << e.what();
    }
  }
}

namespace {

TEST(Scene, RestCriterionLoadsAndRejectsBadValues) {
  const Scene s = loadSceneText(kValid, {{"time.rest", "{kinetic_energy: 1e-8, hold: 0.05}"}});
  ASSERT_TRUE(s.stopsAtRest());
  EXPECT_DOUBLE_EQ(s.restKineticEnergy, 1e-8);
  EXPECT_DOUBLE_EQ(s.restHold, 0.05);
  EXPECT_FALSE(loadSceneText(kValid).stopsAtRest());
  try {
    loadSceneText(kValid, {{"time.rest", "{kinetic_energy: 1e-8, hold: -1}"}});
    ADD_FAILURE() << "a negative hold was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("time.rest.hold"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadSceneText(kValid, {{"time.rest", "{kinetic_energy: 0, hold: 0.05}"}}), SceneError);
  const Scene drift = loadSceneText(kValid, {{"time.rest", "{spread_drift: 1e-3, hold: 2}"}});
  EXPECT_TRUE(drift.stopsAtRest());
  EXPECT_TRUE(std::isnan(drift.restKineticEnergy));
  EXPECT_DOUBLE_EQ(drift.restSpreadDrift, 1e-3);
  try {
    loadSceneText(kValid, {{"time.rest", "{hold: 2}"}});
    ADD_FAILURE() << "a rest without a measure was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("time.rest = {hold: 2}: give kinetic_energy, spread_drift or both"),
              std::string::npos) << e.what();
  }
  try {
    loadSceneText(kValid, {{"bodies", "[]"}, {"time.rest", "{spread_drift: 1e-3, hold: 2}"}});
    ADD_FAILURE() << "a spread drift without a drop was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("time.rest.spread_drift = '1e-3': needs a drop"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadSceneText(kValid, {{"time.rest", "{kinetic_energy: 1e-8, hold: 0.05, tol: 1}"}}), SceneError);
}

TEST(Analysis, RestWatchNeedsTheHoldsMeanBelowTheThreshold) {
  RestWatch w(1.0, NAN, 0.5);
  w.add(0.0, 4.0);
  w.add(0.25, 0.5);
  w.add(0.5, 0.5);
  EXPECT_FALSE(w.atRest());  // mean over [0, 0.5] 1.67
  w.add(0.75, 0.5);          // [0.25, 0.75]: 0.5
  EXPECT_TRUE(w.atRest());
  EXPECT_DOUBLE_EQ(w.since(), 0.25);
  w.add(1.0, 2.5);  // a spike: [0.5, 1.0] has mean 1.17
  EXPECT_FALSE(w.atRest());
  w.add(1.25, 0.0);  // [0.75, 1.25]: 1.0, not below
  EXPECT_FALSE(w.atRest());
  w.add(1.5, 0.0);  // [1.0, 1.5]: 0.83
  EXPECT_TRUE(w.atRest());
  EXPECT_DOUBLE_EQ(w.since(), 1.0);
  RestWatch short_(1.0, NAN, 0.5);
  short_.add(0.0, 0.0);
  short_.add(0.4, 0.0);
  EXPECT_FALSE(short_.atRest());  // the rows span less than the hold
}

TEST(Analysis, RestWatchWaitsForACreepingBaseToStop) {
  // D/D0 creeping to 1.4 as s(t) = 1.4 (1 + a e^(-t/tau)) at a kinetic energy already below
  // the threshold: the energy alone calls it at rest at the first full hold. The drift, the
  // least-squares slope over the hold times the hold over the mean, is the slope near the
  // hold's middle: (a hold / tau) e^(-(t - hold/2)/tau) for a hold ending at t, below tol from
  // t* = tau ln(a hold / (tau tol)) + hold/2 = 4 ln 10 + 1 = 10.21 on (a = 0.02, tau = 4,
  // hold = 2, tol = 1e-3), so the rest window starts at t* - hold = 8.21. Tolerance: 5 rows
  // (0.1); the drift read at the hold's end instead would start it 1.0 earlier.
  const double a = 0.02, tau = 4.0, hold = 2.0, tol = 1e-3, dt = 0.02;
  RestWatch energy(1e-6, NAN, hold), drift(1e-6, tol, hold);
  double energyRest = NAN, driftRest = NAN;
  for (int i = 0; i <= 2000 && std::isnan(driftRest); ++i) {
    const double t = i * dt, s = 1.4 * (1 + a * std::exp(-t / tau));
    energy.add(t, 1e-7, s), drift.add(t, 1e-7, s);
    if (std::isnan(energyRest) && energy.atRest()) energyRest = energy.since();
    if (drift.atRest()) driftRest = drift.since();
  }
  EXPECT_DOUBLE_EQ(energyRest, 0.0);
  EXPECT_NEAR(driftRest, tau * std::log(a * hold / (tau * tol)) + hold / 2 - hold, 0.1);
  // Flat but noisy (uniform +-0.2% from row to row, the lattice's jitter of a base): at rest at
  // the first full hold, as the slope over 101 rows averages the noise (its drift's standard
  // deviation 0.115% / sqrt(sum (t - mean)^2 = 33.7) x hold = 0.04%, against tol 0.1%).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-2e-3, 2e-3);
  RestWatch noisy(NAN, tol, hold);
  for (int i = 0; i <= 100; ++i) noisy.add(i * dt, 1.0, 1.4 * (1 + jitter(rng)));
  EXPECT_TRUE(noisy.atRest()) << noisy.spreadDrift();
  // A row without a base: not at rest until it has left the hold.
  noisy.add(101 * dt, 1.0, NAN);
  EXPECT_FALSE(noisy.atRest());
  for (int i = 102; i <= 202; ++i) noisy.add(i * dt, 1.0, 1.4);
  EXPECT_TRUE(noisy.atRest());
  // Neither measure: never at rest.
  RestWatch none(NAN, NAN, hold);
  for (int i = 0; i <= 200; ++i) none.add(i * dt, 0.0, 1.4);
  EXPECT_FALSE(none.atRest());
}

TEST(Analysis, TheStaticDropsJumpHasThreeReferenceRadii) {
  // The static drop's exact jump alpha / R for R = the body's radius, the radius of the
  // liquid's lattice area (sum m / rho0, the first row's) and of its compressed area (sum m / rho,
  // the end window's mean: the last 20% of a run without time.rest). A drop of 0.19 (lattice)
  // compressed to 0.188 and 0.186 over the window [0.8, 1]: exact to round-off.
  const Scene s = loadSceneFile(test::sourcePath("config/scenes/laplace.yaml"));
  std::vector<Diagnostics> h(11);
  for (int k = 0; k <= 10; ++k) {
    h[k].time = 0.1 * k;
    h[k].liquidArea = 0.19;
    h[k].liquidAreaNow = k < 8 ? 0.19 : (k % 2 ? 0.188 : 0.186);  // rows 8, 9, 10 in the window
    h[k].pressureJump = 4.0;
  }
  std::map<std::string, double> m;
  for (const auto& [k, v] : caseMetrics(s, h)) m[k] = v;
  const double alpha = s.surfaceTension.alpha, pi = std::acos(-1.0);
  EXPECT_NEAR(m.at("pressure_jump_exact"), alpha / 0.25, 1e-12);
  EXPECT_NEAR(m.at("pressure_jump_exact_lattice"), alpha / std::sqrt(0.19 / pi), 1e-12);
  EXPECT_NEAR(m.at("pressure_jump_exact_area"), alpha / std::sqrt((0.186 + 0.188 + 0.186) / 3 / pi), 1e-12);
}

}  // namespace
