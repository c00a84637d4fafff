// DefaultAnimationLoop parallelODESolving: the independent systems (one per
// ODE solver) are solved in threads, with the same numbers as in sequence.
// Under the tsan preset this is also the check that two systems' solves share
// no unsynchronised state (solvers, force fields, masses, linked fields).

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/TestScene.h"

namespace flexgraph {
namespace {

/// Two spring chains, each its own system; the second chain's stiffness follows the first's through a link.
std::string twoChains(bool parallel) {
    std::string chains;
    for (const char* name : {"a", "b"}) {
        const std::string stiffness =
            std::string(name) == "a" ? "stiffness=\"300\"" : "stiffness=\"@/root/a/springs.stiffness\"";
        chains += std::string("  <Node name=\"") + name + R"(">
    <EulerImplicitSolver rayleighMass="0.1"/>
    <SparseLDLSolver/>
    <MechanicalObject name="dofs" position="0 0 0  0.1 0 0  0.2 0 0  0.3 0 0  0.4 0 0"/>
    <UniformMass vertexMass="0.05"/>
    <FixedProjectiveConstraint indices="0"/>
    <SpringForceField name="springs" )" +
                  stiffness + R"( indices1="0 1 2 3" indices2="1 2 3 4" lengths="0.1 0.1 0.1 0.1"/>
  </Node>
)";
    }
    return std::string(R"(<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <DefaultAnimationLoop parallelODESolving=")") +
           (parallel ? "true" : "false") + "\"/>\n" + chains + "</Node>";
}

/// Both chains' positions after `steps` steps.
std::vector<std::string> positionsAfter(bool parallel, int steps) {
    auto sim = test::makeSimulation(twoChains(parallel));
    EXPECT_EQ(sim->compiled().systems.size(), 2u);
    for (int k = 0; k < steps; ++k)
        sim->step();
    return {test::findByPath(sim->root(), "/root/a/dofs")->findField("position")->text(),
            test::findByPath(sim->root(), "/root/b/dofs")->findField("position")->text()};
}

TEST(ParallelOdeSolving, TwoSystemsInThreadsGiveTheNumbersOfTheSequence) {
    const std::vector<std::string> sequence = positionsAfter(false, 40);
    const std::vector<std::string> parallel = positionsAfter(true, 40);
    EXPECT_EQ(parallel, sequence);
    // The chains moved (the test compares motion, not two resting states) and, with the same stiffness, alike.
    EXPECT_NE(sequence[0], positionsAfter(false, 0)[0]);
    EXPECT_EQ(sequence[0], sequence[1]);
}

} // namespace
} // namespace flexgraph
