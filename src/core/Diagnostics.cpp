#include "droplet_sph/core/Diagnostics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "droplet_sph/core/Wetting.hpp"

namespace droplet_sph {

namespace {

constexpr double kDeg = 180.0 / kPi;

// Algebraic (Kasa) circle fit: least squares of x^2 + y^2 + D x + E y + F = 0.
bool fitCircle(const std::vector<Vec2>& pts, Vec2& centre, double& radius) {
  if (pts.size() < 5) return false;
  Eigen::MatrixXd A(pts.size(), 3);
  Eigen::VectorXd b(pts.size());
  for (size_t k = 0; k < pts.size(); ++k) {
    A.row(k) << pts[k].x(), pts[k].y(), 1.0;
    b(k) = -pts[k].squaredNorm();
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  centre = Vec2(-0.5 * c(0), -0.5 * c(1));
  const double r2 = centre.squaredNorm() - c(2);
  if (!(r2 > 0)) return false;
  radius = std::sqrt(r2);
  return true;
}

// Direction of the total-least-squares line through the points (principal axis).
Vec2 lineDirection(const std::vector<Vec2>& pts) {
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : pts) mean += p;
  mean /= double(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const Vec2& p : pts) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  return es.eigenvectors().col(1);
}

// A line slower than this capillary number (mu U / alpha) takes its foot from the fitted
// circle's arc (footOfArc).
constexpr double kArcCapillaryNumber = 1e-3;

// The foot of a line is moved to the wall along an interface at no less than this angle to it
// (cot 5 degrees = 11.4: a line's first-layer height, dx / 2, becomes at most 5.7 dx along it).
constexpr double kMinFootAngleDeg = 5.0;

// Where the interface near a contact line meets the wall, along the wall from the line
// toward the gas: the arc of the fit's radius R through the line's interface points `near`,
// cut with the wall's tangent line at the line. Points p = T + u t + (u^2 / 2R) n on an arc
// about its point T (t the tangent, the fitted line `chord`; n toward the centre; u from T
// along t) have their centroid at T + <u^2> / (2R) n: so T = centroid - <u^2> / (2R) n and
// the centre T + R n. It reads the foot from the interface above the first layer, where the
// particles of the first layer, held by the wall and spaced wider at the line, do not mark it.
// NaN where the points do not lie on that arc (an RMS distance above dx / 2), where it misses
// the wall, or where its foot lands farther than the points reach.
double footOfArc(const ContactLine& cl, const std::vector<Vec2>& near, const Vec2& centroid, const Vec2& chord,
                 double R, bool concave, double reach, double dx) {
  Vec2 n(-chord.y(), chord.x());  // across the interface, into the liquid
  if (n.dot(cl.towardGas) > 0) n = -n;
  if (concave) n = -n;            // a meniscus curves about a centre in the gas
  double u2 = 0.0;
  for (const Vec2& p : near) u2 += std::pow((p - centroid).dot(chord), 2);
  u2 /= double(near.size());
  const Vec2 c = centroid + (R - u2 / (2 * R)) * n;
  double off2 = 0.0;
  for (const Vec2& p : near) off2 += std::pow((p - c).norm() - R, 2);
  if (off2 / double(near.size()) > 0.25 * dx * dx) return NAN;
  const double hc = (c - cl.point).dot(cl.wallNormal), sc = (c - cl.point).dot(cl.wallTangent);
  if (!(R > std::abs(hc))) return NAN;
  // The wall crossing on the gas's side of the centre for a drop, the liquid's for a meniscus.
  const double sign = cl.gasTowardPlusS() ? 1.0 : -1.0;
  const double foot = sign * (sc + (concave ? -sign : sign) * std::sqrt(R * R - hc * hc));
  return std::abs(foot) < reach ? foot : NAN;
}

// The contact-angle, spread, shear and normal diagnostics of method.md 4.
void measureWetting(const Solver& solver, Diagnostics& d) {
  const Scene& scene = solver.scene();
  const ParticleSet& ps = solver.particles();
  const Body* drop = scene.drop();
  const std::vector<Wall> walls = sceneWalls(scene);
  if (!drop || walls.empty() || !(scene.phases[kGas].present || scene.freeSurface)) return;
  const double dx = scene.dx, band = 1.5 * solver.kernel().support();

  // The wetted wall: most liquid in the first fluid layer.
  std::vector<FirstLayer> layers;
  const std::vector<ContactLine> all = findContactLines(ps, scene, walls, &layers);
  const int best = wettedWall(layers);
  if (best < 0) return;
  const Wall& w = walls[best];
  d.wettedWall = best;
  std::vector<ContactLine> lines;
  for (const ContactLine& cl : all)
    if (cl.wall == best) lines.push_back(cl);
  if (lines.empty()) return;
  // Along-wall extent of the domain, to tell real lines from mirrored ones.
  // (A solid's surface has no images: all its lines are real.)
  const bool alongX = w.side == kBottom || w.side == kTop;
  const double sLo = w.side < 0 ? -HUGE_VAL : alongX ? scene.xmin : scene.ymin;
  const double sHi = w.side < 0 ? HUGE_VAL : alongX ? scene.xmax : scene.ymax;

  // Interface points: midpoints of nearest liquid-gas neighbour pairs (the C = 0.5 crossing),
  // at a free surface dx / 2 out along the normal from each particle of the outermost layer;
  // mirrored across symmetry planes so a half drop gives its whole arc.
  const PairList& pl = solver.pairs();
  std::vector<Vec2> pts;
  for (size_t i = 0; i < ps.nFluid; ++i) {
    if (ps.phase[i] != kLiquid) continue;
    if (scene.freeSurface) {
      const double g = ps.gradC[i].norm();
      if (solver.supportFill()[i] < kOuterLayerFill && g > 0.0) pts.push_back(ps.r[i] + 0.5 * dx / g * ps.gradC[i]);
      continue;
    }
    for (uint32_t k = pl.start[i]; k < pl.start[i + 1]; ++k) {
      const int32_t j = pl.j[k];
      const Vec2 rij = ps.r[i] - ps.r[j];
      if (ps.phase[j] != kGas || rij.squaredNorm() >= pl.support2 || rij.squaredNorm() > 2.25 * dx * dx) continue;
      pts.push_back(ps.r[i] - 0.5 * rij);
    }
  }
  const size_t nReal = pts.size();
  for (int side = 0; side < 4; ++side) {
    if (scene.boundary[side] != BoundaryType::Symmetry) continue;
    const double plane = scene.sideCoordinate(side);
    const size_t n = pts.size();
    for (size_t k = 0; k < n; ++k) {
      Vec2 q = pts[k];
      (side == kLeft || side == kRight ? q.x() : q.y()) = 2 * plane - (side == kLeft || side == kRight ? q.x() : q.y());
      pts.push_back(q);
    }
  }

  // (a) circle fit above the wall band.
  std::vector<Vec2> arc;
  double top = 0.0;
  for (const Vec2& q : pts) {
    top = std::max(top, w.height(q));
    if (w.height(q) > band) arc.push_back(q);
  }
  d.dropHeight = top;
  Vec2 c;
  double R;
  if (fitCircle(arc, c, R)) {
    d.fitCentre = c;
    d.fitRadius = R;
    // The angle inside the liquid between the circle and the wall where they meet: on a flat
    // wall cos = -yc / R, yc the centre's height above the wall; on a polygon above the line of
    // the face under each contact line, averaged over the lines (a solid's signed distance
    // would measure a centre inside it from its nearest face, perhaps the far one; in a wedge
    // the lines stand on two faces); on a circular solid of radius Rs, its centre d from the
    // drop's, cos = (Rs^2 + R^2 - d^2) / (2 R Rs) (the flat one as Rs grows).
    double cosine;
    if (w.surface.isCircle()) {
      const double Rs = w.surface.radius(), dc = (c - w.surface.centre()).norm();
      cosine = (Rs * Rs + R * R - dc * dc) / (2 * R * Rs);
    } else if (w.surface.isHalfPlane()) {
      cosine = -w.height(c) / R;
    } else {
      double above = 0.0;
      for (const ContactLine& cl : lines) above += cl.wallNormal.dot(c - cl.point) / lines.size();
      cosine = -above / R;
    }
    // Which side of the circle the liquid is on: the colour gradients of the liquid's surface
    // particles above the band point away from the centre for a drop, toward it for a concave
    // meniscus (a wedge below 90 - phi / 2), whose angle inside the liquid is the supplement.
    std::vector<size_t> surface;  // the liquid's surface particles above the band
    for (size_t i = 0; i < ps.nFluid; ++i)
      if (ps.phase[i] == kLiquid && ps.hasPi[i] && w.height(ps.r[i]) >= band) surface.push_back(i);
    double outward = 0.0;
    for (size_t i : surface) outward += ps.gradC[i].dot(ps.r[i] - c);
    const double side = outward < 0 ? -1.0 : 1.0;
    d.liquidOutsideFit = side < 0;
    // A circle that does not reach the wall (|cos| > 1: a short arc fitted badly) has no angle.
    if (std::abs(cosine) <= 1.0) d.contactAngleFitDeg = std::acos(side * cosine) * kDeg;
    // Normal deviation: computed liquid normals vs the fitted circle's, above the band.
    double worst = 0.0;
    for (size_t i : surface) {
      const double g = ps.gradC[i].norm();
      if (g == 0.0) continue;
      const Vec2 exact = side * (ps.r[i] - c).normalized();
      worst = std::max(worst, std::acos(std::clamp(exact.dot(ps.gradC[i] / g), -1.0, 1.0)) * kDeg);
    }
    d.maxNormalDeviationDeg = worst;
  }

  // (b) the local angle at each real contact line: the straight line fitted to the interface
  // points within 8/3 of a kernel support of the line (8 h for the quintic), and within R / 2
  // where a circle fit R meets the wall (on a small cap a wider window reaches around the top),
  // leaving out those less than dx above the wall (the first layer, which the wetting model
  // acts on), turned back to the wall along the interface's curvature: on an arc of radius R
  // the tangent turns by s / R over an arc length s, so the fitted line, the tangent at its
  // points' centroid a distance s_c from the line, reads the angle at the wall less s_c / R on
  // a drop (more on a concave meniscus). R is the circle fit's (a) where that circle meets the
  // wall; without one the line's own angle.
  //
  // The foot on the wall: a line is found in the first layer, between two particles at a mean
  // height z above the wall; for a line at rest its foot is where the arc through its own
  // interface points meets the wall (footOfArc), otherwise z cot(theta) farther toward the gas
  // (theta the line's local angle, else the fit's). Without a foot the base is that of the
  // first layer, short of the wall's by 2 z cot(theta), an O(dx) error of every D/D0.
  double sumLocal = 0.0;
  int nLocal = 0;
  const double reach = 8.0 / 3.0 * solver.kernel().support();
  // The fitted circle is the interface's shape near a line at rest only: a moving line bends
  // it within its viscous region (Cox-Voinov, theta^3 - theta_s^3 = 9 Ca ln(L / lambda)).
  const double ca = scene.wetting.model != WettingProps::Model::None ? solver.wetting().lineCapillaryNumber() : NAN;
  const bool lineAtRest = std::abs(ca) < kArcCapillaryNumber;
  const double window = std::isfinite(d.contactAngleFitDeg) ? std::min(reach, 0.5 * d.fitRadius) : reach;
  std::vector<std::pair<double, double>> feet;  // (s, foot toward the gas) of each real line
  for (const ContactLine& cl : lines) {
    if (cl.s < sLo || cl.s > sHi) continue;  // a mirrored image
    LineView view{cl.point, cl.towardGas, cl.wallNormal};
    double arcFoot = NAN;
    std::vector<Vec2> near;
    Vec2 centroid = Vec2::Zero();
    for (size_t k = 0; k < nReal; ++k)
      if ((pts[k] - cl.point).norm() < window && w.height(pts[k]) >= dx) near.push_back(pts[k]), centroid += pts[k];
    ++d.contactLines;
    if (near.size() >= 3) {
      centroid /= double(near.size());
      Vec2 chord = lineDirection(near);
      if (chord.dot(cl.wallNormal) < 0) chord = -chord;
      double theta = std::acos(std::clamp(chord.dot(-cl.towardGas), -1.0, 1.0));
      if (std::isfinite(d.contactAngleFitDeg)) theta += (d.liquidOutsideFit ? -1.0 : 1.0) * (centroid - cl.point).norm() / d.fitRadius;
      theta = std::clamp(theta, 0.0, kPi);
      const Vec2 dir = -std::cos(theta) * cl.towardGas + std::sin(theta) * cl.wallNormal;
      view.interface = dir;
      view.localDeg = theta * kDeg;
      (cl.gasTowardPlusS() ? d.contactAngleRightDeg : d.contactAngleLeftDeg) = view.localDeg;
      sumLocal += view.localDeg, ++nLocal;
      if (std::isfinite(d.contactAngleFitDeg) && lineAtRest)
        arcFoot = footOfArc(cl, near, centroid, chord, d.fitRadius, d.liquidOutsideFit, window, dx);
    }
    const double theta = std::isfinite(view.localDeg) ? view.localDeg : d.contactAngleFitDeg;
    // The layer's foot, z cot(theta); the arc's where there is one within dx of it (the
    // layer's crossing is off by a fraction of its spacing; an arc farther off is not this
    // interface's, e.g. the rim of a spreading lamella).
    double foot = 0.0;
    if (std::isfinite(theta)) {  // always, where there is an arc: it needs the fit and a local angle
      const double t = std::clamp(theta, kMinFootAngleDeg, 180.0 - kMinFootAngleDeg) / kDeg;
      foot = std::max(cl.layerHeight, 0.0) / std::tan(t);
      if (std::isfinite(arcFoot) && std::abs(arcFoot - foot) <= dx) foot = arcFoot;
      view.point = w.closest(w.at(cl.s + (cl.gasTowardPlusS() ? foot : -foot))).point;
    }
    feet.emplace_back(cl.s, foot);
    d.lineViews.push_back(view);
  }
  if (nLocal > 0) d.contactAngleLocalDeg = sumLocal / nLocal;

  // Spread: the first layer's liquid segment along the wall (a half drop mirrored), lengthened
  // by the feet of the two lines that end it, and never below zero (above 90 degrees the feet
  // point inward: on a short segment they would cross).
  double sMin = 0, sMax = 0;
  const bool based = baseExtent(scene, walls, best, lines, sMin, sMax);
  if (based) {
    // The foot of the line that ends the segment at s: the line itself, its image across a
    // symmetry plane at the wall's end, or on a closed surface the line one length back; none
    // at a wall's end.
    const double length = w.surface.isHalfPlane() ? 0.0 : w.surface.length(), tol = 1e-9 * dx;
    auto near = [&](double a, double b) { return std::isfinite(a) && std::abs(a - b) < tol; };
    auto footAt = [&](double s) {
      for (const auto& [ls, foot] : feet)
        if (near(ls, s) || (length > 0 && near(ls + length, s)) || near(2 * sLo - ls, s) || near(2 * sHi - ls, s))
          return foot;
      return 0.0;
    };
    const double base = std::max(0.0, sMax - sMin + footAt(sMin) + footAt(sMax));
    d.spreadRadius = 0.5 * base;
    d.spreadFactor = base / (2 * drop->radius);
  }

  // Wall shear du/dn in the first fluid layer (no-slip wall at rest: u_t / height), binned
  // by the distance from the drop centre to the domain side on that side.
  const double sc = based ? 0.5 * (sMin + sMax) : w.s(drop->center);
  std::vector<double> sum(kWallShearBins, 0.0), count(kWallShearBins, 0.0);
  for (size_t i = 0; i < (w.side >= 0 ? ps.nFluid : 0); ++i) {  // domain sides only (binned to their ends)
    const SurfacePoint q = w.closest(ps.r[i]);
    const double h = q.distance;
    if (h <= 0 || h >= dx) continue;
    const double s = q.s;
    const double end = s >= sc ? sHi : sLo;
    if (end == sc) continue;
    const double f = (s - sc) / (end - sc);
    const int bin = std::min(kWallShearBins - 1, static_cast<int>(f * kWallShearBins));
    if (bin < 0) continue;
    const double outward = s >= sc ? 1.0 : -1.0;
    sum[bin] += outward * ps.v[i].dot(q.tangent) / h;
    count[bin] += 1;
  }
  d.wallShear.assign(kWallShearBins, 0.0);
  for (int b = 0; b < kWallShearBins; ++b) d.wallShear[b] = count[b] > 0 ? sum[b] / count[b] : 0.0;
}

}  // namespace

Diagnostics measure(const Solver& solver) {
  const ParticleSet& ps = solver.particles();
  const Scene& scene = solver.scene();
  Diagnostics d;
  d.time = solver.time();
  d.step = solver.stepCount();
  d.dt = solver.dt();
  for (size_t i = 0; i < ps.nFluid; ++i) {
    const double ke = 0.5 * ps.m[i] * ps.v[i].squaredNorm();
    const bool liquid = ps.phase[i] == kLiquid;
    (liquid ? d.kineticEnergyLiquid : d.kineticEnergyGas) += ke;
    (liquid ? d.massLiquid : d.massGas) += ps.m[i];
    if (liquid) d.liquidAreaNow += ps.m[i] / ps.rho[i];
    d.momentum += ps.m[i] * ps.v[i];
    d.maxDensityDev =
        std::max(d.maxDensityDev, std::abs(ps.rho[i] / scene.phases[ps.phase[i]].rho0 - 1.0));
    d.maxSpeed = std::max(d.maxSpeed, ps.v[i].norm());
    if (liquid) d.maxSpeedLiquid = std::max(d.maxSpeedLiquid, ps.v[i].norm());
  }
  // Liquid particles cut off from the liquid: no liquid neighbour (ghost images count)
  // within 2 dx, so surrounded by gas or wall.
  if (scene.phases[kGas].present || scene.freeSurface) {
    const PairList& pl = solver.pairs();
    const double r2 = 4.0 * scene.dx * scene.dx;
    for (size_t i = 0; i < ps.nFluid; ++i) {
      if (ps.phase[i] != kLiquid) continue;
      bool joined = false;
      for (uint32_t k = pl.start[i]; k < pl.start[i + 1] && !joined; ++k)
        joined = ps.phase[pl.j[k]] == kLiquid && (ps.r[i] - ps.r[pl.j[k]]).squaredNorm() < std::min(r2, pl.support2);
      d.detachedLiquid += !joined;
    }
  }
  if (scene.phases[kLiquid].present) d.liquidArea = d.massLiquid / scene.phases[kLiquid].rho0;
  d.wallPenetrations = solver.wallPenetrations();
  d.wallPenetrationDepth = solver.maxWallPenetrationDepth();
  d.wallReflections = solver.wallReflections();
  d.interfaceParticles = solver.interfaceParticles();
  if (scene.surfaceTension.on) {
    d.capillaryNumber = scene.phases[kLiquid].mu * d.maxSpeed / scene.surfaceTension.alpha;
    d.capillaryNumberLiquid = scene.phases[kLiquid].mu * d.maxSpeedLiquid / scene.surfaceTension.alpha;
  }

  if (scene.wetting.model == WettingProps::Model::Corrected) {
    d.thetaDDeg = solver.wetting().thetaD() * 180.0 / kPi;
    d.thetaAdvancingDeg = solver.wetting().thetaAdvancing() * 180.0 / kPi;
    d.thetaRecedingDeg = solver.wetting().thetaReceding() * 180.0 / kPi;
    d.lineForceOnWalls = solver.wetting().wallReaction();
    const std::vector<double>& shear = solver.wetting().lineWallShear();
    if (!shear.empty()) d.lineWallShear = std::accumulate(shear.begin(), shear.end(), 0.0) / shear.size();
  }
  if (scene.wetting.model != WettingProps::Model::None) {
    d.contactLineSpeed = solver.wetting().lineSpeed();
    d.contactLineCapillaryNumber = solver.wetting().lineCapillaryNumber();
  }
  measureWetting(solver, d);
  const Body* drop = scene.drop();
  if (!drop) return d;
  // About the drop's circle: the fitted one when it sits on a wall, else the initial one.
  const bool onWall = std::isfinite(d.fitRadius);
  const Vec2 c = onWall ? d.fitCentre : drop->center;
  const double R = onWall ? d.fitRadius : drop->radius, band = solver.kernel().support(), dx = scene.dx;
  const std::vector<Wall> walls = sceneWalls(scene);
  auto nearWall = [&](const Vec2& r) {
    for (const Wall& w : walls)
      if (w.height(r) < band) return true;
    return false;
  };
  double mass = 0, pIn = 0, pOut = 0, nIn = 0, nOut = 0, extent = 0, quadrupole = 0;
  Vec2 com = Vec2::Zero();
  for (size_t i = 0; i < ps.nFluid; ++i) {
    const Vec2 rel = ps.r[i] - c;
    const double dist = rel.norm();
    if (ps.phase[i] == kLiquid) {
      mass += ps.m[i];
      com += ps.m[i] * ps.r[i];
      const Vec2 fromStart = ps.r[i] - drop->center;
      quadrupole += ps.m[i] * (fromStart.x() * fromStart.x() - fromStart.y() * fromStart.y());
      if ((d.liquidOutsideFit ? dist > R + band : dist < R - band) && !nearWall(ps.r[i])) pIn += ps.p[i], nIn += 1;
      if (std::abs(rel.y()) < dx) extent = std::max(extent, std::abs(rel.x()) + 0.5 * dx);
    } else if ((d.liquidOutsideFit ? dist < R - band : dist > R + band) && !nearWall(ps.r[i])) {
      pOut += ps.p[i], nOut += 1;
    }
  }
  if (mass > 0) d.liquidCentreOfMass = com / mass, d.deformation = quadrupole / mass;
  if (extent > 0) d.semiAxisX = extent;
  if (scene.freeSurface) nOut = 1;  // the outside is at p = 0
  if (nIn > 0 && nOut > 0) d.pressureJump = pIn / nIn - pOut / nOut;
  return d;
}

}  // namespace droplet_sph
