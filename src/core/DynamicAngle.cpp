#include "droplet_sph/core/DynamicAngle.hpp"

#include <cmath>
#include <limits>

namespace droplet_sph {

double hoffman(double x) {
  if (x <= 0.0) return 0.0;
  const double z = x / (1.0 + 1.31 * std::pow(x, 0.99));
  return std::acos(1.0 - 2.0 * std::tanh(5.16 * std::pow(z, 0.706)));
}

double hoffmanInverse(double theta) {
  const double pi = std::acos(-1.0);
  if (!(theta > 0.0 && theta < pi)) return std::numeric_limits<double>::quiet_NaN();
  double lo = std::log(1e-30), hi = std::log(1e12);
  // f_H(e^lo) < theta < f_H(e^hi) for theta in [1e-4, 179.99] degrees; outside, the bracket's end.
  while (hi - lo > 1e-13) {
    const double mid = 0.5 * (lo + hi);
    (hoffman(std::exp(mid)) < theta ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

double kistlerAngle(double capillaryNumber, double thetaE) {
  if (!(capillaryNumber > 0.0)) return thetaE;
  return hoffman(capillaryNumber + hoffmanInverse(thetaE));
}

void SlopeFilter::add(double t, double value) {
  samples_.push_back({t, value});
  while (samples_.size() > 2 && samples_.front().t < t - window_) samples_.pop_front();
}

double SlopeFilter::slope() const {
  const size_t n = samples_.size();
  if (n < 2 || samples_.back().t - samples_.front().t < 0.1 * window_)
    return std::numeric_limits<double>::quiet_NaN();
  return leastSquaresSlope(n, [&](size_t k) { return samples_[k].t; }, [&](size_t k) { return samples_[k].value; });
}

}  // namespace droplet_sph
