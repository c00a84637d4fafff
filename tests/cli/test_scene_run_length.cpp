// A scene states its own length: `flexgraph run` without --steps runs the
// root node's endTime / dt steps (framework/simulation/RunLength.h). Without
// either, it runs one step and says how to set the length. The paper scenes
// state the lengths tools/run-example.sh runs them with.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

std::string fallingPoint(const std::string& rootAttributes) {
    return "<Node name=\"root\" dt=\"0.01\" " + rootAttributes + R"(>
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass vertexMass="1"/>
</Node>
)";
}

struct RunResult {
    test::CommandResult result;
    nlohmann::json summary;
};

RunResult run(const std::string& xml, const std::string& arguments = "") {
    const std::string dir = test::temporaryFolder("run-length");
    test::writeFile(dir + "/scene.xml", xml);
    RunResult r{test::runFlexgraph("run '" + dir + "/scene.xml' --output '" + dir + "/out' " + arguments), {}};
    if (fs::exists(dir + "/out/summary.json"))
        r.summary = nlohmann::json::parse(test::readFile(dir + "/out/summary.json"));
    fs::remove_all(dir);
    return r;
}

TEST(SceneRunLength, EndTimeSetsTheStepsWhenNoneAreGiven) {
    const RunResult r = run(fallingPoint("endTime=\"0.05\""));
    EXPECT_EQ(r.result.exitCode, 0) << r.result.output;
    EXPECT_EQ(r.summary.value("steps", -1), 5);
    EXPECT_EQ(r.summary.value("simulatedTime", -1.0), 0.05);
    EXPECT_EQ(r.result.output.find("running 1 step"), std::string::npos) << r.result.output;
}

TEST(SceneRunLength, StepsOnTheCommandLineWin) {
    const RunResult r = run(fallingPoint("endTime=\"0.05\""), "--steps 2");
    EXPECT_EQ(r.result.exitCode, 0) << r.result.output;
    EXPECT_EQ(r.summary.value("steps", -1), 2);
}

TEST(SceneRunLength, WithoutEitherOneStepIsRunAndTheMessageSaysHowToSetIt) {
    const RunResult r = run(fallingPoint(""), "--quiet");
    EXPECT_EQ(r.result.exitCode, 0) << r.result.output;
    EXPECT_EQ(r.summary.value("steps", -1), 1);
    EXPECT_NE(r.result.output.find("warning: /root: running 1 step (to t = 0.01 s): the root node sets no endTime and "
                                   "no --steps was given; set endTime=\"T\" (s) on the root <Node> or pass --steps N"),
              std::string::npos)
        << r.result.output;
}

TEST(SceneRunLength, AnEndTimeThatIsNoWholeNumberOfStepsIsRefusedBeforeTheRun) {
    const RunResult r = run(fallingPoint("endTime=\"0.015\""));
    EXPECT_EQ(r.result.exitCode, 1) << r.result.output;
    EXPECT_NE(r.result.output.find("scene.xml:1: error: /root: endTime 0.015 s with dt 0.01 s is 1.5 steps"),
              std::string::npos)
        << r.result.output;
    EXPECT_TRUE(r.summary.is_null());
}

/// The "run scenes/paper/X.xml --steps N" lines of tools/run-example.sh, with
/// $case expanded over its "for case in A B; do" loop.
std::vector<std::pair<std::string, int>> exampleRuns() {
    std::ifstream in(std::string(FLEXGRAPH_SOURCE_DIR) + "/tools/run-example.sh");
    const std::regex loopLine(R"(^for case in ([a-z ]+); do)");
    const std::regex runLine(R"(run (scenes/paper/[a-z_$]+\.xml) --steps ([0-9]+))");
    std::vector<std::string> cases;
    std::vector<std::pair<std::string, int>> runs;
    for (std::string line; std::getline(in, line);) {
        if (std::smatch m; std::regex_search(line, m, loopLine)) {
            std::istringstream words(m[1].str());
            cases.assign(std::istream_iterator<std::string>(words), {});
        }
        if (std::smatch m; std::regex_search(line, m, runLine)) {
            const std::string scene = m[1];
            if (const auto at = scene.find("$case"); at != std::string::npos)
                for (const std::string& c : cases)
                    runs.emplace_back(std::string(scene).replace(at, 5, c), std::stoi(m[2]));
            else
                runs.emplace_back(scene, std::stoi(m[2]));
        }
    }
    return runs;
}

TEST(SceneRunLength, PaperScenesStateTheLengthsTheExampleRunsThemWith) {
    const auto runs = exampleRuns();
    ASSERT_GE(runs.size(), 4u) << "tools/run-example.sh no longer runs the paper scenes with --steps";
    for (const auto& [scene, steps] : runs) {
        const test::CommandResult r =
            test::runFlexgraph("check '" + std::string(FLEXGRAPH_SOURCE_DIR) + "/" + scene + "' --quiet");
        EXPECT_EQ(r.exitCode, 0) << r.output;
        EXPECT_NE(r.output.find(", runs to endTime in " + std::to_string(steps) + " steps"), std::string::npos)
            << scene << " is run with --steps " << steps << " but states:\n"
            << r.output;
    }
    const test::CommandResult fem =
        test::runFlexgraph("check '" + std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/paper/oring_fem_pull.xml' --quiet");
    EXPECT_NE(fem.output.find(", runs to endTime in 1 step\n"), std::string::npos) << fem.output;
}

} // namespace
} // namespace flexgraph
