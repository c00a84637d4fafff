// `flexgraph run SCENE --trajectory plan.json`: the hands follow a planned
// trajectory file. Replaying the success scene's own keyframes from a file
// gives the same run bit for bit; a plan whose start is not the scene's, or
// that names a hand the scene lacks, is refused with a message naming the
// file, and no summary is written.

#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "components/trajectory/Trajectory.h"
#include "components/trajectory/TrajectoryFile.h"
#include "framework/io/SceneLoader.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

const std::string successScene = std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/paper/oring_beam_success.xml";

/// The success scene's keyframes, as its Trajectory components hold them.
std::vector<Keyframes> sceneKeyframes() {
    Diagnostics notices;
    Simulation sim(loadScene(successScene, notices));
    sim.init();
    return {test::componentAt<Trajectory>(sim, "/plan/left").keyframes(),
            test::componentAt<Trajectory>(sim, "/plan/right").keyframes()};
}

nlohmann::json run(const std::string& arguments, const std::string& out, int expectedExit = 0) {
    const test::CommandResult r =
        test::runFlexgraph("run '" + successScene + "' --steps 450 --quiet --output '" + out + "' " + arguments);
    EXPECT_EQ(r.exitCode, expectedExit) << r.output;
    if (expectedExit != 0) {
        EXPECT_FALSE(std::filesystem::exists(out + "/summary.json"));
        return {{"output", r.output}};
    }
    return nlohmann::json::parse(test::readFile(out + "/summary.json"));
}

TEST(ReplayTrajectory, TheScenesOwnKeyframesFromAFileGiveTheSameRun) {
    const std::string folder = test::temporaryFolder("replay");
    writeTrajectoryFile(folder + "/plan.json", sceneKeyframes());
    const nlohmann::json plain = run("", folder + "/plain");
    const nlohmann::json replay = run("--trajectory '" + folder + "/plan.json'", folder + "/replay");
    EXPECT_TRUE(replay["success"].get<bool>());
    EXPECT_EQ(replay["results"], plain["results"]); // bit for bit
}

TEST(ReplayTrajectory, APlanForAnotherStartOrHandIsRefused) {
    const std::string folder = test::temporaryFolder("replay-bad");
    std::vector<Keyframes> plan = sceneKeyframes();
    plan[0].poses[0].center.x() += 0.01;
    writeTrajectoryFile(folder + "/moved.json", plan);
    const std::string moved = run("--trajectory '" + folder + "/moved.json'", folder + "/a", 1)["output"];
    EXPECT_NE(moved.find("moved.json: hand 'left' starts 0.01"), std::string::npos) << moved;

    plan = sceneKeyframes();
    plan[1].hand = "third";
    writeTrajectoryFile(folder + "/third.json", plan);
    const std::string third = run("--trajectory '" + folder + "/third.json'", folder + "/b", 1)["output"];
    EXPECT_NE(third.find("third.json: no hand 'third' in the scene (its hands: left, right)"), std::string::npos)
        << third;
}

} // namespace
} // namespace flexgraph
