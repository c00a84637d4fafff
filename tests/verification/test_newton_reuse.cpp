// Newton with factorisation reuse (NewtonRaphsonSolver reuseFactorization,
// chord steps with the last factor) against plain Newton: a soft rubber
// cantilever of 20 beam elements, clamped at one end, falls under gravity
// and swings through large rotations for 0.5 s (backward Euler, dt = 5 ms).
// Both runs use the same stopping tests, so they follow the same trajectory
// to the solver's tolerance, while the reusing one factorises far less
// often. Each run is deterministic.

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "support/FallingCantilever.h"

namespace flexgraph {
namespace {

test::CantileverRun simulate(const char* reuse) {
    return test::simulateFallingCantilever(std::string("reuseFactorization=\"") + reuse + "\"");
}

TEST(NewtonReuse, ChordStepsFollowTheSameTrajectoryWithFewerFactorisations) {
    const test::CantileverRun plain = simulate("0"), reusing = simulate("0.1");
    // The tip has fallen and swung far: a large-rotation test.
    const Vec3 tip = plain.frames.back().center;
    EXPECT_LT(tip.z(), -0.05) << "the tip should have fallen";
    const test::FrameDifference d = test::largestDifference(plain, reusing);
    std::printf("plain: %ld iterations, %d factorisations; reuse: %ld iterations, %d factorisations; "
                "largest difference %.2e m, %.2e rad\n",
                plain.newtonIterations, plain.factorizations, reusing.newtonIterations, reusing.factorizations,
                d.position, d.angle);
    EXPECT_LT(d.position, 1e-7); // m, of a tip travel of ~0.1 m (measured 8.8e-9)
    EXPECT_LT(d.angle, 1e-6);    // measured 1.8e-7
    EXPECT_LT(reusing.factorizations, plain.factorizations / 2);
}

TEST(NewtonReuse, RunsAreDeterministic) {
    test::expectIdentical(simulate("0.1"), simulate("0.1"));
}

} // namespace
} // namespace flexgraph
