// ChompPlanner on a rope carried by two hands (5 points, springs, gravity;
// no contact, so every waypoint's equilibrium is unique and smooth):
//  - with the energy weight 0 the cost is the smoothness alone, whose
//    minimiser is known in closed form (evenly spaced points on the segment
//    from start to end); one covariant step reaches it;
//  - the gradient of U (smoothness plus, by the envelope theorem, the hands'
//    feedback forces at equilibrium) matches central differences of U;
//  - planning lowers U, the report records it, and `flexgraph plan` writes a
//    trajectory file the Trajectory component reads back.

#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "components/planner/ChompPlanner.h"
#include "components/trajectory/TrajectoryFile.h"

#include "support/TestScene.h"

namespace fg = flexgraph;
using fg::test::componentAt;

namespace {

std::string ropeScene(double energyWeight, const std::string& leftPath) {
    return R"(<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <ChompPlanner name="planner" hands="@/rope/leftHand @/rope/rightHand" linearSolver="@/rope/linear"
      nbWaypoints="8" endTime="2" smoothnessWeight="0.05" energyWeight=")" +
           std::to_string(energyWeight) + R"(" residualTolerance="1e-11" iterations="200" tolerance="1e-2"/>
  <Node name="rope">
    <StaticSolver name="solver"/>
    <SparseLDLSolver name="linear"/>
    <MechanicalObject name="dofs" position="0 0 0  0.05 0 0  0.1 0 0  0.15 0 0  0.2 0 0"/>
    <UniformMass name="mass" vertexMass="0.01"/>
    <SpringForceField name="springs" stiffness="50" indices1="0 1 2 3" indices2="1 2 3 4" lengths="0.05"/>
    <Trajectory name="leftPath" times="0 1 2" positions=")" +
           leftPath + R"("/>
    <Trajectory name="rightPath" times="0 2" positions="0.2 0 0  0.22 0 0.05"/>
    <HandController name="leftHand" label="left" trajectory="@leftPath" index="0" stiffness="1e5"/>
    <HandController name="rightHand" label="right" trajectory="@rightPath" index="4" stiffness="1e5"/>
  </Node>
</Node>)";
}

const char* detour = "0 0 0  -0.05 0.03 0.08  0.02 0 0.05";

TEST(ChompPlanner, SmoothnessAloneGivesEvenlySpacedPointsOnTheSegment) {
    auto sim = fg::test::makeSimulation(ropeScene(0.0, detour));
    auto& planner = componentAt<fg::ChompPlanner>(*sim, "/planner");
    const fg::PlanResult r = planner.plan(const_cast<fg::CompiledScene&>(sim->compiled()));
    ASSERT_TRUE(r.converged) << r.failure;
    EXPECT_LE(r.report["iterations"].get<int>(), 2);
    ASSERT_EQ(r.trajectory.size(), 2u);
    const fg::Vec3 start[2] = {fg::Vec3(0, 0, 0), fg::Vec3(0.2, 0, 0)};
    const fg::Vec3 end[2] = {fg::Vec3(0.02, 0, 0.05), fg::Vec3(0.22, 0, 0.05)};
    for (int h = 0; h < 2; ++h) {
        const fg::Keyframes& k = r.trajectory[h];
        ASSERT_EQ(k.times.size(), 10u); // t_0, 8 waypoints, t_end
        for (std::size_t j = 0; j < k.times.size(); ++j) {
            const double s = static_cast<double>(j) / 9.0;
            EXPECT_NEAR(k.times[j], 2.0 * s, 1e-15);
            EXPECT_LT((k.poses[j].center - (start[h] + s * (end[h] - start[h]))).norm(), 1e-12) << h << " " << j;
        }
    }
}

TEST(ChompPlanner, MaxStepBoundsEveryWaypointMoveAndReachesTheSameOptimum) {
    std::string xml = ropeScene(0.0, detour);
    xml.replace(xml.find("iterations=\"200\""), 16, "iterations=\"200\" maxStep=\"0.01\"");
    xml.replace(xml.find("tolerance=\"1e-2\""), 16, "tolerance=\"1e-12\""); // past the bounded steps
    auto sim = fg::test::makeSimulation(xml);
    auto& planner = componentAt<fg::ChompPlanner>(*sim, "/planner");
    const fg::PlanResult r = planner.plan(const_cast<fg::CompiledScene&>(sim->compiled()));
    ASSERT_TRUE(r.converged) << r.failure;
    EXPECT_GT(r.report["iterations"].get<int>(), 2); // the detour is up to ~8 cm off the segment
    for (const auto& record : r.report["history"])
        EXPECT_LE(record["largestWaypointMove"].get<double>(), 0.01 * (1 + 1e-12));
    const fg::Vec3 start(0, 0, 0), end(0.02, 0, 0.05);
    const fg::Keyframes& k = r.trajectory[0];
    for (std::size_t j = 0; j < k.times.size(); ++j) {
        const double s = static_cast<double>(j) / 9.0;
        EXPECT_LT((k.poses[j].center - (start + s * (end - start))).norm(), 1e-9) << j;
    }
}

TEST(ChompPlanner, GradientMatchesCentralDifferencesOfTheCost) {
    auto sim = fg::test::makeSimulation(ropeScene(1.0, detour));
    auto& planner = componentAt<fg::ChompPlanner>(*sim, "/planner");
    planner.setUp(const_cast<fg::CompiledScene&>(sim->compiled()));
    const fg::chomp::Waypoints x = planner.initialWaypoints();
    const fg::chomp::Evaluation e = planner.evaluate(x);
    ASSERT_TRUE(e.ok()) << e.failure;
    EXPECT_GT(e.energy, 0.0);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (int trial = 0; trial < 3; ++trial) {
        fg::chomp::Waypoints d(x.rows(), x.cols());
        for (Eigen::Index i = 0; i < d.size(); ++i)
            d.data()[i] = unit(random);
        const double eps = 1e-5; // m
        const double plus = planner.evaluate(x + eps * d).cost;
        const double minus = planner.evaluate(x - eps * d).cost;
        const double numeric = (plus - minus) / (2 * eps);
        const double analytic = (e.gradient.array() * d.array()).sum();
        EXPECT_NEAR(numeric, analytic, 1e-5 * std::abs(analytic)) << "trial " << trial;
    }
    planner.tearDown();
}

TEST(ChompPlanner, PlanLowersTheCostAndWritesATrajectoryFile) {
    const std::string folder = fg::test::temporaryFolder("chomp");
    fg::test::writeFile(folder + "/rope.xml", ropeScene(1.0, detour));
    const fg::test::CommandResult run =
        fg::test::runFlexgraph("plan " + folder + "/rope.xml --output " + folder + "/plan.json");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json report = nlohmann::json::parse(fg::test::readFile(folder + "/plan.report.json"));
    EXPECT_TRUE(report["converged"].get<bool>());
    EXPECT_LT(report["final"]["cost"].get<double>(), report["initial"]["cost"].get<double>());
    EXPECT_EQ(report["history"].size(), report["iterations"].get<std::size_t>() + 1);
    const std::vector<fg::Keyframes> hands = fg::readTrajectoryFile(folder + "/plan.json");
    ASSERT_EQ(hands.size(), 2u);
    EXPECT_EQ(hands[0].hand, "leftPath");
    EXPECT_EQ(hands[0].times.size(), 10u);
}

TEST(ChompPlanner, UnconvergedPlanWritesNoTrajectoryAndFails) {
    const std::string folder = fg::test::temporaryFolder("chomp-fail");
    std::string xml = ropeScene(1.0, detour);
    xml.replace(xml.find("iterations=\"200\""), 16, "iterations=\"1\"");
    fg::test::writeFile(folder + "/rope.xml", xml);
    const fg::test::CommandResult run =
        fg::test::runFlexgraph("plan " + folder + "/rope.xml --output " + folder + "/plan.json");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("did not converge"), std::string::npos) << run.output;
    EXPECT_FALSE(std::filesystem::exists(folder + "/plan.json"));
    const nlohmann::json report = nlohmann::json::parse(fg::test::readFile(folder + "/plan.report.failed.json"));
    EXPECT_FALSE(report["converged"].get<bool>());
    EXPECT_TRUE(report.contains("bestIterate"));
}

} // namespace
