// Newton's physical stopping rule (NewtonRaphsonSolver newtonDecrementThreshold
// and estimateCorrectionThreshold) against the round-off rule alone: a soft
// rubber cantilever of 20 beam elements, clamped at one end, falls under
// gravity and swings through large rotations for 0.5 s (backward Euler,
// dt = 5 ms, chord steps with rho = 0.1). Stopping once the Newton decrement
// still to come is below 1e-14 J keeps this swinging (hardly damped) beam
// within a fraction of a micrometre of the round-off rule's trajectory with
// fewer iterations, and a looser threshold moves it more; a correction
// threshold that no iterate can meet leaves the round-off rule in charge,
// bit for bit.

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "support/FallingCantilever.h"

namespace flexgraph {
namespace {

/// Chord steps with rho = 0.1 and the stopping attributes under test.
test::CantileverRun simulate(const std::string& stopping) {
    return test::simulateFallingCantilever("reuseFactorization=\"0.1\" " + stopping);
}

TEST(NewtonDecrementThreshold, StopsEarlierOnTheSameTrajectory) {
    const test::CantileverRun strict = simulate("");
    EXPECT_LT(strict.frames.back().center.z(), -0.05) << "the tip should have fallen";
    const auto run = [&](const char* threshold) {
        const test::CantileverRun physical = simulate(std::string("newtonDecrementThreshold=\"") + threshold + "\"");
        const test::FrameDifference d = test::largestDifference(strict, physical);
        std::printf("%s J: %ld iterations (round-off rule: %ld); largest difference %.2e m, %.2e rad\n", threshold,
                    physical.newtonIterations, strict.newtonIterations, d.position, d.angle);
        EXPECT_LT(physical.newtonIterations, strict.newtonIterations) << threshold;
        return d;
    };
    const test::FrameDifference tight = run("1e-14"), loose = run("1e-12");
    EXPECT_LT(tight.position, 5e-7); // m, of a tip travel of ~0.1 m (measured 1.4e-7)
    EXPECT_LT(tight.angle, 1e-5);    // rad (measured 2.1e-6)
    // The threshold is the knob: a looser one moves the trajectory more
    // (measured 2.7e-6 m, 6.5e-5 rad at 1e-12 J, for 0.61 of the iterations).
    EXPECT_GT(loose.position, tight.position);
    EXPECT_LT(loose.position, 1e-5);
}

TEST(NewtonDecrementThreshold, AnUnreachableCorrectionThresholdLeavesTheRoundoffRule) {
    test::expectIdentical(simulate(""),
                          simulate(R"(newtonDecrementThreshold="1e-12" estimateCorrectionThreshold="1e-300")"));
}

TEST(NewtonDecrementThreshold, RunsAreDeterministic) {
    const std::string stopping = R"(newtonDecrementThreshold="1e-12" estimateCorrectionThreshold="1e-6")";
    test::expectIdentical(simulate(stopping), simulate(stopping));
}

} // namespace
} // namespace flexgraph
