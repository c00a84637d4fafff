// LineSearch.h: the backtracking, Armijo's test, the round-off thresholds and
// the Levenberg-Marquardt schedule shared by NewtonMinimizer, the
// TrajectoryOptimizer and the ChompPlanner.

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "framework/solvers/LineSearch.h"

namespace flexgraph {
namespace {

namespace ls = linesearch;

TEST(LineSearch, BacktrackingTriesShrinkingStepsUntilOneIsAccepted) {
    std::vector<double> tried;
    const auto accepted = ls::backtrack({.initial = 0.8, .shrink = 0.5}, [&](double alpha) {
        tried.push_back(alpha);
        return alpha < 0.15;
    });
    ASSERT_TRUE(accepted.has_value());
    EXPECT_EQ(*accepted, 0.1);
    EXPECT_EQ(tried, (std::vector<double>{0.8, 0.4, 0.2, 0.1}));
}

TEST(LineSearch, BacktrackingStopsAtTheTrialLimitOrTheSmallestStep) {
    int trials = 0;
    EXPECT_FALSE(ls::backtrack({.maxTrials = 5}, [&](double) { return ++trials, false; }));
    EXPECT_EQ(trials, 5);
    std::vector<double> tried;
    EXPECT_FALSE(ls::backtrack({.shrink = 0.1, .smallest = 5e-3}, [&](double alpha) {
        tried.push_back(alpha);
        return false;
    }));
    ASSERT_EQ(tried.size(), 3u); // 1, 0.1, 0.01; 0.001 is below the smallest
    EXPECT_EQ(tried.back(), 1.0 * 0.1 * 0.1);
    EXPECT_FALSE(ls::backtrack({.maxTrials = 0}, [](double) { return true; }));
}

TEST(LineSearch, ArmijoAcceptsTheNewtonStepOfAQuadraticAndRejectsAnOvershoot) {
    // E(x) = (x - 1)^2 from x = 0: g = -2, the Newton step dx = 1, slope g dx = -2.
    const auto energy = [](double x) {
        return (x - 1) * (x - 1);
    };
    const double slope = -2;
    EXPECT_TRUE(ls::sufficientDecrease(energy(1.0), energy(0.0), 1.0, slope, ls::armijoCoefficient));
    EXPECT_FALSE(ls::sufficientDecrease(energy(2.0), energy(0.0), 2.0, slope, ls::armijoCoefficient));
    // A decrease far below c alpha |slope| = 2e-4 is not sufficient.
    EXPECT_FALSE(ls::sufficientDecrease(energy(0.0) - 1e-20, energy(0.0), 1.0, slope, ls::armijoCoefficient));
}

TEST(LineSearch, RoundoffIsRelativeAbove1JAndAbsoluteBelow) {
    EXPECT_EQ(ls::relativeRoundoff, 64 * std::numeric_limits<double>::epsilon());
    EXPECT_EQ(ls::energyRoundoff(1e6), ls::relativeRoundoff * 1e6);
    EXPECT_EQ(ls::energyRoundoff(-1e6), ls::relativeRoundoff * 1e6);
    EXPECT_EQ(ls::energyRoundoff(1e-9), ls::relativeRoundoff);
    const double e = 12345.678;
    EXPECT_TRUE(ls::changeWithinRoundoff(e + 30 * e * std::numeric_limits<double>::epsilon(), e));
    EXPECT_FALSE(ls::changeWithinRoundoff(e + 100 * e * std::numeric_limits<double>::epsilon(), e));
    // negligibleAgainst is relative to |E| alone: nothing is negligible against 0.
    EXPECT_TRUE(ls::negligibleAgainst(0.0, 0.0));
    EXPECT_FALSE(ls::negligibleAgainst(1e-300, 0.0));
    EXPECT_TRUE(ls::negligibleAgainst(1e-12, 1e3));
}

TEST(LineSearch, ShiftScheduleRisesTenfoldFrom1e8AndFallsBackToNone) {
    double mu = 0;
    std::vector<double> raised;
    for (int k = 0; k < 4; ++k)
        raised.push_back(mu = ls::ShiftSchedule::raised(mu));
    EXPECT_EQ(raised, (std::vector<double>{1e-8, 1e-8 * 10, 1e-8 * 10 * 10, 1e-8 * 10 * 10 * 10}));
    int accepted = 0;
    while (mu > 0) {
        mu = ls::ShiftSchedule::lowered(mu);
        ++accepted;
    }
    EXPECT_EQ(accepted, 4); // 1e-5, 1e-6, 1e-7, 1e-8, then none
    EXPECT_EQ(ls::ShiftSchedule::lowered(0.0), 0.0);
}

} // namespace
} // namespace flexgraph
