// A run's outputs are one transaction (framework/io/OutputTransaction.h):
// a scene writes only inside --output, a failed run leaves the previous
// results as they were (its own partial outputs go to failed-run/, the
// failure to failed.json), a run killed with -9 leaves nothing that the next
// run does not clean, and `plan` validates every file before it plans and
// never removes one.

#include <csignal>
#include <filesystem>
#include <map>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

/// A hand drags the apex of a StVenantKirchhoff tetrahedron from z = 1 to
/// `finalZ` between t = 0.03 and 0.04 s; to z = -1 the equilibrium would need
/// an inverted element, so the step at t = 0.04 fails. Outputs: a force log and
/// one VTK file per step.
std::string tetraScene(const std::string& finalZ, const std::string& exporterFile = "tet",
                       const std::string& logFile = "hand_forces.csv") {
    return R"(<Node name="root" gravity="0 0 0" dt="0.01">
  <DefaultAnimationLoop/>
  <HandForceLogger name="forces" filename=")" +
           logFile + R"("/>
  <EulerImplicitSolver name="solver" maxSubSteps="1"/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  0 0 1" tetrahedra="0 1 2 3"/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <UniformMass vertexMass="0.01"/>
  <FixedProjectiveConstraint indices="0 1 2"/>
  <TetrahedronHyperelasticityFEMForceField name="fem" materialName="StVenantKirchhoff" ParameterSet="1000 1000"/>
  <Trajectory name="path" times="0 0.03 0.04" positions="0 0 1  0 0 1  0 0 )" +
           finalZ + R"("/>
  <HandController name="hand" label="hand" trajectory="@path" index="3" stiffness="1e6"/>
  <VTKExporter name="vtk" filename=")" +
           exporterFile + R"(" tetras="1" edges="0" exportEveryNumberOfSteps="1" exportAtBegin="1"/>
</Node>
)";
}

/// Every regular file below `folder` with its content, by relative path.
std::map<std::string, std::string> contents(const std::string& folder) {
    std::map<std::string, std::string> out;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder))
        if (e.is_regular_file())
            out[e.path().lexically_relative(folder).generic_string()] = test::readFile(e.path().string());
    return out;
}

test::CommandResult runScene(const std::string& scene, const std::string& output, int steps) {
    return test::runFlexgraph("run " + quoted(scene) + " --steps " + std::to_string(steps) + " --output " +
                              quoted(output) + " --quiet");
}

// Outputs named by the scene must be relative and stay inside --output: an
// absolute path or '..' is refused when the scene is read, with file:line,
// and nothing is written anywhere.
TEST(OutputTransaction, ScenePathsForWritingStayInsideTheOutputFolder) {
    const std::string dir = test::temporaryFolder("outputs-escape");
    const std::string outside = dir + "/outside.csv";
    struct Case {
        std::string exporter, log, fragment;
    };
    const std::vector<Case> cases{
        {"tet", outside, "is absolute"},
        {"tet", "../outside.csv", "holds '..'"},
        {"tet", "logs/../../outside.csv", "holds '..'"},
        {dir + "/outside", "hand_forces.csv", "is absolute"},
        {"frames/../../outside", "hand_forces.csv", "holds '..'"},
        {"frames/", "hand_forces.csv", "names a folder"},
    };
    for (const Case& c : cases) {
        test::writeFile(dir + "/scene.xml", tetraScene("1", c.exporter, c.log));
        const int line = c.log == "hand_forces.csv" ? 13 : 3;
        for (const std::string& command :
             {"check " + quoted(dir + "/scene.xml"),
              "run " + quoted(dir + "/scene.xml") + " --steps 2 --output " + quoted(dir + "/out")}) {
            const test::CommandResult r = test::runFlexgraph(command);
            EXPECT_EQ(r.exitCode, 1) << command << "\n" << r.output;
            EXPECT_NE(r.output.find("scene.xml:" + std::to_string(line) + ":"), std::string::npos) << r.output;
            EXPECT_NE(r.output.find(c.fragment), std::string::npos) << r.output;
        }
        EXPECT_FALSE(fs::exists(outside));
        EXPECT_FALSE(fs::exists(dir + "/outside0.vtu"));
        EXPECT_FALSE(fs::exists(dir + "/out/summary.json"));
    }
    fs::remove_all(dir);
}

// A failed run into a good run's folder changes none of its files; the
// failure, its step and time, are in failed.json, and the failed run's own
// partial outputs in failed-run/. The next good run removes both.
TEST(OutputTransaction, AFailedRunLeavesThePreviousResultsUntouched) {
    const std::string dir = test::temporaryFolder("outputs-failed");
    test::writeFile(dir + "/good.xml", tetraScene("1.1"));
    test::writeFile(dir + "/bad.xml", tetraScene("-1"));
    ASSERT_EQ(runScene(dir + "/good.xml", dir + "/out", 8).exitCode, 0);
    const auto before = contents(dir + "/out");
    ASSERT_TRUE(before.count("summary.json") && before.count("hand_forces.csv") && before.count("tet.pvd") &&
                before.count("tet8.vtu"));

    const test::CommandResult failed = runScene(dir + "/bad.xml", dir + "/out", 8);
    ASSERT_EQ(failed.exitCode, 1) << failed.output;
    auto after = contents(dir + "/out");
    const nlohmann::json failure = nlohmann::json::parse(after.at("failed.json"));
    EXPECT_EQ(failure["step"].get<int>(), 3) << failure;
    EXPECT_DOUBLE_EQ(failure["time"].get<double>(), 0.03) << failure;
    EXPECT_NE(failure["message"].get<std::string>().find("inverted"), std::string::npos) << failure;
    EXPECT_EQ(failure["outputs"], "failed-run/");
    EXPECT_TRUE(after.count("failed-run/tet3.vtu")) << "the frames before the failure are kept for inspection";
    EXPECT_FALSE(after.count("failed-run/summary.json"));
    for (auto it = after.begin(); it != after.end();)
        it = it->first == "failed.json" || it->first.starts_with("failed-run/") ? after.erase(it) : std::next(it);
    EXPECT_EQ(after, before) << "the previous run's results are unchanged";

    // A shorter good run replaces the whole set: no frame of the longer run stays.
    ASSERT_EQ(runScene(dir + "/good.xml", dir + "/out", 4).exitCode, 0);
    after = contents(dir + "/out");
    EXPECT_FALSE(after.count("failed.json"));
    EXPECT_FALSE(fs::exists(dir + "/out/failed-run"));
    EXPECT_TRUE(after.count("tet4.vtu"));
    EXPECT_FALSE(after.count("tet5.vtu")) << "a frame of the earlier, longer run";
    EXPECT_NE(after.at("tet.pvd").find("tet4.vtu"), std::string::npos);
    EXPECT_EQ(after.at("tet.pvd").find("tet5.vtu"), std::string::npos);
    fs::remove_all(dir);
}

// A run killed with -9 leaves its staging folder; the next run in that folder
// removes it (it is no longer locked), and a stale temporary of a dead process too.
TEST(OutputTransaction, AKilledRunLeavesNothingBehindTheNextRun) {
    const std::string dir = test::temporaryFolder("outputs-killed");
    test::writeFile(dir + "/good.xml", tetraScene("1.1"));
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::execl(FLEXGRAPH_BINARY, FLEXGRAPH_BINARY, "run", (dir + "/good.xml").c_str(), "--steps", "100000000",
                "--output", (dir + "/out").c_str(), "--quiet", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    // Wait until the run has written into its staging folder, then kill it.
    bool staged = false;
    std::error_code ec;
    for (int i = 0; i < 600 && !staged; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        for (const fs::directory_entry& e : fs::directory_iterator(dir + "/out", ec))
            staged = staged || (e.path().filename().string().starts_with(".flexgraph-staging-") &&
                                fs::exists(e.path() / "tet2.vtu"));
    }
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(staged);
    test::writeFile(dir + "/out/summary.json.tmp999999999", "a temporary of a process that is gone");

    ASSERT_EQ(runScene(dir + "/good.xml", dir + "/out", 2).exitCode, 0);
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir + "/out"))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{".flexgraph-outputs.json", "hand_forces.csv", "summary.json", "tet.pvd",
                                               "tet0.vtu", "tet1.vtu", "tet2.vtu"}));
    fs::remove_all(dir);
}

// `plan` checks its files before it loads the scene, and removes none: an
// output that is the scene, a trajectory of unknown type, or an output that
// is a folder fail at once and leave every file as it was.
TEST(OutputTransaction, PlanValidatesItsFilesFirstAndRemovesNone) {
    const std::string dir = test::temporaryFolder("outputs-plan");
    const std::string scene = dir + "/s.xml";
    test::writeFile(scene, tetraScene("1.1"));
    test::writeFile(dir + "/old.json", "{\"a previous plan\": 1}\n");
    struct Case {
        std::string arguments, fragment;
    };
    const std::vector<Case> cases{
        {"--output " + quoted(scene), "must not be the scene file"},
        {"--output " + quoted(dir + "/p.json") + " --report " + quoted(scene), "must not be the scene file"},
        {"--output " + quoted(dir + "/old.txt"), "unknown trajectory file type '.txt'"},
        {"--output " + quoted(dir + "/old.json") + " --report " + quoted(dir + "/old.json"), "name the same file"},
    };
    for (const Case& c : cases) {
        const auto before = contents(dir);
        const test::CommandResult r = test::runFlexgraph("plan " + quoted(scene) + " " + c.arguments);
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_NE(r.output.find(c.fragment), std::string::npos) << r.output;
        EXPECT_EQ(contents(dir), before) << c.arguments;
    }
    fs::remove_all(dir);
}

} // namespace
} // namespace flexgraph
