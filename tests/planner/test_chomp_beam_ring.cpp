// ChompPlanner on the paper's Section III world (scenes/paper/oring_beam_chomp.xml,
// the 40-node beam ring, contact with friction 0.7):
//  - the planner's model, quasi-static equilibria solved waypoint after
//    waypoint from the previous one with the friction anchored there, sees the
//    path dependence that decides the outcome: on the straight line the ring
//    ends unseated, on a horizontal-then-vertical path (positions only, no
//    tilt) seated, as the dynamic runs of the same paths in the failure
//    scene's world (`flexgraph run --trajectory`) report;
//  - planned from the scene's coarse sketch (4 keyframes: lower, pull
//    horizontally, go down) with keepCriteria, the plan converges, writes
//    plan.json, and replayed in the failure scene's world seats the ring
//    ("success": true) where the straight line does not; the test prints
//    what CHOMP changed against the sketch (U, smoothness, jerk, peak force).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "components/planner/ChompPlanner.h"
#include "components/trajectory/KeyframeCurve.h"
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

// The scene's sketch (scenes/paper/oring_beam_chomp.xml): lower to the top
// face's height beside the cylinder (1 s), pull horizontally (2.5 s), go down
// to the end pose (4 s).
const Path sketch{{0, 1, 2.5, 4}, {-0.015, -0.015, 0.01, 0}, {0.015, -0.003, -0.003, -0.015}};

/// The failure scene's straight line at the planner's interior times.
fg::chomp::Waypoints straightLine(Eigen::Index n) {
    fg::chomp::Waypoints w(n, 6);
    for (Eigen::Index k = 0; k < n; ++k) {
        const double u = (k + 1.0) / (n + 1);
        for (int h = 0; h < 2; ++h) {
            const double sign = h == 0 ? 1 : -1;
            w.row(k).segment<3>(3 * h) << -0.015 + u * 0.015, sign * (0.02605 + u * (0.0285 - 0.02605)),
                0.015 + u * (-0.03);
        }
    }
    return w;
}

/// The path as a trajectory file (its keyframes) with a hold to 4.5 s.
void writePath(const Path& p, const std::string& file) {
    std::vector<fg::Keyframes> hands(2);
    const char* names[2] = {"left", "right"};
    for (int h = 0; h < 2; ++h) {
        hands[h].hand = names[h];
        hands[h].kind = fg::StateKind::Rigid3;
        std::vector<double> times = p.t;
        times.push_back(4.5);
        for (double t : times) {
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
nlohmann::json replaySummary(const std::string& plan, const std::string& folder) {
    const std::string trajectory = plan.empty() ? "" : " --trajectory '" + plan + "'";
    const fg::test::CommandResult r = fg::test::runFlexgraph("run '" + paper + "oring_beam_failure.xml' --steps 450" +
                                                             trajectory + " --output '" + folder + "' --quiet");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return nlohmann::json::parse(fg::test::readFile(folder + "/summary.json"));
}
nlohmann::json replay(const std::string& plan, const std::string& folder) {
    return replaySummary(plan, folder)["results"]["/root/ring/seated"];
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
    const fg::chomp::Waypoints straight = straightLine(planner.initialWaypoints().rows());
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

/// The integral of |jerk|^2 (m^2/s^5) of a trajectory file's hand centres,
/// sampled at the planner's waypoint times t_k = 4 k / 17, k = 0..17
/// (third differences), both hands.
double jerkCost(const std::string& file) {
    const std::vector<fg::Keyframes> hands = fg::readTrajectoryFile(file);
    const int n = 17;
    const double dt = 4.0 / n;
    double sum = 0;
    for (const fg::Keyframes& k : hands) {
        const fg::KeyframeCurve curve(k, fg::Interpolation::Linear);
        std::vector<fg::Vec3> x;
        for (int i = 0; i <= n; ++i)
            x.push_back(curve.evaluate(i * dt).pose.center);
        for (int i = 0; i + 3 <= n; ++i)
            sum += (x[i + 3] - 3 * x[i + 2] + 3 * x[i + 1] - x[i]).squaredNorm() / std::pow(dt, 6) * dt;
    }
    return sum;
}

TEST(ChompBeamRing, PlanFromTheSketchSeatsTheRingWhereTheStraightLineFails) {
    const std::string folder = fg::test::temporaryFolder("chomp-beam-plan");
    const fg::test::CommandResult run =
        fg::test::runFlexgraph("plan '" + paper + "oring_beam_chomp.xml' --output '" + folder + "/plan.json'");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json report = nlohmann::json::parse(fg::test::readFile(folder + "/plan.report.json"));
    ASSERT_TRUE(report["converged"].get<bool>());
    const nlohmann::json& initial = report["initial"];
    const nlohmann::json& final = report["final"];
    EXPECT_LT(final["cost"].get<double>(), initial["cost"].get<double>());
    EXPECT_LT(final["smoothness"].get<double>(), initial["smoothness"].get<double>());
    // The model's prediction, kept along the descent: seated from the sketch to the plan.
    EXPECT_TRUE(initial["outcome"]["/root/ring/seated"]["seated"].get<bool>());
    EXPECT_TRUE(final["outcome"]["/root/ring/seated"]["seated"].get<bool>());

    writePath(sketch, folder + "/sketch.json");
    const nlohmann::json planned = replaySummary(folder + "/plan.json", folder + "/replay");
    const nlohmann::json drawn = replaySummary(folder + "/sketch.json", folder + "/sketch");
    const nlohmann::json straight = replaySummary("", folder + "/straight");
    EXPECT_TRUE(planned["success"].get<bool>()) << planned["results"].dump();
    EXPECT_GT(planned["results"]["/root/ring/seated"]["belowTopMargin"].get<double>(), 0.0);
    EXPECT_FALSE(straight["success"].get<bool>()) << straight["results"].dump();

    const auto margins = [](const nlohmann::json& s) {
        const nlohmann::json& r = s["results"]["/root/ring/seated"];
        return std::string(s["success"].get<bool>() ? "success" : "failure") + ", below-top margin " +
               std::to_string(r["belowTopMargin"].get<double>() * 1e3) + " mm, radial clearance " +
               std::to_string(r["radialClearance"].get<double>() * 1e3) + " mm, winding " +
               std::to_string(r["windingNumber"].get<double>()) + ", peak hand force " +
               std::to_string(s["results"]["/root/forces"]["hands"]["left"]["peakForce"].get<double>()) + " N";
    };
    std::printf("plan: %s; %d iterations, %.3g s; U %.4g -> %.4g J (energy %.4g -> %.4g J, smoothness %.4g -> "
                "%.4g J); jerk cost sketch %.4g, plan %.4g m^2/s^5\n",
                report["convergence"].get<std::string>().c_str(), report["iterations"].get<int>(),
                report["seconds"].get<double>(), initial["cost"].get<double>(), final["cost"].get<double>(),
                initial["energy"].get<double>(), final["energy"].get<double>(), initial["smoothness"].get<double>(),
                final["smoothness"].get<double>(), jerkCost(folder + "/sketch.json"), jerkCost(folder + "/plan.json"));
    // What CHOMP bought over the sketch: a lower peak hand force.
    EXPECT_LT(planned["results"]["/root/forces"]["hands"]["left"]["peakForce"].get<double>(),
              drawn["results"]["/root/forces"]["hands"]["left"]["peakForce"].get<double>());
    std::printf("replayed in the failure world:\n  plan:     %s\n  sketch:   %s\n  straight: %s\n",
                margins(planned).c_str(), margins(drawn).c_str(), margins(straight).c_str());
}

TEST(ChompBeamRing, WithoutKeepCriteriaTheDescentLeavesTheSeatingBasin) {
    // The same plan with keepCriteria off: U keeps falling past the seated
    // paths, and the planner refuses the result (exit 1, no plan.json).
    const std::string folder = fg::test::temporaryFolder("chomp-beam-free");
    std::string xml = fg::test::readFile(paper + "oring_beam_chomp.xml");
    xml.replace(xml.find("keepCriteria=\"true\"", xml.find("<ChompPlanner")), 19, "keepCriteria=\"false\"");
    fg::test::writeFile(folder + "/chomp.xml", xml); // beside a copy of the world it includes
    fg::test::writeFile(folder + "/oring_beam_world.xml", fg::test::readFile(paper + "oring_beam_world.xml"));
    const fg::test::CommandResult run =
        fg::test::runFlexgraph("plan '" + folder + "/chomp.xml' --output '" + folder + "/plan.json'");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    const nlohmann::json report = nlohmann::json::parse(fg::test::readFile(folder + "/plan.report.failed.json"));
    EXPECT_FALSE(report["converged"].get<bool>());
    EXPECT_NE(report["failure"].get<std::string>().find("does not meet the criteria"), std::string::npos);
    EXPECT_FALSE(report["final"]["outcome"]["/root/ring/seated"]["seated"].get<bool>());
    std::printf("without keepCriteria: U %.4g -> %.4g J, end equilibrium %s\n", report["initial"]["cost"].get<double>(),
                report["final"]["cost"].get<double>(), report["final"]["outcome"].dump().c_str());
}

TEST(ChompBeamRing, KeepCriteriaRefusesAStartThatDoesNotMeetThem) {
    // The chomp scene from the failure scene's straight line: its end
    // equilibrium is unseated, so there is no seating basin to keep.
    const std::string folder = fg::test::temporaryFolder("chomp-beam-straight");
    const auto planNode = [](const std::string& xml) {
        const std::size_t a = xml.find("<Node name=\"plan\">");
        return std::make_pair(a, xml.find("</Node>", a) + 7 - a);
    };
    std::string xml = fg::test::readFile(paper + "oring_beam_chomp.xml");
    const std::string failure = fg::test::readFile(paper + "oring_beam_failure.xml");
    const auto [from, length] = planNode(xml);
    const auto [failureFrom, failureLength] = planNode(failure);
    xml.replace(from, length, failure.substr(failureFrom, failureLength));
    fg::test::writeFile(folder + "/chomp.xml", xml);
    fg::test::writeFile(folder + "/oring_beam_world.xml", fg::test::readFile(paper + "oring_beam_world.xml"));
    const fg::test::CommandResult run =
        fg::test::runFlexgraph("plan '" + folder + "/chomp.xml' --output '" + folder + "/plan.json'");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    const nlohmann::json report = nlohmann::json::parse(fg::test::readFile(folder + "/plan.report.failed.json"));
    EXPECT_EQ(report["iterations"].get<int>(), 0);
    EXPECT_NE(report["failure"].get<std::string>().find("keepCriteria: the initial path"), std::string::npos)
        << report["failure"];
    EXPECT_FALSE(std::filesystem::exists(folder + "/plan.json"));
}

} // namespace
