// The planners reuse the compiled system, so force fields and masses on
// mapped states need nothing of their own: a plan with the object's springs
// (and mass) on an IdentityMapping of its DOFs is the plan without the
// mapping, to round-off. TrajectoryOptimizer on the spring chain of
// test_trajectory_optimizer.cpp, ChompPlanner on the rope of test_chomp_planner.cpp.

#include <string>

#include <gtest/gtest.h>

#include "components/planner/ChompPlanner.h"
#include "components/planner/TrajectoryOptimizer.h"

#include "TrajoptScenes.h"
#include "support/TestScene.h"

namespace fg = flexgraph;
using fg::test::componentAt;

namespace {

/// `scene` with `line` moved into a child node that maps the object's state.
std::string onMappedCopy(std::string scene, const std::string& line) {
    const std::size_t at = scene.find(line);
    if (at == std::string::npos)
        throw std::runtime_error("no " + line + " in the scene");
    return scene.replace(at, line.size(),
                         "<Node name=\"mapped\"><MechanicalObject name=\"copy\"/><IdentityMapping/>" + line +
                             "</Node>");
}

template <class Planner>
fg::PlanResult planOf(const std::string& xml) {
    auto sim = fg::test::makeSimulation(xml);
    auto& planner = componentAt<Planner>(*sim, "/planner");
    return planner.plan(const_cast<fg::CompiledScene&>(sim->compiled()));
}

void expectSameTrajectories(const fg::PlanResult& direct, const fg::PlanResult& mapped, double tolerance) {
    ASSERT_TRUE(direct.converged) << direct.failure;
    ASSERT_TRUE(mapped.converged) << mapped.failure;
    ASSERT_EQ(direct.trajectory.size(), mapped.trajectory.size());
    for (std::size_t h = 0; h < direct.trajectory.size(); ++h) {
        ASSERT_EQ(direct.trajectory[h].poses.size(), mapped.trajectory[h].poses.size());
        for (std::size_t k = 0; k < direct.trajectory[h].poses.size(); ++k)
            EXPECT_LT((direct.trajectory[h].poses[k].center - mapped.trajectory[h].poses[k].center).norm(), tolerance)
                << "hand " << h << " sample " << k;
    }
}

TEST(PlannersOnMappedStates, TrajectoryOptimizerPlansTheSameWithSpringsOnAMappedState) {
    const std::string direct = trajopt_test::chainScene("nbSamples=\"6\" deviationWeight=\"30\" tolerance=\"1e-11\"",
                                                        "0 0 0  -0.01 0 0", "0.1 0 0  0.13 0 0");
    const std::string springs =
        R"(<SpringForceField name="springs" stiffness="40" indices1="0 1" indices2="1 2" lengths="0.05"/>)";
    expectSameTrajectories(planOf<fg::TrajectoryOptimizer>(direct),
                           planOf<fg::TrajectoryOptimizer>(onMappedCopy(direct, springs)), 1e-9);
}

TEST(PlannersOnMappedStates, ChompPlansTheSameWithSpringsAndMassOnAMappedState) {
    const std::string direct = R"(<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <ChompPlanner name="planner" hands="@/rope/leftHand @/rope/rightHand" linearSolver="@/rope/linear"
      nbWaypoints="8" endTime="2" smoothnessWeight="0.05" energyWeight="1" residualTolerance="1e-11" iterations="200" tolerance="1e-2"/>
  <Node name="rope">
    <StaticSolver name="solver"/>
    <SparseLDLSolver name="linear"/>
    <MechanicalObject name="dofs" position="0 0 0  0.05 0 0  0.1 0 0  0.15 0 0  0.2 0 0"/>
    <UniformMass name="mass" vertexMass="0.01"/><SpringForceField name="springs" stiffness="50" indices1="0 1 2 3" indices2="1 2 3 4" lengths="0.05"/>
    <Trajectory name="leftPath" times="0 1 2" positions="0 0 0  -0.05 0.03 0.08  0.02 0 0.05"/>
    <Trajectory name="rightPath" times="0 2" positions="0.2 0 0  0.22 0 0.05"/>
    <HandController name="leftHand" label="left" trajectory="@leftPath" index="0" stiffness="1e5"/>
    <HandController name="rightHand" label="right" trajectory="@rightPath" index="4" stiffness="1e5"/>
  </Node>
</Node>)";
    const std::string massAndSprings =
        R"(<UniformMass name="mass" vertexMass="0.01"/><SpringForceField name="springs" stiffness="50" indices1="0 1 2 3" indices2="1 2 3 4" lengths="0.05"/>)";
    expectSameTrajectories(planOf<fg::ChompPlanner>(direct),
                           planOf<fg::ChompPlanner>(onMappedCopy(direct, massAndSprings)), 1e-9);
}

} // namespace
