// Kernel properties on a lattice: partition of unity, zero gradient sum, positivity,
// and dW/dr against a finite difference of W.
#include <gtest/gtest.h>

#include <cmath>

#include "droplet_sph/core/Kernels.hpp"
#include "droplet_sph/core/Types.hpp"

using namespace droplet_sph;

namespace {

// tolW / tolGrad: bounds on |sum W dx^2 - 1| and |sum grad W dx^2| h on the lattice.
// They are the lattice quadrature errors of each kernel at that h/dx, measured over a
// grid of offsets inside one cell (quintic 1.0: 1.5e-4 / 8.1e-4; quintic 1.3: 5.6e-5 /
// 3.1e-4; C2 1.3: 1.05e-2 / 5.0e-2; C2 2.0: 1.2e-3 / 8.9e-3; C4 1.5: 3.0e-3 / 1.8e-2;
// C4 2.0: 4.2e-4 / 3.4e-3), with 1.5x headroom. A wrong normalisation, support or
// derivative sign gives errors of order 1. (Wendland kernels need h/dx >= ~2 for 1e-3.)
struct Case {
  KernelType type;
  double hOverDx;
  double tolW, tolGrad;
};

class KernelTest : public ::testing::TestWithParam<Case> {};

TEST_P(KernelTest, PartitionOfUnityAndZeroGradientOnLattice) {
  const double dx = 0.01;
  const Kernel k(GetParam().type, GetParam().hOverDx * dx);
  const int n = static_cast<int>(std::ceil(k.support() / dx)) + 1;
  // Sample points off the lattice nodes so that the gradient sum is a real check.
  for (const Vec2& x : {Vec2(0.0, 0.0), Vec2(0.3 * dx, 0.1 * dx), Vec2(0.5 * dx, 0.5 * dx),
                        Vec2(0.25 * dx, 0.5 * dx)}) {
    double sumW = 0.0;
    Vec2 sumGrad = Vec2::Zero();
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) {
        const Vec2 d = x - Vec2(i * dx, j * dx);
        const double r = d.norm();
        sumW += k.W(r) * dx * dx;
        if (r > 0) sumGrad += k.dWdr(r) * d / r * dx * dx;
      }
    EXPECT_NEAR(sumW, 1.0, GetParam().tolW) << kernelTypeName(k.type()) << " at " << x.transpose();
    EXPECT_LT(sumGrad.norm() * k.h(), GetParam().tolGrad) << kernelTypeName(k.type());
  }
}

TEST_P(KernelTest, PositiveCompactAndDerivativeMatchesFiniteDifference) {
  const Kernel k(GetParam().type, 0.02 * GetParam().hOverDx);
  const double s = k.support();
  EXPECT_EQ(k.W(s), 0.0);
  EXPECT_EQ(k.W(1.01 * s), 0.0);
  EXPECT_EQ(k.dWdr(1.01 * s), 0.0);
  for (int i = 0; i < 200; ++i) {
    const double r = s * (i + 0.5) / 200.0;
    EXPECT_GT(k.W(r), 0.0);
    EXPECT_LE(k.dWdr(r), 0.0);
    const double e = 1e-7 * s;
    const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
    // Central difference error O(e^2 W''') is ~1e-10 of the scale W(0)/h.
    EXPECT_NEAR(k.dWdr(r), fd, 1e-6 * k.W(0) / k.h()) << "r/h = " << r / k.h();
  }
}

TEST_P(KernelTest, IntegralOverThePlaneIsOne) {
  const Kernel k(GetParam().type, 1.0);
  // Radial integral 2 pi int_0^s W(r) r dr by the midpoint rule, 20000 intervals.
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = k.support() * (i + 0.5) / n;
    sum += k.W(r) * r;
  }
  EXPECT_NEAR(2 * kPi * sum * k.support() / n, 1.0, 1e-7);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest,
                         ::testing::Values(Case{KernelType::QuinticSpline, 1.0, 2.2e-4, 1.2e-3},
                                           Case{KernelType::QuinticSpline, 1.3, 8.4e-5, 4.6e-4},
                                           Case{KernelType::WendlandC2, 1.3, 1.6e-2, 7.5e-2},
                                           Case{KernelType::WendlandC2, 2.0, 1.8e-3, 1.3e-2},
                                           Case{KernelType::WendlandC4, 1.5, 4.5e-3, 2.7e-2},
                                           Case{KernelType::WendlandC4, 2.0, 6.3e-4, 5.0e-3}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(kernelTypeName(info.param.type)) + "_h" +
                                  std::to_string(static_cast<int>(10 * info.param.hOverDx + 0.5));
                         });

TEST(KernelNames, RoundTripAndReject) {
  for (auto t : {KernelType::QuinticSpline, KernelType::WendlandC2, KernelType::WendlandC4})
    EXPECT_EQ(kernelTypeFromName(kernelTypeName(t)), t);
  EXPECT_THROW(kernelTypeFromName("cubic"), std::invalid_argument);
}

}  // namespace
