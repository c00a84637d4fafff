// EulerImplicitSolver halves a step whose Newton solve fails, and each half
// again, up to maxSubSteps pieces. The halving was recursive; it is now a
// loop over a fixed array (no unbounded recursion, no allocation), which must
// give the same pieces in the same order at the same start times.
// tests/data/regression/euler_substeps.json holds what the recursive version
// gave on a scene that splits its steps to several depths, unevenly (a hand
// pulled along a trajectory, so the pieces' times matter): the sub-step
// count, the Newton iterations and the final positions and velocities, bit
// for bit (as C99 hex floats). They are g++'s numbers: another compiler (the
// ASan build is clang) rounds differently, and a different last bit may move
// a Newton solve across its tolerance and so change which pieces split; the
// comparison runs with g++ only.
//
// FLEXGRAPH_RECORD_EULER_SUBSTEPS=FILE writes the file instead of comparing.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "framework/mechanics/MechanicalState.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

/// A rope of five points hanging from a hand that a trajectory jerks up and
/// sideways; Newton may take 3 iterations, so the fast parts of the motion
/// need pieces of a half, a quarter or an eighth of the step.
const char* scene = R"(
<Node name="root" dt="0.05" gravity="0 0 -9.81">
  <EulerImplicitSolver rayleighMass="0.1" maxSubSteps="64"/>
  <NewtonRaphsonSolver maxNbIterationsNewton="3"/>
  <SparseLDLSolver/>
  <MechanicalObject name="rope" position="0 0 0  0.1 0 0  0.2 0 0  0.3 0 0  0.4 0 0"/>
  <UniformMass vertexMass="0.01"/>
  <SpringForceField spring="0 1 200 0.1 0.1  1 2 200 0.1 0.1  2 3 200 0.1 0.1  3 4 200 0.1 0.1"/>
  <Trajectory name="path" times="0 0.1 0.3 0.4 1" positions="0 0 0  0 0 0.2  0.3 0.1 -0.1  0 0 0.3  0 0 0"/>
  <HandController trajectory="@path" index="0" stiffness="1e4"/>
</Node>)";

constexpr int steps = 20;

std::string hex(double x) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%a", x);
    return buffer;
}

double fromHex(const std::string& s) {
    return std::strtod(s.c_str(), nullptr);
}

/// What the run gives: its counts, and every coordinate of the rope's positions and velocities.
nlohmann::json runScene() {
    auto sim = test::makeSimulation(scene, "euler_substeps.xml");
    for (int n = 0; n < steps; ++n)
        sim->step();
    const auto& rope = test::componentAt<MechanicalState>(*sim, "/root/rope");
    std::vector<double> q(static_cast<std::size_t>(rope.coordCount())), v(static_cast<std::size_t>(rope.dofCount()));
    rope.writePositions(q.data());
    rope.writeVelocities(v.data());
    nlohmann::json out;
    out["steps"] = steps;
    out["subSteps"] = sim->statistics().subSteps;
    out["newtonIterations"] = sim->statistics().newtonIterations;
    out["positions"] = nlohmann::json::array();
    out["velocities"] = nlohmann::json::array();
    for (double x : q)
        out["positions"].push_back(hex(x));
    for (double x : v)
        out["velocities"].push_back(hex(x));
    return out;
}

void expectSame(const nlohmann::json& got, const nlohmann::json& gold, const char* what) {
    ASSERT_EQ(got[what].size(), gold[what].size()) << what;
    for (std::size_t i = 0; i < gold[what].size(); ++i) {
        const double a = fromHex(got[what][i].get<std::string>()), b = fromHex(gold[what][i].get<std::string>());
        EXPECT_EQ(hex(a), hex(b)) << what << "[" << i << "]";
    }
}

TEST(EulerSubSteps, SplitStepsMatchTheRecursiveHalving) {
#if defined(__clang__) || !defined(__GNUC__)
    GTEST_SKIP() << "the regression file holds g++'s numbers";
#endif
    const nlohmann::json got = runScene();
    if (const char* record = std::getenv("FLEXGRAPH_RECORD_EULER_SUBSTEPS")) {
        test::writeFile(record, got.dump(2) + "\n");
        GTEST_SKIP() << "recorded " << record;
    }
    const auto gold = nlohmann::json::parse(
        test::readFile(std::string(FLEXGRAPH_SOURCE_DIR) + "/tests/data/regression/euler_substeps.json"));
    // The scene does split, to more than one depth: a quarter or less somewhere.
    ASSERT_GT(gold["subSteps"].get<int>(), steps + 2);
    EXPECT_EQ(got["subSteps"], gold["subSteps"]);
    EXPECT_EQ(got["newtonIterations"], gold["newtonIterations"]);
    expectSame(got, gold, "positions");
    expectSame(got, gold, "velocities");
}

} // namespace
} // namespace flexgraph
