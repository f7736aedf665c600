#include "droplet_sph/core/Analysis.hpp"

#include "droplet_sph/core/CapGeometry.hpp"
#include "droplet_sph/core/DynamicAngle.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace droplet_sph {

Oscillation analyseOscillation(const std::vector<double>& t, const std::vector<double>& x,
                               double tStart, double window, double minFraction) {
  Oscillation o;
  const int n = static_cast<int>(t.size());
  int first = 0;
  while (first < n && t[first] < tStart) ++first;
  if (n - first < 5) return o;
  const double before = first > 0 ? x[first - 1] : x[first];
  const double rest = x[n - 1];
  struct Extremum {
    double t, x;
    bool max;
  };
  std::vector<Extremum> ext;
  for (int i = first + 1; i < n - 1; ++i) {
    if (t[i] - window < t[first] || t[i] + window > t[n - 1]) continue;
    bool isMax = true, isMin = true;
    for (int k = first; k < n; ++k) {
      if (k == i || std::abs(t[k] - t[i]) > window) continue;
      isMax = isMax && x[i] > x[k];
      isMin = isMin && x[i] < x[k];
    }
    if (!isMax && !isMin) continue;
    if (!ext.empty() && ext.back().max == isMax) continue;  // keep them alternating
    // Parabola through (i-1, i, i+1).
    const double a = x[i - 1], b = x[i], c = x[i + 1];
    const double denom = a - 2 * b + c;
    const double shift = denom != 0 ? 0.5 * (a - c) / denom : 0.0;
    const double dt = 0.5 * (t[i + 1] - t[i - 1]);
    ext.push_back({t[i] + shift * dt, b - 0.25 * (a - c) * shift, isMax});
  }
  if (ext.empty()) return o;
  const double firstHeight = std::abs(ext[0].x - rest);
  std::vector<Extremum> used;
  for (const Extremum& e : ext) {
    if (std::abs(e.x - rest) < minFraction * firstHeight) break;
    used.push_back(e);
  }
  o.extrema = static_cast<int>(used.size());
  o.amplitude = used.empty() ? 0.0 : used[0].x - before;
  if (used.size() >= 2) {
    o.period = 2.0 * (used.back().t - used.front().t) / (used.size() - 1);
    o.halfRange = 0.5 * std::abs(used[0].x - used[1].x);
    // Successive extremum heights about the rest value decay like exp(-gamma t).
    double sum = 0.0;
    for (size_t k = 1; k < used.size(); ++k)
      sum += std::log(std::abs(used[k - 1].x - rest) / std::abs(used[k].x - rest)) / (used[k].t - used[k - 1].t);
    o.dampingRate = sum / (used.size() - 1);
  }
  return o;
}

DampedCosine fitDampedCosine(const std::vector<double>& t, const std::vector<double>& x, double t0, double t1,
                             double omega, double gamma) {
  DampedCosine out;
  std::vector<double> tt, xx;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 && t[k] <= t1) tt.push_back(t[k] - t0), xx.push_back(x[k]);
  const int m = static_cast<int>(tt.size());
  if (m < 8) return out;
  // Start: a, b, c linear at the given omega and gamma (x = e (a cos + b sin) + c).
  Eigen::MatrixXd L(m, 3);
  Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(xx.data(), m);
  for (int k = 0; k < m; ++k) {
    const double e = std::exp(-gamma * tt[k]);
    L.row(k) << e * std::cos(omega * tt[k]), e * std::sin(omega * tt[k]), 1.0;
  }
  const Eigen::Vector3d abc = L.colPivHouseholderQr().solve(y);
  // p = (A, gamma, omega, phi, c): a cos + b sin = A cos(omega t + phi) with A cos phi = a, -A sin phi = b.
  Eigen::Matrix<double, 5, 1> p;
  p << std::hypot(abc(0), abc(1)), gamma, omega, std::atan2(-abc(1), abc(0)), abc(2);
  auto residual = [&](const Eigen::Matrix<double, 5, 1>& q, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    r.resize(m);
    if (J) J->resize(m, 5);
    for (int k = 0; k < m; ++k) {
      const double e = std::exp(-q(1) * tt[k]), c = std::cos(q(2) * tt[k] + q(3)), s = std::sin(q(2) * tt[k] + q(3));
      r(k) = q(0) * e * c + q(4) - xx[k];
      if (J) J->row(k) << e * c, -tt[k] * q(0) * e * c, -tt[k] * q(0) * e * s, -q(0) * e * s, 1.0;
    }
    return r.squaredNorm();
  };
  Eigen::VectorXd r, rTry;
  Eigen::MatrixXd J;
  double cost = residual(p, r, &J), lambda = 1e-3;
  bool converged = false;
  for (int it = 0; it < 200 && !converged; ++it) {
    const Eigen::Matrix<double, 5, 5> JtJ = J.transpose() * J;
    Eigen::Matrix<double, 5, 5> A = JtJ;
    A.diagonal() += lambda * JtJ.diagonal();
    const Eigen::Matrix<double, 5, 1> step = A.ldlt().solve(-(J.transpose() * r));
    const Eigen::Matrix<double, 5, 1> q = p + step;
    const double costTry = residual(q, rTry, nullptr);
    if (costTry < cost) {
      converged = cost - costTry <= 1e-14 * cost || step.cwiseAbs().maxCoeff() <= 1e-12 * p.cwiseAbs().maxCoeff();
      p = q, cost = residual(p, r, &J), lambda = std::max(lambda / 10, 1e-12);
    } else {
      lambda *= 10;
      converged = lambda > 1e12;  // no step lowers the cost: at the minimum to round-off
    }
  }
  if (converged) out.period = 2 * kPi / std::abs(p(2)), out.dampingRate = p(1);
  return out;
}

std::string capBaseNote(const Scene& scene) {
  // A contact line's band - the interface's colour gradient, the wall colour extended along
  // theta_D and the line force - reaches a kernel support around it. Where the base is not
  // wider than the two lines' bands the line is not held at theta_D: the base and the wedge
  // of the other phase under the interface are smoothed together.
  const WettingProps& w = scene.wetting;
  if (w.model != WettingProps::Model::Corrected || w.closure != WettingProps::Closure::LineForce ||
      w.law != WettingProps::AngleLaw::Static)
    return "";
  const double support = kernelSupportInH(scene.kernel) * scene.h();
  for (size_t k = 0; k < scene.bodies.size(); ++k) {
    const Body& b = scene.bodies[k];
    if (b.shape != Body::Shape::Cap || b.capOn != Body::CapOn::Face || b.phase != kLiquid) continue;
    const double half = 0.5 * exactCap(b.area, w.thetaDeg * kPi / 180.0).wetted;
    if (half >= kCapBaseSupports * support) continue;
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "bodies.%zu: at theta_D = %g degrees the cap's base half-width %.4g is %.2f kernel supports, under %g: "
                  "the line's error grows as the base narrows (D/D0 off by ~2%% at 1.6 supports, ~6%% at 1.4, "
                  "20-80%% at 1.1); use resolution.dx <= %.4g",
                  k, w.thetaDeg, half, half / support, kCapBaseSupports, scene.dx * half / (kCapBaseSupports * support));
    return buf;
  }
  return "";
}

double maxSpreadEq15(double We, double Re, double theta, bool thinFilm) {
  const double pi = kPi, num = pi / 8 * We + pi, wetting = 1.0 - std::cos(theta);
  // residual(D) = D (surface + viscous terms) - (kinetic + surface energy before impact)
  auto residual = [&](double D) {
    double viscous;
    if (thinFilm) {
      viscous = 8 * We / Re * D * D * D;
    } else {
      const double q = 2.4 * pi * pi / (16 * std::sqrt(2.0)) / (D * D * std::sqrt(Re)) +
                       0.25 * std::pow(2.4, 3) / std::sqrt(8.0) / std::pow(Re, 1.5) -
                       pi / 8 * 2.4 * 2.4 / (D * Re);
      viscous = pi / 32 * We / Re / q;
    }
    return D * (wetting + viscous) - num;
  };
  double lo = 1.0, hi = 30.0;
  if (!(residual(lo) < 0 && residual(hi) > 0)) return std::numeric_limits<double>::quiet_NaN();
  for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double targetContactAngle(const Scene& scene) {
  switch (scene.wetting.model) {
    case WettingProps::Model::Corrected:
      // Under hysteresis any angle of the window is a rest: no single target.
      if (scene.wetting.hysteresis()) break;
      // A drop on a body with its own wettability: the body's angle under the base's middle.
      if (const Body* d = scene.drop(); d && d->shape == Body::Shape::Cap && d->solid >= 0) {
        const Solid& solid = scene.solids[d->solid];
        return solid.thetaAtDeg(solid.surface.closest(d->center).s, scene.wetting.thetaDeg) * kPi / 180.0;
      }
      return (scene.wetting.law == WettingProps::AngleLaw::Kistler ? scene.wetting.thetaEDeg : scene.wetting.thetaDeg) *
             kPi / 180.0;
    case WettingProps::Model::ThreePhase: return scene.wetting.youngAngle(scene.surfaceTension.alpha);
    case WettingProps::Model::None: break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {
// Mean of a diagnostic over the rows from time `from` on (finite values only).
template <class Get>
double meanFrom(const std::vector<Diagnostics>& h, double from, Get get) {
  double sum = 0;
  int n = 0;
  for (const Diagnostics& d : h)
    if (d.time >= from && std::isfinite(get(d))) sum += get(d), ++n;
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

// The liquid in the domain is a half (quarter) drop when symmetry planes cut the body: the
// factor that gives the whole drop's area.
double mirrorFactor(const Scene& scene, const Body& drop) {
  double mirror = 1.0;
  for (int side = 0; side < 4; ++side) {
    if (scene.boundary[side] != BoundaryType::Symmetry) continue;
    const double plane = scene.sideCoordinate(side);
    const double c = side == kLeft || side == kRight ? drop.center.x() : drop.center.y();
    if (std::abs(c - plane) < drop.radius) mirror *= 2.0;
  }
  return mirror;
}

// Wetting metrics of a drop on a wall, averaged from time `from` on (the end window), against
// the exact cap of the same (mirrored) area at the target angle.
void wettingMetrics(const Scene& scene, const std::vector<Diagnostics>& history, double from,
                    std::vector<std::pair<std::string, double>>& m) {
  const double theta = targetContactAngle(scene);
  const Body& drop = *scene.drop();
  const double area = mirrorFactor(scene, drop) * history.front().liquidArea;
  // A drop centred on the meeting point of two walls sits in their corner.
  bool corner = false;
  for (int sx : {kLeft, kRight})
    for (int sy : {kBottom, kTop})
      corner |= scene.isWall(sx) && scene.isWall(sy) &&
                std::abs(drop.center.x() - scene.sideCoordinate(sx)) < 0.5 * scene.dx &&
                std::abs(drop.center.y() - scene.sideCoordinate(sy)) < 0.5 * scene.dx;
  // A cap on a circular solid or in a solid's wedge: the exact drop there.
  const bool capped = drop.shape == Body::Shape::Cap && drop.solid >= 0;
  auto exactAt = [&](double t) {
    return capped && drop.capOn == Body::CapOn::Circle ? exactCylinderCap(area, scene.solids[drop.solid].surface.radius(), t)
           : capped && drop.capOn == Body::CapOn::Wedge ? exactWedgeCap(area, 2 * drop.wedgeHalf, t)
           : corner                                     ? exactCornerCap(area, t)
                                                        : exactCap(area, t);
  };
  const Cap cap = exactAt(theta);
  const double deg = 180.0 / kPi;
  const double spread = meanFrom(history, from, [](const Diagnostics& d) { return d.spreadFactor; });
  // The angle the measured base means: the exact shape of this area whose wetted length is the
  // one measured (it shrinks as theta grows; bisection), a check on the circle fit that needs
  // no curvature (a straight surface in a wedge has none to fit).
  double lo = corner ? 0.25 * kPi + 1e-3 : 1e-3, hi = kPi - 1e-3;  // the corner's drop needs theta > 45 degrees
  auto wetted = [&](double t) { return exactAt(t).wetted / (2 * drop.radius); };
  double baseAngle = std::numeric_limits<double>::quiet_NaN();
  if (std::isfinite(spread) && std::isfinite(wetted(hi)) && spread <= wetted(lo) && spread >= wetted(hi)) {
    for (int k = 0; k < 100; ++k) (wetted(0.5 * (lo + hi)) > spread ? lo : hi) = 0.5 * (lo + hi);
    baseAngle = 0.5 * (lo + hi) * deg;
  }
  m.push_back({"contact_angle_fit_deg", meanFrom(history, from, [](const Diagnostics& d) { return d.contactAngleFitDeg; })});
  m.push_back({"contact_angle_base_deg", baseAngle});
  m.push_back({"contact_angle_local_deg", meanFrom(history, from, [](const Diagnostics& d) { return d.contactAngleLocalDeg; })});
  m.push_back({"contact_angle_fit_deg_exact", theta * deg});
  m.push_back({"spread_factor", spread});
  m.push_back({"spread_factor_exact", cap.wetted / (2 * drop.radius)});
  m.push_back({"drop_height", meanFrom(history, from, [](const Diagnostics& d) { return d.dropHeight; })});
  m.push_back({"drop_height_exact", cap.height});
  m.push_back({"fit_radius", meanFrom(history, from, [](const Diagnostics& d) { return d.fitRadius; })});
  m.push_back({"fit_radius_exact", cap.radius});
  m.push_back({"pressure_jump", meanFrom(history, from, [](const Diagnostics& d) { return d.pressureJump; })});
  m.push_back({"pressure_jump_exact", cap.bulge * scene.surfaceTension.alpha / cap.radius});
  m.push_back({"normal_deviation_deg", meanFrom(history, from, [](const Diagnostics& d) { return d.maxNormalDeviationDeg; })});
  double shear = 0.0;
  for (int b = 0; b < kWallShearBins; ++b)
    shear = std::max(shear, std::abs(meanFrom(history, from, [b](const Diagnostics& d) {
                      return d.wallShear.empty() ? std::numeric_limits<double>::quiet_NaN() : d.wallShear[b];
                    })));
  m.push_back({"max_wall_shear", shear});
  double peak = 0.0;  // largest binned shear at any output time
  for (const Diagnostics& d : history)
    for (double v : d.wallShear) peak = std::max(peak, std::abs(v));
  m.push_back({"peak_wall_shear", peak});

  // Impact (method.md 5): the largest spread over the run, when, and the first contact.
  double maxSpread = std::numeric_limits<double>::quiet_NaN(), tMax = maxSpread, tImpact = maxSpread;
  for (const Diagnostics& d : history) {
    if (!std::isfinite(d.spreadFactor)) continue;
    if (!std::isfinite(tImpact)) tImpact = d.time;
    if (!(d.spreadFactor <= maxSpread)) maxSpread = d.spreadFactor, tMax = d.time;
  }
  size_t detached = 0;
  for (const Diagnostics& d : history) detached = std::max(detached, d.detachedLiquid);
  m.push_back({"max_detached_liquid", double(detached)});
  m.push_back({"max_spread_factor", maxSpread});
  m.push_back({"time_of_max_spread", tMax});
  m.push_back({"time_of_impact", tImpact});
  const double U = drop.velocity.norm();
  if (U > 0) {
    const PhaseProps& liquid = scene.phases[kLiquid];
    const double D0 = 2 * drop.radius;
    const double We = liquid.rho0 * U * U * D0 / scene.surfaceTension.alpha;
    const double Re = liquid.mu > 0 ? liquid.rho0 * U * D0 / liquid.mu : std::numeric_limits<double>::infinity();
    m.push_back({"weber_number", We});
    m.push_back({"reynolds_number", Re});
    m.push_back({"max_spread_factor_eq15_thin_film", maxSpreadEq15(We, Re, theta, true)});
    m.push_back({"max_spread_factor_eq15_thick_film", maxSpreadEq15(We, Re, theta, false)});
  }
}
}  // namespace

void RestWatch::add(double time, double kineticEnergy, double spreadFactor) {
  rows_.push_back({time, kineticEnergy, spreadFactor});
  // Keep the rows of the last hold (the oldest one at or before time - hold).
  while (rows_.size() > 1 && rows_[1].time <= time - hold_) rows_.pop_front();
}

double RestWatch::spreadDrift() const {
  if (rows_.size() < 2) return NAN;
  double s = 0;
  for (const Row& r : rows_) s += r.spreadFactor;
  const double slope = leastSquaresSlope(rows_.size(), [&](size_t k) { return rows_[k].time; },
                                         [&](size_t k) { return rows_[k].spreadFactor; });
  return slope * hold_ / (s / rows_.size());  // NaN if a row has no base
}

bool RestWatch::atRest() const {
  if (std::isnan(kineticEnergy_) && std::isnan(spreadDrift_)) return false;
  if (rows_.empty() || rows_.back().time - rows_.front().time < hold_) return false;
  if (!std::isnan(kineticEnergy_)) {
    double sum = 0;
    for (const Row& r : rows_) sum += r.kineticEnergy;
    if (!(sum / rows_.size() < kineticEnergy_)) return false;
  }
  return std::isnan(spreadDrift_) || std::abs(spreadDrift()) < spreadDrift_;
}

RestWatch restWatch(const Scene& scene) {
  return RestWatch(scene.restKineticEnergy, scene.restSpreadDrift, scene.restHold);
}

RestWatch restWatch(const Scene& scene, const std::vector<Diagnostics>& history) {
  RestWatch rest = restWatch(scene);
  for (const Diagnostics& d : history) rest.add(d);
  return rest;
}

std::vector<std::pair<std::string, double>> caseMetrics(const Scene& scene,
                                                        const std::vector<Diagnostics>& history) {
  std::vector<std::pair<std::string, double>> m;
  if (history.empty()) return m;
  // The end window: with time.rest, the rest stretch of a run that ended at rest; otherwise
  // the last 20% of the run.
  const RestWatch rest = restWatch(scene, history);
  const double tFrom = rest.atRest() ? rest.since() : 0.8 * history.back().time;
  if (scene.stopsAtRest()) {
    m.push_back({"at_rest", rest.atRest() ? 1.0 : 0.0});
    m.push_back({"rest_time", rest.atRest() ? rest.since() : std::numeric_limits<double>::quiet_NaN()});
  }
  const Body* drop = scene.drop();
  if (!drop || !scene.surfaceTension.on) return m;
  const double alpha = scene.surfaceTension.alpha, R = drop->radius;
  const PhaseProps &in = scene.phases[kLiquid], &out = scene.phases[kGas];

  // Static drop: jump and spurious currents averaged over the end window.
  double jump = 0, ca = 0, caLiquid = 0, interface = 0;
  int count = 0;
  for (const Diagnostics& d : history) {
    if (d.time < tFrom || !std::isfinite(d.pressureJump)) continue;
    jump += d.pressureJump, ca += d.capillaryNumber, caLiquid += d.capillaryNumberLiquid;
    interface += d.interfaceParticles;
    ++count;
  }
  if (scene.wetting.model != WettingProps::Model::None) {
    wettingMetrics(scene, history, tFrom, m);
    return m;
  }
  if (count > 0 && !scene.velocityField.on) {
    m.push_back({"pressure_jump", jump / count});
    m.push_back({"pressure_jump_exact", alpha / R});
    // The same law for the radius of the liquid's lattice area (sum m / rho0: what the lattice
    // fills of the circle R) and of its area as compressed over the window (sum m / rho).
    const double mirror = mirrorFactor(scene, *drop);
    const double areaNow = meanFrom(history, tFrom, [](const Diagnostics& d) { return d.liquidAreaNow; });
    m.push_back({"pressure_jump_exact_lattice", alpha / std::sqrt(mirror * history.front().liquidArea / kPi)});
    m.push_back({"pressure_jump_exact_area", alpha / std::sqrt(mirror * areaNow / kPi)});
    m.push_back({"spurious_capillary_number", ca / count});
    m.push_back({"spurious_capillary_number_liquid", caLiquid / count});
    m.push_back({"interface_particles", interface / count});
  }

  if (scene.velocityField.on) {
    // The period and damping come from the liquid's quadrupole moment (the interface's mode-2
    // shape), which a full, half or quarter drop shows alike; the centre of mass moves only
    // in a modelled part (the paper's amplitude reading), the semi-axis is a second reading.
    std::vector<double> t, shape, xc, ax;
    for (const Diagnostics& d : history) {
      t.push_back(d.time);
      shape.push_back(d.deformation);
      xc.push_back(d.liquidCentreOfMass.x());
      ax.push_back(d.semiAxisX);
    }
    const double w0 = dropModeOmega0(2, alpha, in.rho0, out.rho0, R);
    const double gamma = dropModeDamping(2, in.mu, out.mu, in.rho0, out.rho0, R);
    const bool viscous = in.mu > 0.0 && out.mu > 0.0;
    const std::complex<double> exact = viscous ? dropModeExact(2, alpha, in.rho0, in.mu, out.rho0, out.mu, R)
                                               : std::complex<double>(-gamma, std::sqrt(std::max(0.0, w0 * w0 - gamma * gamma)));
    const double window = 0.15 * 2 * kPi / w0, start = scene.velocityField.atTime;
    const Oscillation mode = analyseOscillation(t, shape, start, window);
    const Oscillation com = analyseOscillation(t, xc, start, window);
    const Oscillation axis = analyseOscillation(t, ax, start, window);
    m.push_back({"period", mode.period});
    m.push_back({"period_exact", 2 * kPi / w0});  // inviscid mode 2
    m.push_back({"period_viscous_theory", 2 * kPi / exact.imag()});  // dropModeExact
    m.push_back({"period_irrotational_theory", dampedPeriod(w0, gamma)});
    m.push_back({"period_centre_of_mass", com.period});
    m.push_back({"period_semi_axis", axis.period});
    m.push_back({"oscillation_extrema", mode.extrema});
    m.push_back({"damping_rate", mode.dampingRate});
    m.push_back({"damping_rate_theory", -exact.real()});
    m.push_back({"damping_rate_irrotational_theory", gamma});
    if (viscous) {
      // The same theory for the radius of the liquid's lattice area (sum m / rho0): the drop
      // the lattice holds, whose area differs from pi R^2 by up to a few percent at coarse dx
      // and in no order (period ~ R^(3/2), viscous damping ~ 1 / R^2).
      const double Rl = std::sqrt(mirrorFactor(scene, *drop) * history.front().liquidArea / kPi);
      const std::complex<double> lattice = dropModeExact(2, alpha, in.rho0, in.mu, out.rho0, out.mu, Rl);
      m.push_back({"radius_lattice", Rl});
      m.push_back({"period_viscous_theory_lattice", 2 * kPi / lattice.imag()});
      m.push_back({"damping_rate_theory_lattice", -lattice.real()});
      // The damped cosine through the quadrupole moment from 0.1 after the kick over three
      // periods of the exact theory (the extrema-based `damping_rate` takes the last sample as
      // the rest value, which a drifting mean biases).
      const double T = 2 * kPi / exact.imag(), from = start + 0.1;
      if (history.back().time >= from + 3 * T) {
        const DampedCosine fit = fitDampedCosine(t, shape, from, from + 3 * T, exact.imag(), -exact.real());
        m.push_back({"period_fit", fit.period});
        m.push_back({"damping_rate_fit", fit.dampingRate});
      }
    }
    m.push_back({"amplitude", com.amplitude});
    m.push_back({"amplitude_half_range", com.halfRange});
    m.push_back({"amplitude_semi_axis", axis.amplitude});
  }
  return m;
}

}  // namespace droplet_sph
