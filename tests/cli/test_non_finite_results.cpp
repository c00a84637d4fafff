// A non-finite number reaching a result (summary.json "results", the final
// energy) or a state after a step fails the run: exit 1, a message naming the
// component, and no summary.json. JSON has no inf or nan: they used to be
// written as null, with exit 0.

#include <filesystem>

#include <gtest/gtest.h>

#include "framework/io/RunSummary.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

/// A point held by a hand of stiffness `stiffness` (N/m) that moves it 1 cm.
std::string handScene(const std::string& stiffness) {
    return R"(<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <HandForceLogger name="forces" filename="hand_forces.csv"/>
  <Node name="body">
    <EulerImplicitSolver name="solver"/>
    <SparseLDLSolver name="linear"/>
    <MechanicalObject name="dofs" position="0 0 0"/>
    <UniformMass name="mass" vertexMass="0.01"/>
    <Trajectory name="path" times="0 1" positions="0 0 0  0.01 0 0"/>
    <HandController name="hand" label="hand" trajectory="@path" index="0" stiffness=")" +
           stiffness + R"("/>
  </Node>
</Node>
)";
}

test::CommandResult runScene(const std::string& xml, const std::string& out) {
    test::writeFile(out + "/scene.xml", xml);
    return test::runFlexgraph("run " + quoted(out + "/scene.xml") + " --steps 5 --output " + quoted(out + "/run"));
}

TEST(NonFiniteResults, AnOverflowingHandStiffnessFailsTheRunNamingTheComponent) {
    const std::string out = test::temporaryFolder("non-finite-hand");
    const test::CommandResult r = runScene(handScene("1e308"), out);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    // Where the overflow shows first depends on the solve; each place names what holds the value.
    const bool named = r.output.find(": error: /root/forces: the result /hand/peakForce is inf") != std::string::npos ||
                       r.output.find(": error: /root/body/dofs: step ") != std::string::npos;
    EXPECT_TRUE(named) << r.output;
    EXPECT_EQ(r.output.find("null"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out + "/run/summary.json"));
    fs::remove_all(out);
}

TEST(NonFiniteResults, TheSameSceneWithAFiniteStiffnessRuns) {
    const std::string out = test::temporaryFolder("finite-hand");
    const test::CommandResult r = runScene(handScene("1e4"), out);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(out + "/run/summary.json"));
    fs::remove_all(out);
}

TEST(NonFiniteResults, ANonFiniteStateStopsTheStepNamingTheState) {
    // A constant force of 1e308 N on 1e-300 kg: the velocity overflows in the first step.
    auto sim = test::makeSimulation(R"(<Node name="root" dt="0.01" gravity="0 0 0">
  <EulerImplicitSolver name="solver"/>
  <SparseLDLSolver name="linear"/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass name="mass" vertexMass="1e-300"/>
  <ConstantForceField name="push" indices="0" force="1e308 0 0"/>
</Node>)",
                                    "push.xml");
    try {
        sim->step();
        sim->step();
        FAIL() << "a non-finite state was accepted";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_TRUE(what.find("push.xml:4: error: /root/dofs: step 1 at t = 0.01 s left a non-finite") == 0 ||
                    what.find("push.xml:2: error: /root/solver: step 1") == 0)
            << what;
    }
}

} // namespace
} // namespace flexgraph
