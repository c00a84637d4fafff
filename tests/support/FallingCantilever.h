#pragma once
// The falling rubber cantilever that the Newton-option tests share: 20 beam
// elements (0.2 m, E = 4 MPa, radius 2 mm), clamped at one end, fall under
// gravity and swing through large rotations for 100 steps of 5 ms
// (backward Euler, mass damping 0.5/s), with the NewtonRaphsonSolver
// attributes under test.

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/solvers/LinearSolver.h"

#include "support/BeamScenes.h"
#include "support/TestScene.h"

namespace flexgraph::test {

/// The scene, with `newtonAttributes` on its NewtonRaphsonSolver.
inline std::string fallingCantilever(const std::string& newtonAttributes) {
    constexpr int elements = 20;
    constexpr double length = 0.2; // m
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
  <NewtonRaphsonSolver )" +
           newtonAttributes + R"(/>
  <SparseLDLSolver name="linear"/>
  <MechanicalObject template="Rigid3d" name="frames" position=")" +
           framesText(frames) + R"("/>
  <MeshTopology lines=")" +
           lines + R"("/>
  <BeamFEMForceField youngModulus="4e6" poissonRatio="0.45" radius="2e-3"/>
  <BeamMass massDensity="1150"/>
  <FixedProjectiveConstraint indices="0"/>
</Node>)";
}

/// The frames after the 100 steps, and what the solves cost.
struct CantileverRun {
    std::vector<Rigid3> frames;
    long newtonIterations = 0;
    int factorizations = 0;
};

inline CantileverRun simulateFallingCantilever(const std::string& newtonAttributes) {
    auto sim = makeSimulation(fallingCantilever(newtonAttributes));
    for (int k = 0; k < 100; ++k)
        sim->step();
    CantileverRun r;
    r.frames = componentAt<MechanicalObjectRigid3>(*sim, "/frames").d_position.value();
    r.newtonIterations = sim->statistics().newtonIterations;
    r.factorizations = componentAt<LinearSolver>(*sim, "/linear").factorizationCount();
    return r;
}

struct FrameDifference {
    double position = 0; // m
    double angle = 0;    // rad
};

/// The largest distance and rotation angle between matching frames.
inline FrameDifference largestDifference(const CantileverRun& a, const CantileverRun& b) {
    FrameDifference d;
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
        d.position = std::max(d.position, (a.frames[i].center - b.frames[i].center).norm());
        d.angle = std::max(d.angle, a.frames[i].orientation.angularDistance(b.frames[i].orientation));
    }
    return d;
}

/// Bit for bit: the same frames and the same solver effort.
inline void expectIdentical(const CantileverRun& a, const CantileverRun& b) {
    ASSERT_EQ(a.frames.size(), b.frames.size());
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
        EXPECT_EQ(a.frames[i].center, b.frames[i].center) << i;
        EXPECT_EQ(a.frames[i].orientation.coeffs(), b.frames[i].orientation.coeffs()) << i;
    }
    EXPECT_EQ(a.newtonIterations, b.newtonIterations);
    EXPECT_EQ(a.factorizations, b.factorizations);
}

} // namespace flexgraph::test
