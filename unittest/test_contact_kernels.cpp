/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE: the contact kernels on their own (no LAMMPS)
------------------------------------------------------------------------- */

#include "contact_kernels.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace LAMMPS_NS::GranularCohesive;

namespace {
constexpr double KN = 1000.0, REFF = 0.25, FC = 0.01, RANGE = 0.01;

double contact_force(double delta)
{
  return rognon_contact_force(KN, std::sqrt(REFF * delta), delta, FC);
}
double contact_energy(double delta)
{
  return rognon_contact_energy(KN, std::sqrt(REFF * delta), delta, FC, RANGE);
}
}    // namespace

TEST(RognonNormal, ForceIsContinuousAndVanishesAtTheRange)
{
  EXPECT_DOUBLE_EQ(contact_force(0.0), -FC);
  EXPECT_DOUBLE_EQ(rognon_gap_force(FC, RANGE, 0.0), -FC);
  EXPECT_DOUBLE_EQ(rognon_gap_force(FC, RANGE, -0.5 * RANGE), -0.5 * FC);
  EXPECT_NEAR(rognon_gap_force(FC, RANGE, -RANGE), 0.0, 1e-18);
}

TEST(RognonNormal, EnergyIsContinuousAndZeroBeyondTheRange)
{
  EXPECT_DOUBLE_EQ(contact_energy(0.0), -0.5 * FC * RANGE);
  EXPECT_DOUBLE_EQ(rognon_gap_energy(FC, RANGE, 0.0), -0.5 * FC * RANGE);
  EXPECT_NEAR(rognon_gap_energy(FC, RANGE, -RANGE), 0.0, 1e-18);
}

TEST(RognonNormal, ForceIsTheDerivativeOfTheEnergy)
{
  const double h = 1e-7;
  for (double delta : {1e-4, 3e-3, 0.02, 0.1}) {
    const double numeric = (contact_energy(delta + h) - contact_energy(delta - h)) / (2 * h);
    EXPECT_NEAR(numeric, contact_force(delta), 1e-6 * std::fabs(contact_force(delta)) + 1e-9);
  }
  for (double delta : {-0.9 * RANGE, -0.5 * RANGE, -0.1 * RANGE}) {
    const double numeric =
        (rognon_gap_energy(FC, RANGE, delta + h) - rognon_gap_energy(FC, RANGE, delta - h)) /
        (2 * h);
    EXPECT_NEAR(numeric, rognon_gap_force(FC, RANGE, delta), 1e-9);
  }
}

TEST(RognonNormal, ZeroLoadOverlapBalancesCohesion)
{
  const double delta_eq = rognon_equilibrium_overlap(KN, REFF, FC);
  EXPECT_NEAR(delta_eq, std::pow(FC / (KN * std::sqrt(REFF)), 2.0 / 3.0), 1e-15);
  EXPECT_NEAR(contact_force(delta_eq), 0.0, 1e-15);
  EXPECT_LT(contact_force(0.9 * delta_eq), 0.0);
  EXPECT_GT(contact_force(1.1 * delta_eq), 0.0);
}

TEST(SlidingVelocity, IncludesTheSurfaceVelocityOfBothGrains)
{
  const double n[3] = {1.0, 0.0, 0.0};
  const double vr[3] = {0.3, 0.2, -0.1};
  const double wi[3] = {0.0, 0.0, 1.0}, wj[3] = {0.0, 0.5, 0.0};
  double vtr[3];
  contact_sliding_velocity(vr, vr[0], n, 1.0, wi, 2.0, wj, vtr);
  // (R_i w_i + R_j w_j) x n = (0, 1, 1) x (1, 0, 0) = (0, 1, -1)
  EXPECT_DOUBLE_EQ(vtr[0], 0.0);
  EXPECT_DOUBLE_EQ(vtr[1], 0.2 - 1.0);
  EXPECT_DOUBLE_EQ(vtr[2], -0.1 + 1.0);
}

TEST(SpringDashpotSlider, AccumulatesBelowTheLimit)
{
  const double n[3] = {0.0, 0.0, 1.0}, rate[3] = {1.0, -2.0, 0.0};
  double spring[3] = {0.0, 0.0, 0.0}, force[3];
  const double k = 10.0, g = 0.5, dt = 1e-3;
  for (int step = 1; step <= 5; step++) {
    EXPECT_FALSE(spring_dashpot_slider(spring, n, rate, k, g, 1e3, dt, true, force));
    for (int d = 0; d < 3; d++) {
      EXPECT_NEAR(spring[d], step * dt * rate[d], 1e-15);
      EXPECT_NEAR(force[d], -k * spring[d] - g * rate[d], 1e-14);
    }
  }
}

TEST(SpringDashpotSlider, RotatesIntoTheTangentPlaneKeepingItsLength)
{
  const double s = std::sqrt(0.5);
  const double n[3] = {s, 0.0, s}, rate[3] = {0.0, 0.0, 0.0};
  double spring[3] = {1.0, 1.0, 0.0}, force[3];
  const double length = std::sqrt(2.0);
  spring_dashpot_slider(spring, n, rate, 1.0, 0.0, 1e3, 1e-3, true, force);
  EXPECT_NEAR(dot3(spring, n), 0.0, 1e-15);
  EXPECT_NEAR(std::sqrt(dot3(spring, spring)), length, 1e-15);
}

TEST(SpringDashpotSlider, CapsAtTheCoulombLimitAndResetsTheSpring)
{
  const double n[3] = {0.0, 0.0, 1.0}, rate[3] = {0.2, 0.1, 0.0};
  double spring[3] = {3.0, -1.0, 0.0}, force[3];
  const double k = 10.0, g = 2.0, fcrit = 0.7;
  EXPECT_TRUE(spring_dashpot_slider(spring, n, rate, k, g, fcrit, 1e-3, true, force));
  EXPECT_NEAR(std::sqrt(dot3(force, force)), fcrit, 1e-15);
  for (int d = 0; d < 3; d++) EXPECT_NEAR(force[d], -k * spring[d] - g * rate[d], 1e-14);
}

TEST(SpringDashpotSlider, LeavesTheSpringAloneWithoutUpdate)
{
  const double n[3] = {0.0, 0.0, 1.0}, rate[3] = {0.2, 0.1, 0.0};
  double spring[3] = {3.0, -1.0, 0.5}, force[3];
  EXPECT_TRUE(spring_dashpot_slider(spring, n, rate, 10.0, 2.0, 0.7, 1e-3, false, force));
  EXPECT_DOUBLE_EQ(spring[0], 3.0);
  EXPECT_DOUBLE_EQ(spring[1], -1.0);
  EXPECT_DOUBLE_EQ(spring[2], 0.5);
  EXPECT_NEAR(std::sqrt(dot3(force, force)), 0.7, 1e-15);
}

TEST(SpringDashpotSlider, ZeroStiffnessStaysFinite)
{
  const double n[3] = {0.0, 0.0, 1.0}, rate[3] = {5.0, 0.0, 0.0};
  double spring[3] = {0.0, 0.0, 0.0}, force[3];
  for (int step = 0; step < 3; step++)
    spring_dashpot_slider(spring, n, rate, 0.0, 1.0, 0.1, 1e-3, true, force);
  for (int d = 0; d < 3; d++) {
    EXPECT_TRUE(std::isfinite(spring[d]));
    EXPECT_TRUE(std::isfinite(force[d]));
  }
  EXPECT_NEAR(std::sqrt(dot3(force, force)), 0.1, 1e-15);
}
