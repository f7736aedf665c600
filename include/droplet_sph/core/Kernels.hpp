// Smoothing kernels, normalised in 2D: integral of W over the plane is 1.
// W(r) and dW/dr(r) (called F in the Hu-Adams notation, F <= 0).
#pragma once
#include <cmath>
#include <string>

namespace droplet_sph {

enum class KernelType { QuinticSpline, WendlandC2, WendlandC4 };

// The kernel shapes in q = r / h before normalisation: w(q) and dw/dq together, zero at and
// beyond the support, without branches (the pair list evaluates them for every pair).
namespace shape {
// max(x, 0), exactly, without a branch: (x + |x|) / 2. std::max and x > 0 ? x : 0 both
// became a compare and a branch, mispredicted in a disordered particle state.
inline double positive(double x) { return 0.5 * (x + std::fabs(x)); }
// Morris 1997 quintic spline, support 3h.
struct Quintic {
  void operator()(double q, double& w, double& dw) const {
    const double a = positive(3.0 - q), b = positive(2.0 - q), c = positive(1.0 - q);
    const double a4 = a * a * a * a, b4 = b * b * b * b, c4 = c * c * c * c;
    w = a4 * a - 6.0 * (b4 * b) + 15.0 * (c4 * c);
    dw = -5.0 * a4 + 30.0 * b4 - 75.0 * c4;
  }
};
// Wendland C2 in 2D, support 2h.
struct WendlandC2 {
  void operator()(double q, double& w, double& dw) const {
    const double a = positive(1.0 - 0.5 * q), a3 = a * a * a;
    w = a3 * a * (2.0 * q + 1.0);
    dw = -5.0 * q * a3;
  }
};
// Wendland C4 in 2D, support 2h.
struct WendlandC4 {
  void operator()(double q, double& w, double& dw) const {
    const double a = positive(1.0 - 0.5 * q), a5 = a * a * a * a * a;
    w = a5 * a * (35.0 / 12.0 * q * q + 3.0 * q + 1.0);
    dw = -(7.0 / 3.0) * q * (5.0 * q + 2.0) * a5;
  }
};
}  // namespace shape

class Kernel {
public:
  Kernel(KernelType type, double h);

  // Calls f(shape) with this kernel's shape functor, so that a loop over pairs can be
  // compiled once per kernel type.
  template <class F>
  decltype(auto) withShape(F&& f) const {
    switch (type_) {
      case KernelType::WendlandC2: return f(shape::WendlandC2{});
      case KernelType::WendlandC4: return f(shape::WendlandC4{});
      case KernelType::QuinticSpline: break;
    }
    return f(shape::Quintic{});
  }
  // Kernel value at distance r (zero at and beyond the support).
  double W(double r) const {
    double w = 0.0, dw = 0.0;
    withShape([&](auto s) { s(r * invH_, w, dw); });
    return norm_ * w;
  }
  // dW/dr at distance r (<= 0).
  double dWdr(double r) const {
    double w = 0.0, dw = 0.0;
    withShape([&](auto s) { s(r * invH_, w, dw); });
    return gradNorm() * dw;
  }
  double norm() const { return norm_; }               // W = norm w(q)
  double gradNorm() const { return norm_ * invH_; }   // dW/dr = gradNorm dw/dq
  double invH() const { return invH_; }

  double h() const { return h_; }
  double support() const { return support_; }  // radius beyond which W = 0
  KernelType type() const { return type_; }

private:
  KernelType type_;
  double h_, invH_, norm_, support_;
};

// "quintic" | "wendland_c2" | "wendland_c4"; throws std::invalid_argument otherwise.
KernelType kernelTypeFromName(const std::string& name);
const char* kernelTypeName(KernelType type);
// Support radius in units of h for a kernel type (3 for quintic, 2 for Wendland).
double kernelSupportInH(KernelType type);

}  // namespace droplet_sph
