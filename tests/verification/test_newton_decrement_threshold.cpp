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

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/BeamScenes.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr int elements = 20;
constexpr double length = 0.2; // m

std::string fallingCantilever(const std::string& stopping) {
    std::vector<Rigid3> frames(elements + 1);
    std::string lines;
    for (int i = 0; i <= elements; ++i) {
        frames[i].center = Vec3(length * i / elements, 0, 0);
        frames[i].orientation = Quat::Identity();
        if (i < elements)
            lines += std::to_string(i) + " " + std::to_string(i + 1) + " ";
    }
    return R"(<Node name="root" gravity="0 0 -9.81" dt="0.005">
  <EulerImplicitSolver rayleighMass="0.5"/>
  <NewtonRaphsonSolver reuseFactorization="0.1" )" +
           stopping + R"(/>
  <SparseLDLSolver name="linear"/>
  <MechanicalObject template="Rigid3d" name="frames" position=")" +
           test::framesText(frames) + R"("/>
  <MeshTopology lines=")" +
           lines + R"("/>
  <BeamFEMForceField youngModulus="4e6" poissonRatio="0.45" radius="2e-3"/>
  <BeamMass massDensity="1150"/>
  <FixedProjectiveConstraint indices="0"/>
</Node>)";
}

struct Trajectory {
    std::vector<Rigid3> frames;
    long newtonIterations = 0;
};

Trajectory simulate(const std::string& stopping) {
    auto sim = test::makeSimulation(fallingCantilever(stopping));
    for (int k = 0; k < 100; ++k)
        sim->step();
    return {test::componentAt<MechanicalObjectRigid3>(*sim, "/frames").d_position.value(),
            sim->statistics().newtonIterations};
}

struct Difference {
    double position = 0; // m
    double angle = 0;    // rad
};

Difference largestDifference(const Trajectory& a, const Trajectory& b) {
    Difference d;
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
        d.position = std::max(d.position, (a.frames[i].center - b.frames[i].center).norm());
        d.angle = std::max(d.angle, a.frames[i].orientation.angularDistance(b.frames[i].orientation));
    }
    return d;
}

TEST(NewtonDecrementThreshold, StopsEarlierOnTheSameTrajectory) {
    const Trajectory strict = simulate("");
    EXPECT_LT(strict.frames.back().center.z(), -0.05) << "the tip should have fallen";
    const auto run = [&](const char* threshold) {
        const Trajectory physical = simulate(std::string("newtonDecrementThreshold=\"") + threshold + "\"");
        const Difference d = largestDifference(strict, physical);
        std::printf("%s J: %ld iterations (round-off rule: %ld); largest difference %.2e m, %.2e rad\n", threshold,
                    physical.newtonIterations, strict.newtonIterations, d.position, d.angle);
        EXPECT_LT(physical.newtonIterations, strict.newtonIterations) << threshold;
        return d;
    };
    const Difference tight = run("1e-14"), loose = run("1e-12");
    EXPECT_LT(tight.position, 5e-7); // m, of a tip travel of ~0.1 m (measured 1.4e-7)
    EXPECT_LT(tight.angle, 1e-5);    // rad (measured 2.1e-6)
    // The threshold is the knob: a looser one moves the trajectory more
    // (measured 2.7e-6 m, 6.5e-5 rad at 1e-12 J, for 0.61 of the iterations).
    EXPECT_GT(loose.position, tight.position);
    EXPECT_LT(loose.position, 1e-5);
}

TEST(NewtonDecrementThreshold, AnUnreachableCorrectionThresholdLeavesTheRoundoffRule) {
    const Trajectory strict = simulate(""),
                     both = simulate(R"(newtonDecrementThreshold="1e-12" estimateCorrectionThreshold="1e-300")");
    ASSERT_EQ(strict.frames.size(), both.frames.size());
    for (std::size_t i = 0; i < strict.frames.size(); ++i) {
        EXPECT_EQ(strict.frames[i].center, both.frames[i].center) << i;
        EXPECT_EQ(strict.frames[i].orientation.coeffs(), both.frames[i].orientation.coeffs()) << i;
    }
    EXPECT_EQ(strict.newtonIterations, both.newtonIterations);
}

TEST(NewtonDecrementThreshold, RunsAreDeterministic) {
    const std::string stopping = R"(newtonDecrementThreshold="1e-12" estimateCorrectionThreshold="1e-6")";
    const Trajectory first = simulate(stopping), again = simulate(stopping);
    ASSERT_EQ(first.frames.size(), again.frames.size());
    for (std::size_t i = 0; i < first.frames.size(); ++i) {
        EXPECT_EQ(first.frames[i].center, again.frames[i].center) << i;
        EXPECT_EQ(first.frames[i].orientation.coeffs(), again.frames[i].orientation.coeffs()) << i;
    }
    EXPECT_EQ(first.newtonIterations, again.newtonIterations);
}

} // namespace
} // namespace flexgraph
