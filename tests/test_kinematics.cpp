// The core's stress-update kinematics: eq. 67's strain increment, the rotation increment and
// the Jaumann rotation, against exact rotations.
#include <gtest/gtest.h>

#include <cmath>

#include "tsuchi/kinematics.hpp"

namespace {

using namespace tsuchi;

TEST(Kinematics, StrainAndRotationIncrements) {
  // Rigid rotation at angular velocity omega about z: v = (-omega y, omega x, 0).
  const double omega = 0.3, dt = 0.01;
  const double L[3][3] = {{0.0, -omega, 0.0}, {omega, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  double de[6], w[3];
  strain_and_rotation_increments(L, dt, de, w);
  for (double e : de) EXPECT_EQ(e, 0.0);  // no strain in a rigid rotation
  EXPECT_DOUBLE_EQ(w[2], -omega * dt);    // W_xy = (L_xy - L_yx) / 2
  // Simple shear v_x = gamma_dot y: eps_xy = gamma_dot dt / 2 (tensor component).
  const double S[3][3] = {{0.0, 2.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  strain_and_rotation_increments(S, dt, de, w);
  EXPECT_DOUBLE_EQ(de[XY], 0.01);
  EXPECT_DOUBLE_EQ(w[2], 0.01);
  EXPECT_EQ(de[XX], 0.0);
}

TEST(Kinematics, JaumannRotationFollowsARigidRotation) {
  // A uniaxial stress along x, rotated by +90 degrees about z in many small increments, must
  // end up along y; the trace is unchanged at every increment.
  const int steps = 4000;
  const double dtheta = 0.5 * M_PI / steps;
  double s[6] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const double w[3] = {0.0, 0.0, -dtheta};  // W_xy for a counter-clockwise rotation
  for (int k = 0; k < steps; ++k) {
    rotate_stress_jaumann(s, w);
    ASSERT_NEAR(s[XX] + s[YY] + s[ZZ], 1.0, 1e-12);
    if (k == steps / 2 - 1) {  // 45 degrees: R diag(1,0) R^T = [[1/2, 1/2], [1/2, 1/2]]
      EXPECT_NEAR(s[XY], 0.5, 1e-3);
      EXPECT_NEAR(s[XX], 0.5, 1e-3);
    }
  }
  // explicit increments: the error is O(dtheta) overall, here about 3e-4
  EXPECT_NEAR(s[XX], 0.0, 1e-3);
  EXPECT_NEAR(s[YY], 1.0, 1e-3);
  EXPECT_NEAR(s[XY], 0.0, 1e-3);
  EXPECT_EQ(s[ZZ], 0.0);
  EXPECT_EQ(s[XZ], 0.0);
  EXPECT_EQ(s[YZ], 0.0);
}

TEST(Kinematics, JaumannLeavesAnIsotropicStressAlone) {
  double s[6] = {-5.0, -5.0, -5.0, 0.0, 0.0, 0.0};
  const double w[3] = {0.01, -0.02, 0.03};
  rotate_stress_jaumann(s, w);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(s[k], -5.0);
  for (int k = 3; k < 6; ++k) EXPECT_NEAR(s[k], 0.0, 1e-15);
}

}  // namespace
