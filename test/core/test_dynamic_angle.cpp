// Dynamic contact angle (method.md 3): Hoffman's function and its inverse, Kistler's law,
// the contact-line speed filter; and the eq. 15 maximum spread the impact cases compare with.
#include <gtest/gtest.h>

#include <cmath>

#include "droplet_sph/core/Analysis.hpp"
#include "droplet_sph/core/DynamicAngle.hpp"
#include "droplet_sph/core/Types.hpp"

using namespace droplet_sph;

namespace {
constexpr double kRad = kPi / 180.0;
}

TEST(DynamicAngle, HoffmanInverseRoundTrip) {
  // f_H(f_H^-1(theta)) = theta for 1..179 degrees to 1e-9 rad. The bisection stops
  // at 1e-13 in log x; f_H's slope in log x is at most ~1 rad, so ~1e-13 rad is expected.
  for (int deg = 1; deg <= 179; ++deg) {
    const double theta = deg * kRad;
    EXPECT_NEAR(hoffman(hoffmanInverse(theta)), theta, 1e-9) << deg << " degrees";
  }
}

TEST(DynamicAngle, HoffmanInverseMatchesTheListedValues) {
  // method.md 3 lists f_H^-1 to 2-3 significant digits; each tolerance is half a unit of
  // the last digit given.
  struct Ref {
    double deg, x, tol;
  };
  for (const Ref& r : {Ref{1, 1.4e-7, 0.05e-7}, Ref{60, 0.0144, 0.00005}, Ref{90, 0.0444, 0.00005},
                       Ref{120, 0.108, 0.0005}, Ref{175, 2.23, 0.005}, Ref{178, 131, 0.5}, Ref{179, 7.3e10, 0.05e10}})
    EXPECT_NEAR(hoffmanInverse(r.deg * kRad), r.x, r.tol) << r.deg << " degrees";
  EXPECT_TRUE(std::isnan(hoffmanInverse(0.0)));
  EXPECT_TRUE(std::isnan(hoffmanInverse(kPi)));
  EXPECT_EQ(hoffman(0.0), 0.0);
}

TEST(DynamicAngle, KistlerLaw) {
  for (double deg : {30.0, 90.0, 150.0}) {
    const double thetaE = deg * kRad;
    // At rest the law returns theta_e (to the round trip's accuracy).
    EXPECT_NEAR(kistlerAngle(0.0, thetaE), thetaE, 1e-12);
    // Receding or unknown speed: theta_e exactly (method.md 3: no signed Ca).
    EXPECT_EQ(kistlerAngle(-0.5, thetaE), thetaE);
    EXPECT_EQ(kistlerAngle(NAN, thetaE), thetaE);
    // Strictly increasing in Ca while advancing, toward 180 degrees.
    double last = thetaE;
    for (double ca = 1e-4; ca < 1e3; ca *= 3) {
      const double theta = kistlerAngle(ca, thetaE);
      EXPECT_GT(theta, last) << "Ca " << ca;
      last = theta;
    }
    EXPECT_GT(last, 175 * kRad);
  }
  // The glycerin impact (method.md 5): Ca ~ 2.6 at impact gives theta_D near 175-178.
  EXPECT_GT(kistlerAngle(2.6, 95 * kRad), 175 * kRad);
  EXPECT_LT(kistlerAngle(2.6, 95 * kRad), 178 * kRad);
}

TEST(DynamicAngle, SlopeFilterRecoversASpeedFromQuantisedPositions) {
  // A line moving at 0.7 whose position is only known to steps of dx = 0.01 (as a contact
  // line jumps from particle to particle): over a window of 10 dx / U the least-squares
  // slope is within ~dx / window = 0.07 U of the truth; asserted to 10%.
  SlopeFilter f(10 * 0.01 / 0.7);
  EXPECT_TRUE(std::isnan(f.slope()));
  const double U = 0.7, dx = 0.01;
  for (int k = 0; k <= 4000; ++k) {
    const double t = k * 1e-4;
    f.add(t, std::floor(U * t / dx) * dx);
    if (t > 2 * f.window()) {
      EXPECT_NEAR(f.slope(), U, 0.1 * U) << "t " << t;
    }
  }
  f.reset();
  EXPECT_TRUE(std::isnan(f.slope()));
}

TEST(Impact, Eq15MatchesTheSolvedValues) {
  // method.md 5 gives D_max/D0 at We = 6.86, Re = 440 to 4 significant digits (tolerance:
  // half a unit of the last one), h* < delta / h* > delta.
  struct Ref {
    double deg, thin, thick;
  };
  for (const Ref& r : {Ref{50, 2.509, 4.373}, Ref{70, 2.416, 4.026}, Ref{90, 2.306, 3.626}, Ref{100, 2.250, 3.425},
                       Ref{110, 2.194, 3.235}, Ref{130, 2.094, 2.913}, Ref{145, 2.034, 2.739},
                       Ref{160, 1.993, 2.626}, Ref{175, 1.974, 2.575}}) {
    EXPECT_NEAR(maxSpreadEq15(6.86, 440, r.deg * kRad, true), r.thin, 5e-4) << r.deg;
    EXPECT_NEAR(maxSpreadEq15(6.86, 440, r.deg * kRad, false), r.thick, 5e-4) << r.deg;
  }
}
