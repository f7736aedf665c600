// Dynamic contact angle (paper section 4.5, method.md 3): Hoffman's function (eq. 17), its
// inverse, Kistler's law (eq. 16), and the contact-line speed from the measured spread radius.
#pragma once
#include <cstddef>
#include <deque>
#include <limits>
#include <utility>

namespace droplet_sph {

// Eq. 17: f_H(x) = acos(1 - 2 tanh(5.16 (x / (1 + 1.31 x^0.99))^0.706)), x >= 0, radians.
double hoffman(double x);
// Inverse of eq. 17 for theta in (0, pi): a bisection in log x over [1e-30, 1e12] (f_H is
// monotone; f_H^-1 is 1.4e-7 at 1 degree and 7.3e10 at 179), relative tolerance 1e-13.
double hoffmanInverse(double theta);
// Eq. 16: theta_D = f_H(Ca + f_H^-1(theta_e)) while the line advances (Ca > 0); theta_e while
// it rests or recedes (Ca <= 0; a signed Ca would reach theta_D = 0, full wetting, as soon as
// |Ca| > f_H^-1(theta_e)).
double kistlerAngle(double capillaryNumber, double thetaE);

// The least-squares slope dv/dt of n samples (t(k), v(k)), from centred sums (round-off
// safe); NaN unless the times differ.
template <class Time, class Value>
double leastSquaresSlope(size_t n, Time t, Value v) {
  double tm = 0, vm = 0;
  for (size_t k = 0; k < n; ++k) tm += t(k), vm += v(k);
  tm /= n, vm /= n;
  double stt = 0, stv = 0;
  for (size_t k = 0; k < n; ++k) stt += (t(k) - tm) * (t(k) - tm), stv += (t(k) - tm) * (v(k) - vm);
  return stt > 0 ? stv / stt : std::numeric_limits<double>::quiet_NaN();
}

// Rate of change of a noisy signal (the spread radius, which moves in jumps of about dx as
// the outermost liquid particle changes): the least-squares slope of the samples of the last
// `window` of time. NaN until two samples span a tenth of the window.
class SlopeFilter {
public:
  explicit SlopeFilter(double window) : window_(window) {}
  void add(double t, double value);
  void reset() { samples_.clear(); }
  double slope() const;
  double window() const { return window_; }

  struct Sample {
    double t, value;
  };
  const std::deque<Sample>& samples() const { return samples_; }
  void restore(std::deque<Sample> samples) { samples_ = std::move(samples); }

private:
  double window_;
  std::deque<Sample> samples_;
};

}  // namespace droplet_sph
