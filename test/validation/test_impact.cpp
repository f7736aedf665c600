// Moving contact lines (method.md 3, 5): the water drop impact at constant angles, coarse
// (50 x 50 particles, R/dx = 11), and Kistler's dynamic angle while the line advances.
#include <gtest/gtest.h>

#include <cmath>

#include "../core/TestUtil.hpp"
#include "droplet_sph/core/DynamicAngle.hpp"

using namespace droplet_sph;

namespace {

struct ImpactRun {
  std::map<std::string, double> m;
  std::vector<Diagnostics> history;
  size_t reflections = 0;  // fluid particles the integrator put back in front of a wall
};

ImpactRun impact(Overrides o, double end) {
  o.push_back({"resolution.dx", "1125e-6/50"});
  o.push_back({"time.end", std::to_string(end)});
  const Scene scene = loadSceneFile(test::sourcePath("config/scenes/impact_water.yaml"), o);
  ImpactRun r;
  Solver* s = nullptr;
  r.m = test::runCaseMetrics(scene, &s, &r.history);  // a blow-up throws and fails the test
  r.reflections = s->wallReflections();
  std::cout << "impact";
  for (const auto& [k, v] : o) std::cout << " " << k << "=" << v;
  std::cout << ": " << r.reflections << " put back in front of the wall, max D/D0 " << r.m.at("max_spread_factor") << " at t = " << r.m.at("time_of_max_spread")
            << " (impact " << r.m.at("time_of_impact") << "; eq. 15 " << r.m.at("max_spread_factor_eq15_thin_film")
            << " / " << r.m.at("max_spread_factor_eq15_thick_film") << "), steps " << s->stepCount() << "\n";
  return r;
}

}  // namespace

TEST(Impact, MaxSpreadFallsWithTheContactAngle) {
  // Impacts at 90 and 160 degrees run to their maximum spread without blowing up,
  // and the maximum falls as the angle rises over {50, 90, 160} (eq. 15: 2.51 / 2.31 / 1.99
  // and 4.37 / 3.63 / 2.63 on its two branches, steps far above the 2 dx / D0 = 0.09 quantum
  // of a spread measured from particle positions). Measured at this resolution with the
  // defaults of 2026-12-23: 90 degrees peaks at 3.04 at 1.24 ms, 160 at 1.89 at 0.57 ms; the
  // 50-degree film is still spreading at 1 ms (4.54), so its spread up to 1 ms, a lower bound
  // of its maximum, is what is compared.
  struct Case {
    double theta, end;
    bool toMaximum;
  };
  double last = INFINITY;
  for (const Case& c : {Case{50, 1.0e-3, false}, Case{90, 1.45e-3, true}, Case{160, 1.0e-3, true}}) {
    Overrides o{{"wetting.theta_deg", std::to_string(c.theta)}};
    // At 50 degrees the drop spreads past the side wall of the paper's box (D/D0 = 4.5):
    // a box 1.5x wider keeps it clear (as bench/impact_sweep.sh does).
    if (c.theta < 90) o.push_back({"domain.xmax", "1687.5e-6"});
    const ImpactRun r = impact(o, c.end);
    // Gas trapped under the impacting drop is pressed onto the wall, but none of it reaches
    // the wall's first particle layer, where the integrator would have to put it back.
    EXPECT_EQ(r.reflections, 0u) << c.theta;
    EXPECT_NEAR(r.m.at("time_of_impact"), 125e-6, 10e-6);  // 125 um gap at 1 m/s
    if (c.toMaximum) {
      // The maximum was passed: it came well before the end and the drop has retracted since.
      EXPECT_LT(r.m.at("time_of_max_spread"), 0.9 * c.end) << c.theta;
      EXPECT_LT(r.history.back().spreadFactor, r.m.at("max_spread_factor") - 0.05) << c.theta;
    }
    EXPECT_LT(r.m.at("max_spread_factor"), last) << c.theta;
    last = r.m.at("max_spread_factor");
  }
}

TEST(Impact, KistlerRaisesThetaDWhileTheLineAdvances) {
  // While the line advances, Kistler's law gives theta_D = f_H(Ca + f_H^-1(theta_e))
  // > theta_e; at rest or receding, theta_e. The water impact spreads at ~1 m/s (Ca ~ 0.016,
  // theta_D ~ 100 degrees around theta_e = 90). The applied theta_D is checked against eq. 16
  // evaluated on a speed measured here, independently of the solver's filter: the
  // least-squares slope of the recorded base half-width (run.h5's spread_radius, every 5 us)
  // over the same window.
  const double thetaE = 90.0, window = 4e-5;
  const ImpactRun r = impact({{"wetting.angle_law", "kistler"},
                              {"wetting.theta_e_deg", std::to_string(thetaE)},
                              {"wetting.speed_window", std::to_string(window)}},
                             0.5e-3);
  EXPECT_EQ(r.reflections, 0u);  // as above
  const Scene water = loadSceneFile(test::sourcePath("config/scenes/impact_water.yaml"));
  const double mu = water.phases[kLiquid].mu, alpha = water.surfaceTension.alpha;
  int advancing = 0, raised = 0, compared = 0;
  double sumDiff = 0.0, sumRaise = 0.0;
  for (size_t i = 0; i < r.history.size(); ++i) {
    const Diagnostics& d = r.history[i];
    // The rows of the last window, all with a base.
    double st = 0, sr = 0, stt = 0, str = 0;
    int n = 0;
    bool whole = d.time - window >= r.m.at("time_of_impact");
    for (size_t k = 0; k <= i && whole; ++k) {
      const Diagnostics& e = r.history[i - k];
      if (e.time <= d.time - window) break;
      if (!std::isfinite(e.spreadRadius)) whole = false;
      st += e.time, sr += e.spreadRadius, stt += e.time * e.time, str += e.time * e.spreadRadius, ++n;
    }
    if (!whole || n < 5 || !std::isfinite(d.thetaDDeg)) continue;
    const double U = (n * str - st * sr) / (n * stt - st * st);
    const double expect = U > 0 ? kistlerAngle(mu * U / alpha, thetaE * kPi / 180) * 180 / kPi : thetaE;
    sumDiff += std::abs(d.thetaDDeg - expect), sumRaise += std::abs(expect - thetaE), ++compared;
    if (d.contactLineSpeed > 0.0) {
      ++advancing;
      EXPECT_GT(d.thetaDDeg, thetaE);
      raised += d.thetaDDeg > thetaE + 5.0;
    } else {
      EXPECT_EQ(d.thetaDDeg, thetaE);
    }
  }
  const double meanDiff = sumDiff / std::max(compared, 1), meanRaise = sumRaise / std::max(compared, 1);
  std::cout << "kistler: " << compared << " rows compared, mean |theta_D - eq. 16 of the recorded speed| " << meanDiff
            << " degrees (eq. 16 raises theta_e by " << meanRaise << " on average); " << advancing << " advancing, "
            << raised << " raised by > 5 degrees\n";
  EXPECT_GT(compared, 40);
  // Measured: 0.69 degree on 65 rows (the solver's filter sees every step, this one every 5 us).
  // Bound 2 degrees, and a quarter of eq. 16's mean raise: a law not applied (theta_D stuck at
  // theta_e) or applied to another speed would be off by about the raise itself.
  EXPECT_LT(meanDiff, 2.0);
  EXPECT_LT(meanDiff, 0.25 * meanRaise);
  // The spreading phase, 0.13-0.5 ms, is mostly advancing at Ca > 0.005 (+3.4 degrees).
  EXPECT_GT(advancing, 20);
  EXPECT_GT(raised, 10);
}

TEST(Impact, GlycerinRunsPastItsTrappedGasAtEverySortInterval) {
  // The glycerin impact (density ratio 1000) traps gas under the advancing line, and the
  // liquid's impact pressure presses it onto the floor. The wall's extrapolated pressure is a
  // smooth force, not a barrier: before walls were impermeable (Solver::move: what reaches
  // the wall's first particle layer is mirrored back) one gas particle was driven between
  // the wall's particles and out through the floor at 0.77 ms with a re-sort every 100 steps,
  // and the run survived only at 25 - a result decided by the order of the sums. Re-sorting
  // every 10 and every 200 steps it runs past that time.
  for (const char* interval : {"10", "200"}) {
    const Scene scene = loadSceneFile(test::sourcePath("config/scenes/impact_glycerin.yaml"),
                                      {{"resolution.sort_interval", interval}, {"time.end", "0.85e-3"}});
    Solver* s = nullptr;
    std::vector<Diagnostics> history;
    test::runCaseMetrics(scene, &s, &history);  // a blow-up throws and fails the test
    EXPECT_GE(s->time(), 0.85e-3) << interval;
    std::cout << "glycerin, sort_interval " << interval << ": t = " << s->time() << ", " << s->wallReflections()
              << " put back in front of the wall\n";
  }
}
