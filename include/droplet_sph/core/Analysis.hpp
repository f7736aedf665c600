// End-of-run case metrics from the diagnostics history (method.md 5), and the theory
// they are compared with.
#pragma once
#include <cmath>
#include <complex>
#include <deque>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "droplet_sph/core/Diagnostics.hpp"
#include "droplet_sph/core/DropModes.hpp"
#include "droplet_sph/core/Scene.hpp"

namespace droplet_sph {

// Damped oscillation read off a signal: extrema found as the largest/smallest sample
// within +-`window` (a time, e.g. 0.15 of the expected period, so that particle noise
// cannot make a second extremum in one half period), refined by a parabola through the
// three samples around it; only extrema whose distance from the final (rest) value
// exceeds `minFraction` of the first one's count, so the decayed tail's noise is ignored.
struct Oscillation {
  int extrema = 0;         // used extrema (alternating max/min)
  double period = 0.0;     // 2 x mean spacing of successive extrema
  double amplitude = 0.0;  // first extremum minus the value before the start
  double halfRange = 0.0;  // (first max - first min) / 2
  double dampingRate = 0.0;  // from the decay of successive extremum heights, 1/time
};
Oscillation analyseOscillation(const std::vector<double>& t, const std::vector<double>& x,
                               double tStart, double window, double minFraction = 0.05);

// The least-squares damped cosine x(t) = c + A exp(-gamma t) cos(omega t + phi) through the
// samples with t0 <= t <= t1 (time from t0), by Levenberg-Marquardt from the given omega and
// gamma (A, phi and c first from the linear least squares at those). period = 2 pi / omega;
// NaN where fewer than 8 samples lie in the window or the iteration does not converge.
struct DampedCosine {
  double period = std::numeric_limits<double>::quiet_NaN(), dampingRate = period;
};
DampedCosine fitDampedCosine(const std::vector<double>& t, const std::vector<double>& x, double t0, double t1,
                             double omega, double gamma);

// "" unless a liquid cap body on a flat wall, held at a static theta_D by the line-force
// closure, has at theta_D a base whose half-width is under kCapBaseSupports kernel supports;
// then a one-line note naming the body, its half-width in supports and the dx that gives it
// that many (docs/convergence.md, "What the error is made of").
constexpr double kCapBaseSupports = 2.0;
std::string capBaseNote(const Scene& scene);

// Paper eq. 15 (Farrokhpanah's 2D energy balance after Mao et al.): the maximum spread
// D_max/D0 of a drop impacting at Weber number We = rho U^2 D0 / alpha and Reynolds number
// Re = rho U D0 / mu with contact angle theta (radians), for a spreading film thinner
// (thinFilm: h* < delta, the viscous boundary layer delta = 2.4 D0 / sqrt(2 Re) fills it)
// or thicker than the boundary layer. Solved by bisection on [1, 30]; NaN without a root.
double maxSpreadEq15(double We, double Re, double theta, bool thinFilm);

// The angle the scene's wetting model should produce (radians): theta_D for the corrected
// model, Young's angle for the three-phase one; NaN without a wetting model.
double targetContactAngle(const Scene& scene);

// Rest, judged over the last `hold` of simulated time (the output rows) by two measures, each
// off when NaN: the liquid's kinetic energy, whose mean over the hold must be below
// `kineticEnergy` (a mean, so that the spurious currents' spikes do not restart the count),
// and the spread factor D/D0, whose drift over the hold - the least-squares slope times the
// hold, over the mean - must be below `spreadDrift` in magnitude (a line creeping toward
// theta_D at the spurious currents' kinetic energy is not at rest; a row without a base is
// not at rest). With neither measure, never at rest. since() is where the window starts.
class RestWatch {
public:
  RestWatch(double kineticEnergy, double spreadDrift, double hold)
      : kineticEnergy_(kineticEnergy), spreadDrift_(spreadDrift), hold_(hold) {}
  void add(double time, double kineticEnergy, double spreadFactor = NAN);
  void add(const Diagnostics& d) { add(d.time, d.kineticEnergyLiquid, d.spreadFactor); }
  bool atRest() const;
  // The spread factor's relative drift over the hold (NaN with fewer than two rows or a row
  // without a base).
  double spreadDrift() const;
  double since() const { return rows_.empty() ? std::nan("") : rows_.front().time; }

private:
  struct Row {
    double time, kineticEnergy, spreadFactor;
  };
  double kineticEnergy_, spreadDrift_, hold_;
  std::deque<Row> rows_;  // the last hold
};

// The scene's time.rest as a RestWatch (one that is never at rest without time.rest), and
// the same fed a whole history.
RestWatch restWatch(const Scene& scene);
RestWatch restWatch(const Scene& scene, const std::vector<Diagnostics>& history);

// Metrics for summary.json ("name", value); exact references as "name_exact". With time.rest
// also at_rest (1 or 0) and rest_time (the start of the rest stretch, NaN without one).
std::vector<std::pair<std::string, double>> caseMetrics(const Scene& scene,
                                                        const std::vector<Diagnostics>& history);

}  // namespace droplet_sph
