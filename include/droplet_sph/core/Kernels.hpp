// Smoothing kernels, normalised in 2D: integral of W over the plane is 1.
// W(r) and dW/dr(r) (called F in the Hu-Adams notation, F <= 0).
#pragma once
#include <string>

namespace droplet_sph {

enum class KernelType { QuinticSpline, WendlandC2, WendlandC4 };

class Kernel {
public:
  Kernel(KernelType type, double h);

  // Kernel value at distance r (zero at and beyond the support).
  double W(double r) const {
    const double q = r * invH_;
    switch (type_) {
      case KernelType::QuinticSpline: {
        // Morris 1997 quintic spline, support 3h.
        const double a = 3.0 - q, b = 2.0 - q, c = 1.0 - q;
        double w = 0.0;
        if (q < 3.0) w += a * a * a * a * a;
        if (q < 2.0) w -= 6.0 * b * b * b * b * b;
        if (q < 1.0) w += 15.0 * c * c * c * c * c;
        return norm_ * w;
      }
      case KernelType::WendlandC2: {
        if (q >= 2.0) return 0.0;
        const double a = 1.0 - 0.5 * q, a2 = a * a;
        return norm_ * a2 * a2 * (2.0 * q + 1.0);
      }
      case KernelType::WendlandC4: {
        if (q >= 2.0) return 0.0;
        const double a = 1.0 - 0.5 * q, a2 = a * a;
        return norm_ * a2 * a2 * a2 * (35.0 / 12.0 * q * q + 3.0 * q + 1.0);
      }
    }
    return 0.0;
  }

  // dW/dr at distance r (<= 0).
  double dWdr(double r) const {
    const double q = r * invH_;
    switch (type_) {
      case KernelType::QuinticSpline: {
        const double a = 3.0 - q, b = 2.0 - q, c = 1.0 - q;
        double d = 0.0;
        if (q < 3.0) d -= 5.0 * a * a * a * a;
        if (q < 2.0) d += 30.0 * b * b * b * b;
        if (q < 1.0) d -= 75.0 * c * c * c * c;
        return norm_ * invH_ * d;
      }
      case KernelType::WendlandC2: {
        if (q >= 2.0) return 0.0;
        const double a = 1.0 - 0.5 * q;
        return -5.0 * norm_ * invH_ * q * a * a * a;
      }
      case KernelType::WendlandC4: {
        if (q >= 2.0) return 0.0;
        const double a = 1.0 - 0.5 * q, a5 = a * a * a * a * a;
        return -(7.0 / 3.0) * norm_ * invH_ * q * (5.0 * q + 2.0) * a5;
      }
    }
    return 0.0;
  }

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
