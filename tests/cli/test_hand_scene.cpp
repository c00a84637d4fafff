// The teaching scene scenes/examples/hand_follows_trajectory.xml run by the
// flexgraph program: it runs, its force log (the paper's Fig. 5 data) is
// well-formed and the same byte for byte on a second run, the hands end on
// their references, and once the rope is at rest the two hands' feedback
// forces carry exactly its weight.

#include <cmath>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "framework/core/Text.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

const std::string scene = std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/examples/hand_follows_trajectory.xml";

std::string runScene(int steps) {
    const std::string out = test::temporaryFolder("hand-scene");
    const test::CommandResult r =
        test::runFlexgraph("run '" + scene + "' --steps " + std::to_string(steps) + " --output '" + out + "' --quiet");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return out;
}

std::vector<std::vector<double>> rows(const std::string& csv, std::string& header) {
    std::istringstream in(csv);
    std::getline(in, header);
    std::vector<std::vector<double>> out;
    for (std::string line; std::getline(in, line);) {
        out.emplace_back();
        for (std::string_view cell : text::tokens(line))
            out.back().push_back(text::parseDouble(cell).value());
    }
    return out;
}

TEST(HandScene, LogsTheFeedbackOfBothHandsDeterministically) {
    const std::string first = runScene(700), second = runScene(700);
    const std::string log = test::readFile(first + "/hand_forces.csv");
    EXPECT_EQ(log, test::readFile(second + "/hand_forces.csv"));

    std::string header;
    const auto r = rows(log, header);
    EXPECT_EQ(header, "time,left.fx,left.fy,left.fz,right.fx,right.fy,right.fz");
    ASSERT_EQ(r.size(), 701u);
    for (std::size_t n = 0; n < r.size(); ++n) {
        ASSERT_EQ(r[n].size(), 7u) << "row " << n;
        EXPECT_EQ(r[n][0], static_cast<double>(n) * 0.01);
    }
    // At rest (t = 7 s; the hands hold from t = 3 s on), the hands carry the rope's weight, 8 x 5 g.
    const std::vector<double>& last = r.back();
    EXPECT_NEAR(last[3] + last[6], -8 * 0.005 * 9.81, 1e-5);
    EXPECT_NEAR(last[1] + last[4], 0.0, 1e-5);
    EXPECT_LT(last[3], 0.0);

    // The grasp points end within picometres of the last keyframes.
    const nlohmann::json summary = nlohmann::json::parse(test::readFile(first + "/summary.json"));
    const auto& rope = summary["states"]["/root/rope/dofs"];
    EXPECT_NEAR(rope[0][0].get<double>(), 0.0, 1e-10);
    EXPECT_NEAR(rope[0][2].get<double>(), 0.2, 1e-10);
    EXPECT_NEAR(rope[7][0].get<double>(), 0.3, 1e-10);
    EXPECT_NEAR(rope[7][2].get<double>(), 0.1, 1e-10);

    // The summary records each hand's final force (as logged) and its peak.
    const auto& hands = summary["results"]["/root/forces"]["hands"];
    ASSERT_TRUE(hands.contains("left") && hands.contains("right")) << summary.dump(2);
    EXPECT_EQ(hands["left"]["finalForce"][2].get<double>(), last[3]);
    EXPECT_EQ(hands["right"]["finalForce"][0].get<double>(), last[4]);
    double peak = 0, peakTime = 0;
    for (const auto& row : r)
        if (const double f = std::hypot(row[1], row[2], row[3]); f > peak)
            peak = f, peakTime = row[0];
    EXPECT_NEAR(hands["left"]["peakForce"].get<double>(), peak, 1e-14 * peak);
    EXPECT_EQ(hands["left"]["peakTime"].get<double>(), peakTime);
    fs::remove_all(first);
    fs::remove_all(second);
}

TEST(HandScene, AFailedRunWritesNoForceLog) {
    // One Newton iteration cannot pull the heavy chain to equilibrium: the run fails at step 1.
    const std::string dir = test::temporaryFolder("hand-fail");
    test::writeFile(dir + "/scene.xml", R"(<Node name="root" gravity="0 0 -9.81">
  <HandForceLogger name="forces"/>
  <StaticSolver newtonSolver="@newton" loadStepping="off"/>
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="1" absoluteResidualStoppingThreshold="1e-14"
      relativeInitialStoppingThreshold="1e-14"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 -0.2  2 0 -0.3  3 0 -0.2"/>
  <UniformMass vertexMass="1"/>
  <ConstantForceField indices="3" force="0 0 -500"/>
  <SpringForceField stiffness="100" indices1="0 1 2" indices2="1 2 3"/>
  <Trajectory name="path" times="0 1" positions="0 0 0  0 0 0.1"/>
  <HandController name="hand" label="hand" trajectory="@path" index="0" stiffness="1e5"/>
</Node>)");
    const std::string out = dir + "/out";
    fs::create_directories(out);
    test::writeFile(out + "/forces.csv", "stale log of an earlier run\n");
    const test::CommandResult r = test::runFlexgraph("run '" + dir + "/scene.xml' --steps 3 --output '" + out + "'");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("not converged in 1 iterations"), std::string::npos) << r.output;
    // The earlier run's log is a previous result: a failed run leaves it as it was.
    EXPECT_EQ(test::readFile(out + "/forces.csv"), "stale log of an earlier run\n");
    EXPECT_FALSE(fs::exists(out + "/summary.json"));
    EXPECT_TRUE(fs::exists(out + "/failed.json"));
    fs::remove_all(dir);
}

} // namespace
} // namespace flexgraph
