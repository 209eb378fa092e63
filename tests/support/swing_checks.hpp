#pragma once
// Checks on swing plans shared by the curve and the engine tests.
#include <gtest/gtest.h>

#include "leggo/trajectory/swing_plan.hpp"

namespace leggo::test {

/// Left and right limits of position, velocity and acceleration at each join
/// of a swing plan, from the curves on either side (in time, not curve, units).
inline void expectC2AtJoins(const trajectory::SwingPlan& plan) {
  for (int i = 0; i + 1 < plan.curveCount(); ++i) {
    const double t_left = (plan.curveEnd(i) - plan.curveStart(i)) / plan.rate();
    const double t_right = (plan.curveEnd(i + 1) - plan.curveStart(i + 1)) / plan.rate();
    const auto& l = plan.curve(i);
    const auto& r = plan.curve(i + 1);
    EXPECT_LT((l.position(1) - r.position(0)).norm(), 1e-12);
    EXPECT_LT((l.derivative(1) / t_left - r.derivative(0) / t_right).norm(), 1e-9);
    EXPECT_LT((l.secondDerivative(1) / (t_left * t_left) - r.secondDerivative(0) / (t_right * t_right)).norm(), 1e-7);
  }
}

}  // namespace leggo::test
