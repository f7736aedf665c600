#include "droplet_sph/core/CapGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "droplet_sph/core/Types.hpp"

namespace droplet_sph {

Cap exactCap(double area, double theta) {
  const double R = std::sqrt(area / (theta - std::sin(theta) * std::cos(theta)));
  return {R, 2 * R * std::sin(theta), R * (1 - std::cos(theta))};
}

Cap exactWedgeCap(double area, double phi, double theta) {
  const double a = 0.5 * phi, psi = theta + a - 0.5 * kPi;
  const bool straight = std::abs(psi) < 1e-6;
  // The segment's area over the half-chord squared, (psi - sin psi cos psi) / sin^2 psi: odd in
  // psi, 2 psi / 3 near 0.
  const double seg = straight ? 2 * psi / 3 : (psi - std::sin(psi) * std::cos(psi)) / std::pow(std::sin(psi), 2);
  const double unit = std::sin(a) * std::cos(a) + std::pow(std::sin(a), 2) * seg;
  if (!(unit > 0) || !(phi > 0 && phi < kPi)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  const double L = std::sqrt(area / unit), half = L * std::sin(a);
  // Apex at the origin, bisector +y: the arc's points (R sin u, c + R cos u), u in [-psi, psi],
  // with the signed radius R = half / sin psi and the centre c = L cos a - R cos psi; a point
  // (x, y) lies y sin a - |x| cos a from the nearer face.
  double height = 0.0;
  if (!straight) {
    const double R = half / std::sin(psi), c = L * std::cos(a) - R * std::cos(psi);
    for (int k = 0; k <= 4000; ++k) {
      const double u = psi * (2.0 * k / 4000 - 1.0);
      height = std::max(height, (c + R * std::cos(u)) * std::sin(a) - std::abs(R * std::sin(u)) * std::cos(a));
    }
  } else {
    height = L * std::cos(a) * std::sin(a);  // the chord's middle
  }
  const double radius = straight ? HUGE_VAL : half / std::abs(std::sin(psi));
  return {radius, 2 * L, height, straight ? 0.0 : psi > 0 ? 1.0 : -1.0};
}

Cap exactCornerCap(double area, double theta) {
  if (!(theta > 0.25 * kPi)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  // The 90-degree wedge, measured along one wall: it wets L = wetted / 2 of it; the arc's
  // highest point above that wall is on the other wall (L) up to 90 degrees, beyond it the
  // circle's top, R (1 - cos theta) (its centre is then inside the quadrant).
  const Cap w = exactWedgeCap(area, 0.5 * kPi, theta);
  const double L = 0.5 * w.wetted;
  return {w.radius, L, theta <= 0.5 * kPi ? L : w.radius * (1 - std::cos(theta))};
}

double cylinderCapDistance(double R, double Rs, double theta) {
  return std::sqrt(Rs * Rs + R * R - 2 * R * Rs * std::cos(theta));
}

namespace {
// The part of a disc of radius R outside a disc of radius Rs whose centre is d away.
double discOutside(double R, double Rs, double d) {
  if (d >= R + Rs) return kPi * R * R;
  if (d <= std::abs(R - Rs)) return R > Rs ? kPi * (R * R - Rs * Rs) : 0.0;
  const double a = std::acos(std::clamp((d * d + R * R - Rs * Rs) / (2 * d * R), -1.0, 1.0));
  const double b = std::acos(std::clamp((d * d + Rs * Rs - R * R) / (2 * d * Rs), -1.0, 1.0));
  const double lens = R * R * (a - 0.5 * std::sin(2 * a)) + Rs * Rs * (b - 0.5 * std::sin(2 * b));
  return kPi * R * R - lens;
}
}  // namespace

Cap exactCylinderCap(double area, double Rs, double theta) {
  auto liquid = [&](double R) { return discOutside(R, Rs, cylinderCapDistance(R, Rs, theta)); };
  // The liquid grows with R at a fixed angle: bracket, then bisect to round-off.
  double lo = 0.0, hi = std::sqrt(area / kPi) + Rs;
  while (liquid(hi) < area) hi *= 2;
  for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) (liquid(0.5 * (lo + hi)) < area ? lo : hi) = 0.5 * (lo + hi);
  const double R = 0.5 * (lo + hi), d = cylinderCapDistance(R, Rs, theta);
  const double phi = std::acos(std::clamp((Rs * Rs + d * d - R * R) / (2 * Rs * d), -1.0, 1.0));
  return {R, 2 * Rs * phi, d + R - Rs};
}

}  // namespace droplet_sph
