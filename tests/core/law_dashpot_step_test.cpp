// Checks core/include/demfem/core/law/dashpot_step.hpp against hand-computed
// numbers; tests/validation/restitution_default_step_test.cpp checks what the
// three corrections give together.
#include <gtest/gtest.h>

#include <cmath>

#include "demfem/core/law/dashpot_step.hpp"

namespace demfem {
namespace {

TEST(DashpotStep, EndOfStepVelocityAddsHalfAStepOfAcceleration) {
  // vn = -1 m/s, a step before -1.2 m/s (so 0.2 m/s gained a step),
  // the spring grew by 8 N over the drift, m* = 2 kg, dt = 0.1 s:
  // vn_end = -1 + 0.5 (0.2) + 0.5 0.1 8 / 2 = -1 + 0.1 + 0.2 = -0.7 m/s
  EXPECT_NEAR(law::dashpot_velocity(-1.0, -1.2, 8.0, 2.0, 0.1), -0.7, 1e-15);
}

TEST(DashpotStep, AtRestTheEndOfStepVelocityIsZero) {
  // a contact at rest (static packing): no velocity, no change: no dashpot
  // force, so the static overlap is the spring's alone
  EXPECT_EQ(law::dashpot_velocity(0.0, 0.0, 0.0, 2.0, 0.1), 0.0);
  // steady approach with no spring change: the half-step velocity itself
  EXPECT_DOUBLE_EQ(law::dashpot_velocity(-0.3, -0.3, 0.0, 2.0, 0.1), -0.3);
  // and as dt vanishes with a steady velocity
  EXPECT_DOUBLE_EQ(law::dashpot_velocity(-0.3, -0.3, 8.0, 2.0, 0.0), -0.3);
}

TEST(DashpotStep, OnsetWeightIsHalfPlusTheFractionInContact) {
  // approach at 2 m/s, dt = 1e-3 s: one drift closes 2 mm
  EXPECT_DOUBLE_EQ(law::onset_weight(0.5e-3, -2.0, 1e-3), 0.75);  // touched a quarter step ago
  EXPECT_DOUBLE_EQ(law::onset_weight(1.5e-3, -2.0, 1e-3), 1.25);  // three quarters ago
  EXPECT_DOUBLE_EQ(law::onset_weight(2.0e-3, -2.0, 1e-3), 1.5);   // a whole step
  EXPECT_DOUBLE_EQ(law::onset_weight(5.0e-3, -2.0, 1e-3), 1.5);   // deeper: capped
  EXPECT_DOUBLE_EQ(law::onset_weight(0.0, -2.0, 1e-3), 0.5);      // at the sample
  EXPECT_DOUBLE_EQ(law::onset_weight(0.5e-3, 0.0, 1e-3), 1.0);    // not approaching
  EXPECT_DOUBLE_EQ(law::onset_weight(0.5e-3, 1.0, 1e-3), 1.0);
}

TEST(DashpotStep, ExitWeightCompletesTheLastStep) {
  // separating at 2 m/s, dt = 1e-3 s
  EXPECT_DOUBLE_EQ(law::exit_weight(0.5e-3, 2.0, 1e-3), 0.25);   // in contact 3/4 of the drift
  EXPECT_DOUBLE_EQ(law::exit_weight(1.5e-3, 2.0, 1e-3), -0.25);  // 1/4 of it: the step took too much
  EXPECT_DOUBLE_EQ(law::exit_weight(1.0e-3, 2.0, 1e-3), 0.0);    // half: the step was right
  EXPECT_DOUBLE_EQ(law::exit_weight(9.0e-3, 2.0, 1e-3), -0.5);   // capped
  EXPECT_DOUBLE_EQ(law::exit_weight(0.5e-3, 0.0, 1e-3), 0.0);    // not separating
  EXPECT_DOUBLE_EQ(law::exit_weight(0.5e-3, -1.0, 1e-3), 0.0);
}

TEST(DashpotStep, OnsetAndExitWeightsSumToTheBoxOverTheContact) {
  // A contact that touches s of a step before a sample and opens s_e after
  // another: the dashpot's weights over its steps (1/2 + s, then 1 ..., then
  // the exit's s_e - 1/2) sum to the time in contact over dt, less the whole
  // steps: (1/2 + s) + (s_e - 1/2) = s + s_e.
  const double v = 3.0, dt = 1e-3;
  for (double s : {0.1, 0.5, 0.9})
    for (double se : {0.2, 0.7}) {
      const double w = law::onset_weight(s * v * dt, -v, dt) + law::exit_weight((1.0 - se) * v * dt, v, dt);
      EXPECT_NEAR(w, s + se, 1e-12);
    }
}

}  // namespace
}  // namespace demfem
