// The paper's Section IV loop by the flexgraph program (issue 5): plan the
// tetrahedral O-ring insertion (scenes/paper/oring_tetra_plan.xml), replay the
// plan in dynamics (oring_tetra_replay.xml: backward Euler, inertia, gravity,
// friction on the cylinder, the grasps opened at t = 1.2 s), and check that
// the released ring stays seated around the cylinder. The same replay scene
// with its own keyframes (the straight path the plan starts from) leaves the
// ring's +-y parts on the top face: that run fails. One test, so that the plan
// is made once. CPU time: the plan ~7 s, each replay ~17 s (label "slow");
// the straight path runs beside the plan and its replay.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/TestScene.h"

namespace {

const std::string paper = std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/paper/";

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

struct Replay {
    flexgraph::test::CommandResult command;
    nlohmann::json summary;
};

/// `flexgraph run` of the replay scene for 2 s (200 steps of 10 ms). No
/// assertion here: the straight path runs on a second thread.
Replay replay(const std::string& folder, const std::string& arguments) {
    Replay r{flexgraph::test::runFlexgraph("run " + quoted(paper + "oring_tetra_replay.xml") +
                                           " --steps 200 --quiet --output " + quoted(folder) + " " + arguments),
             {}};
    if (r.command.exitCode == 0)
        r.summary = nlohmann::json::parse(flexgraph::test::readFile(folder + "/summary.json"));
    return r;
}

void expectSeatedOnItsOwn(const nlohmann::json& s) {
    SCOPED_TRACE("the planned path, replayed");
    ASSERT_TRUE(s.contains("success"));
    EXPECT_TRUE(s["success"].get<bool>());
    const auto& seated = s["results"]["/root/ring/seated"];
    EXPECT_GT(seated["belowTopMargin"].get<double>(), 0.005); // measured 8.7 mm
    EXPECT_NEAR(seated["windingNumber"].get<double>(), 1.0, 1e-9);
    // On the cylinder's side, neither through it nor slid off it (which the
    // criterion alone would not see): the inner surface touches the side,
    // and the lowest node is 14 mm below the top face of a 60 mm cylinder.
    EXPECT_LT(std::abs(seated["radialClearance"].get<double>()), 1e-5);
    EXPECT_LT(seated["lowestNode"].get<double>(), 0.03);
    // Released: the ring holds by its own hoop tension and friction.
    EXPECT_FALSE(s["results"]["/root/ring/graspA"]["active"].get<bool>());
    EXPECT_FALSE(s["results"]["/root/ring/graspB"]["active"].get<bool>());
    EXPECT_GT(s["results"]["/root/ring/contact"]["activeContacts"].get<int>(), 0);
    EXPECT_LT(s["results"]["/root/ring/contact"]["maxPenetration"].get<double>(), 1e-5);
    EXPECT_EQ(s["steps"].get<int>(), 200);
    std::printf("replay: success, margin below the top face %.4g m, winding %.6f, %d Newton iterations, %.1f s\n",
                seated["belowTopMargin"].get<double>(), seated["windingNumber"].get<double>(),
                s["newtonIterations"]["total"].get<int>(), s["wallTime"].get<double>());
}

void expectStuckOnTheTopFace(const nlohmann::json& s) {
    SCOPED_TRACE("the straight path");
    ASSERT_TRUE(s.contains("success"));
    EXPECT_FALSE(s["success"].get<bool>());
    const auto& seated = s["results"]["/root/ring/seated"];
    // Part of the ring lies on the top face (a section resting there has its
    // highest node 3.1 mm above it: margin -4.65 mm); measured -4.2 mm.
    EXPECT_LT(seated["belowTopMargin"].get<double>(), -0.002);
    EXPECT_LT(seated["lowestNode"].get<double>(), 0.002); // and no part is around the side
    std::printf("straight path: no success, margin below the top face %.4g m\n",
                seated["belowTopMargin"].get<double>());
}

TEST(TrajectoryOptimizerReplay, ThePlanSeatsTheRingInDynamicsAndTheStraightPathDoesNot) {
    const std::string folder = flexgraph::test::temporaryFolder("trajopt_replay");
    // The straight path needs no plan: it runs alongside the plan and its replay.
    std::future<Replay> straight =
        std::async(std::launch::async, [&folder] { return replay(folder + "/straight", ""); });

    const std::string plan = folder + "/plan.json";
    const flexgraph::test::CommandResult planned =
        flexgraph::test::runFlexgraph("plan " + quoted(paper + "oring_tetra_plan.xml") + " --output " + quoted(plan));
    ASSERT_EQ(planned.exitCode, 0) << planned.output;
    ASSERT_TRUE(std::filesystem::exists(plan));
    const nlohmann::json report = nlohmann::json::parse(flexgraph::test::readFile(folder + "/plan.report.json"));
    EXPECT_TRUE(report["converged"].get<bool>());

    const Replay replayed = replay(folder + "/replay", "--trajectory " + quoted(plan));
    ASSERT_EQ(replayed.command.exitCode, 0) << replayed.command.output;
    expectSeatedOnItsOwn(replayed.summary);
    const Replay plain = straight.get();
    ASSERT_EQ(plain.command.exitCode, 0) << plain.command.output;
    expectStuckOnTheTopFace(plain.summary);
}

} // namespace
