// A non-finite number reaching a result (summary.json "results", the final
// energy) or a state after a step fails the run: exit 1, a message naming the
// component, and no summary.json. JSON has no inf or nan: they used to be
// written as null, with exit 0.

#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "framework/io/SceneLoader.h"
#include "framework/mechanics/Controller.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/simulation/Simulation.h"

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
    // The point follows its reference to round-off, so the state stays finite; K times that residual does not.
    EXPECT_NE(r.output.find("scene.xml:2: error: /root/forces: the result /hands/hand/peakForce is inf, not a finite "
                            "number: the run failed"),
              std::string::npos)
        << r.output;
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

/// Stands for a faulty component: after the solve, it sets one coordinate of
/// a state to infinity (solvers refuse such states before they solve, so a
/// scene alone cannot reach the check after the step).
class Poisoner final : public Controller {
public:
    explicit Poisoner(MechanicalState& state)
        : state_(state) {}
    void onEndStep(const StepInfo&) override {
        std::vector<double> q(static_cast<std::size_t>(state_.coordCount()));
        state_.writePositions(q.data());
        q.back() = std::numeric_limits<double>::infinity();
        state_.readPositions(q.data());
    }

private:
    MechanicalState& state_;
};

TEST(NonFiniteResults, ANonFiniteStateStopsTheStepNamingTheState) {
    Diagnostics notices;
    auto root = loadSceneFromText(R"(<Node name="root" dt="0.01" gravity="0 0 0">
  <DefaultAnimationLoop/>
  <EulerImplicitSolver name="solver"/>
  <SparseLDLSolver name="linear"/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass name="mass" vertexMass="1"/>
</Node>)",
                                  "poisoned.xml", notices);
    auto* state = dynamic_cast<MechanicalState*>(root->component("dofs"));
    ASSERT_NE(state, nullptr);
    auto poisoner = std::make_unique<Poisoner>(*state);
    poisoner->setName("poisoner");
    root->addComponent(std::move(poisoner));
    Simulation sim(std::move(root));
    sim.init();
    try {
        sim.step();
        FAIL() << "a non-finite state was accepted";
    } catch (const SceneError& e) {
        EXPECT_STREQ(e.what(), "poisoned.xml:5: error: /root/dofs: step 1 at t = 0.01 s left a non-finite position "
                               "(inf) at point 1: the run is stopped; look for an overflowing parameter (a "
                               "stiffness, a mass, a load) in the components acting on this state");
    }
}

} // namespace
} // namespace flexgraph
