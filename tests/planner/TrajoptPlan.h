#pragma once
// Runs a scene's TrajectoryOptimizer and measures the result: penetration per
// sample, and whether the scene's RingPlacementCriterion sees the ring seated
// at t = T.

#include <chrono>
#include <string>
#include <vector>

#include "components/planner/TrajectoryOptimizer.h"
#include "framework/io/ResultReporter.h"

#include "TrajoptScenes.h"
#include "support/TestScene.h"

namespace trajopt_test {

struct RingPlan {
    bool converged = false;
    std::string failure;
    std::vector<flexgraph::Configuration> q;
    Eigen::MatrixXd y;
    std::vector<double> penetration; ///< per sample (m)
    bool seated = false;
    int iterations = 0;
    double seconds = 0; ///< setUp + optimise, wall clock
};

/// `name` is the scene's file name: includes are found next to it.
inline RingPlan planScene(const std::string& xml, const std::string& name = "test.xml") {
    namespace fg = flexgraph;
    auto sim = fg::test::makeSimulation(xml, name);
    auto& planner = fg::test::componentAt<fg::TrajectoryOptimizer>(*sim, "/planner");
    RingPlan r;
    const auto start = std::chrono::steady_clock::now();
    planner.setUp(const_cast<fg::CompiledScene&>(sim->compiled()));
    nlohmann::json history = nlohmann::json::array();
    r.converged = planner.optimise(history, r.failure);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.iterations = static_cast<int>(history.size()) - 1;
    r.q = planner.configurations();
    r.y = planner.handPositions();
    for (const fg::Configuration& q : r.q) {
        planner.configurations().assign(r.q.size(), q); // every sample at q: its penetration
        r.penetration.push_back(planner.maxPenetration());
    }
    planner.system().publish(r.q.back(), fg::DofVector::Zero(planner.system().dofCount()));
    auto* criterion = dynamic_cast<fg::ResultReporter*>(fg::test::findByPath(sim->root(), "/ring/seated"));
    r.seated = criterion != nullptr && criterion->success().value_or(false);
    return r;
}

} // namespace trajopt_test
