// ChompPlanner on the paper's Section III world (scenes/paper/oring_beam_chomp.xml,
// the 40-node beam ring, contact with friction 0.7):
//  - the planner's model, quasi-static equilibria solved waypoint after
//    waypoint from the previous one with the friction anchored there, sees the
//    path dependence that decides the outcome: on the straight line the ring
//    ends unseated, on a horizontal-then-vertical path (positions only, no
//    tilt) seated, as the dynamic runs of the same paths in the failure
//    scene's world (`flexgraph run --trajectory`) report;
//  - planning the scene lowers U by orders of magnitude and reports the
//    criterion at the plan's end equilibrium; the plan does not seat the ring
//    in the dynamic replay (the known gap, scenes/paper/oring_beam_chomp.xml).

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "components/planner/ChompPlanner.h"
#include "components/trajectory/TrajectoryFile.h"

#include "support/TestScene.h"

namespace fg = flexgraph;

namespace {

const std::string paper = std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/paper/";

/// The hands' path as keyframes (x, z of both hands; y = +-yOf(t)).
struct Path {
    std::vector<double> t, x, z;
    static double y(double t) { return 0.02605 + std::min(t, 1.0) * (0.0285 - 0.02605); }
    fg::Vec3 at(double time, int hand) const {
        std::size_t s = 0;
        while (s + 2 < t.size() && time > t[s + 1])
            ++s;
        const double u = std::clamp((time - t[s]) / (t[s + 1] - t[s]), 0.0, 1.0);
        return {x[s] + u * (x[s + 1] - x[s]), (hand == 0 ? 1 : -1) * y(time), z[s] + u * (z[s + 1] - z[s])};
    }
};

// Horizontal (stretching, 1 - 2 s) then vertical (2 - 3 s), then centred;
// the shape the paper describes, without the success scene's tilt.
const Path horizontalThenVertical{
    {0, 1, 2, 3, 4}, {-0.015, -0.015, 0.01, 0.01, 0}, {0.015, -0.003, -0.003, -0.015, -0.015}};

/// The path's waypoints at the planner's interior times 4 k / (N + 1).
fg::chomp::Waypoints sampled(const Path& p, Eigen::Index n) {
    fg::chomp::Waypoints w(n, 6);
    for (Eigen::Index k = 0; k < n; ++k)
        for (int h = 0; h < 2; ++h)
            w.row(k).segment<3>(3 * h) = p.at(4.0 * (k + 1) / (n + 1), h).transpose();
    return w;
}

/// The path as a trajectory file with a hold to 4.5 s.
void writePath(const Path& p, const std::string& file) {
    std::vector<fg::Keyframes> hands(2);
    const char* names[2] = {"left", "right"};
    for (int h = 0; h < 2; ++h) {
        hands[h].hand = names[h];
        hands[h].kind = fg::StateKind::Rigid3;
        for (double t : {0.0, 1.0, 2.0, 3.0, 4.0, 4.5}) {
            fg::Rigid3 pose;
            pose.center = p.at(std::min(t, 4.0), h);
            pose.orientation = fg::Quat::Identity();
            hands[h].times.push_back(t);
            hands[h].poses.push_back(pose);
        }
    }
    fg::writeTrajectoryFile(file, hands);
}

/// `flexgraph run` of the failure scene's world with the hands on `plan`
/// (empty: the scene's own straight line); its ring criterion.
nlohmann::json replay(const std::string& plan, const std::string& folder) {
    const std::string trajectory = plan.empty() ? "" : " --trajectory '" + plan + "'";
    const fg::test::CommandResult r = fg::test::runFlexgraph("run '" + paper + "oring_beam_failure.xml' --steps 450" +
                                                             trajectory + " --output '" + folder + "' --quiet");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json summary = nlohmann::json::parse(fg::test::readFile(folder + "/summary.json"));
    return summary["results"]["/root/ring/seated"];
}

TEST(ChompBeamRing, TheQuasiStaticModelSeesThePathDependence) {
    const std::string file = paper + "oring_beam_chomp.xml";
    auto sim = fg::test::makeSimulation(fg::test::readFile(file), file);
    auto& planner = fg::test::componentAt<fg::ChompPlanner>(*sim, "/planner");
    auto& scene = const_cast<fg::CompiledScene&>(sim->compiled());
    planner.setUp(scene);
    auto* criterion = dynamic_cast<fg::ResultReporter*>(fg::test::findByPath(sim->root(), "/ring/seated"));
    ASSERT_NE(criterion, nullptr);
    const auto endOutcome = [&](const fg::chomp::Waypoints& w) {
        const fg::chomp::Evaluation e = planner.evaluate(w);
        EXPECT_TRUE(e.ok()) << e.failure;
        const fg::MechanicalSystem& system = *scene.systems.front();
        system.publish(e.states.back(), fg::DofVector::Zero(system.dofCount()));
        return criterion->result();
    };
    const fg::chomp::Waypoints straight = planner.initialWaypoints();
    const nlohmann::ordered_json quasiStaticStraight = endOutcome(straight);
    const nlohmann::ordered_json quasiStaticBent = endOutcome(sampled(horizontalThenVertical, straight.rows()));
    planner.tearDown();
    EXPECT_FALSE(quasiStaticStraight["seated"].get<bool>()) << quasiStaticStraight.dump();
    EXPECT_TRUE(quasiStaticBent["seated"].get<bool>()) << quasiStaticBent.dump();

    const std::string folder = fg::test::temporaryFolder("chomp-beam-paths");
    writePath(horizontalThenVertical, folder + "/bent.json");
    const nlohmann::json dynamicStraight = replay("", folder + "/straight");
    const nlohmann::json dynamicBent = replay(folder + "/bent.json", folder + "/bent");
    EXPECT_FALSE(dynamicStraight["seated"].get<bool>()) << dynamicStraight.dump();
    EXPECT_TRUE(dynamicBent["seated"].get<bool>()) << dynamicBent.dump();
    std::printf("below-top margin (m): straight quasi-static %.4g dynamic %.4g; bent quasi-static %.4g dynamic %.4g\n",
                quasiStaticStraight["belowTopMargin"].get<double>(), dynamicStraight["belowTopMargin"].get<double>(),
                quasiStaticBent["belowTopMargin"].get<double>(), dynamicBent["belowTopMargin"].get<double>());
}

TEST(ChompBeamRing, PlanLowersTheCostButItsPathDoesNotSeatTheRing) {
    const std::string folder = fg::test::temporaryFolder("chomp-beam-plan");
    const fg::test::CommandResult run =
        fg::test::runFlexgraph("plan '" + paper + "oring_beam_chomp.xml' --output '" + folder + "/plan.json'");
    const nlohmann::json report = nlohmann::json::parse(fg::test::readFile(folder + "/plan.report.json"));
    const double initial = report["initial"]["cost"].get<double>(), final = report["final"]["cost"].get<double>();
    std::printf("plan: exit %d, %d iterations, %.3g s, U %.4g -> %.4g J, %s\n", run.exitCode,
                report["iterations"].get<int>(), report["seconds"].get<double>(), initial, final,
                report["failure"].get<std::string>().c_str());
    EXPECT_LT(final, 1e-2 * initial);
    EXPECT_FALSE(report["initial"]["outcome"]["/root/ring/seated"]["seated"].get<bool>());
    // The known gap: no converged plan (exit 1, no plan.json) and its best
    // iterate leaves the ring on the top face when replayed. When this
    // changes, update the scene's header and docs/architecture.md.
    EXPECT_EQ(run.exitCode, 1) << run.output;
    ASSERT_TRUE(report.contains("bestIterate"));
    fg::test::writeFile(folder + "/best.json", report["bestIterate"].dump());
    const nlohmann::json dynamic = replay(folder + "/best.json", folder + "/replay");
    std::printf("best iterate: model's end equilibrium %s; dynamic replay %s\n",
                report["final"]["outcome"]["/root/ring/seated"].dump().c_str(), dynamic.dump().c_str());
    EXPECT_FALSE(dynamic["seated"].get<bool>());
}

} // namespace
