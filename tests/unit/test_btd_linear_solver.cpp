// BTDLinearSolver on beams (BeamFEMForceField on Rigid3d frames): on an
// open chain its block Thomas solve agrees with SparseLDLSolver and with a
// dense solve to round-off, at rest and bent (indefinite stiffness), and a
// dynamic run gives SparseLDLSolver's motion; a closed ring of beams (frame 7
// coupled to frame 1; a coupling to the clamped frame 0 is eliminated) and a Vec3 system are refused with an error
// naming the solver, not factorised some other way.

#include <iostream>

#include <gtest/gtest.h>

#include "framework/core/Error.h"
#include "framework/linalg/SparseAssembler.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

/// Eight frames 1 m apart along x, frame 0 clamped (SOFA's BeamFEMForceField.scn).
std::string chainScene(const std::string& solvers, const char* lines = "0 1 1 2 2 3 3 4 4 5 5 6 6 7") {
    return R"(<Node name="root" gravity="0 -9.81 0" dt="0.01">
  )" + solvers +
           R"(
  <MechanicalObject template="Rigid3d" name="frames" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1  2 0 0 0 0 0 1
      3 0 0 0 0 0 1  4 0 0 0 0 0 1  5 0 0 0 0 0 1  6 0 0 0 0 0 1  7 0 0 0 0 0 1"/>
  <MeshTopology lines=")" +
           lines + R"("/>
  <FixedProjectiveConstraint indices="0"/>
  <UniformMass vertexMass="1 1 0.01 0 0 0 0.1 0 0 0 0.1"/>
  <BeamFEMForceField radius="0.1" radiusInner="0" youngModulus="20000000" poissonRatio="0.49"/>
</Node>)";
}

const char* const staticSolvers = R"(<StaticSolver linearSolver="@ldl"/> <SparseLDLSolver name="ldl"/>
  <SparseLDLSolver name="simplicial" envelope="never"/> <BTDLinearSolver name="btd" template="BTDMatrix6d"/>)";

TEST(BtdLinearSolver, AgreesWithSparseLdlOnAChainOfBeams) {
    auto sim = test::makeSimulation(chainScene(staticSolvers));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration rest;
    DofVector v;
    system.gather(rest, v);
    SparseAssembler assembler;
    assembler.configure(system.dofMap());
    // At rest (positive definite) and bent at random by 0.3 m / rad (indefinite).
    for (const double amplitude : {0.0, 0.3}) {
        const Configuration q = amplitude == 0 ? rest : testing::perturbed(system, rest, amplitude, 11);
        assembler.begin();
        system.addStiffness(q, assembler, 1.0);
        assembler.finish();
        DofVector rhs = DofVector::LinSpaced(system.dofCount(), -1, 1);
        system.reduce(q, rhs);
        const Eigen::MatrixXd dense = Eigen::MatrixXd(assembler.matrix()).selfadjointView<Eigen::Lower>();
        const DofVector reference = dense.lu().solve(rhs);
        for (const std::string name : {"ldl", "simplicial", "btd"}) {
            LinearSolver& s = test::componentAt<LinearSolver>(*sim, "/" + name);
            ASSERT_EQ(s.factorize(assembler.matrix(), assembler.patternVersion()), LinearSolver::Status::Ok) << name;
            DofVector x;
            ASSERT_EQ(s.solve(rhs, x), LinearSolver::Status::Ok) << name;
            EXPECT_LT((x - reference).norm(), 1e-11 * reference.norm()) << name << " at " << amplitude;
            DofVector residual;
            assembler.multiply(x, residual);
            EXPECT_LT((residual - rhs).norm(), 1e-10 * rhs.norm()) << name << " at " << amplitude;
        }
        if (amplitude > 0) { // the bent chain's stiffness has negative pivots, which BTD reports
            EXPECT_NE(test::componentAt<LinearSolver>(*sim, "/btd").lastMessage().find("indefinite"),
                      std::string::npos);
        }
    }
}

std::vector<double> finalPositions(const std::string& solvers, int steps) {
    auto sim = test::makeSimulation(chainScene(solvers));
    for (int step = 0; step < steps; ++step)
        sim->step();
    Configuration q;
    DofVector v;
    test::firstSystem(*sim).gather(q, v);
    return {q.q.begin(), q.q.end()};
}

TEST(BtdLinearSolver, ARunFollowsSparseLdl) {
    const char* const ode = R"(<EulerImplicitSolver rayleighStiffness="0" rayleighMass="0.1"/>)";
    const std::vector<double> ldl = finalPositions(std::string(ode) + "<SparseLDLSolver/>", 50);
    const std::vector<double> btd = finalPositions(std::string(ode) + "<BTDLinearSolver/>", 50);
    ASSERT_EQ(ldl.size(), btd.size());
    double worst = 0;
    for (std::size_t i = 0; i < ldl.size(); ++i)
        worst = std::max(worst, std::abs(ldl[i] - btd[i]));
    std::cout << "largest difference after 50 steps: " << worst << "\n";
    EXPECT_LT(worst, 1e-12); // m and quaternion components; measured: 0 (the Newton loops end on the same q)
    EXPECT_EQ(finalPositions(std::string(ode) + "<BTDLinearSolver/>", 50), btd) << "not deterministic";
}

/// The first step's error, which names the solver and says why.
std::string firstStepError(const std::string& xml) {
    auto sim = test::makeSimulation(xml);
    try {
        sim->step();
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

TEST(BtdLinearSolver, RefusesARingOfBeams) {
    const std::string error = firstStepError(
        chainScene("<EulerImplicitSolver/> <BTDLinearSolver name=\"btd\"/>", "0 1 1 2 2 3 3 4 4 5 5 6 6 7 7 1"));
    EXPECT_NE(error.find("/root/btd"), std::string::npos) << error;
    EXPECT_NE(error.find("not block tridiagonal: block 7 is coupled to block 1"), std::string::npos) << error;
}

TEST(BtdLinearSolver, RefusesPointsThatAreNotFrames) {
    const std::string error = firstStepError(R"(<Node name="root">
  <EulerImplicitSolver/> <BTDLinearSolver name="btd"/>
  <MechanicalObject position="0 0 0  1 0 0  2 0 0"/> <UniformMass vertexMass="1"/>
</Node>)");
    EXPECT_NE(error.find("/root/btd"), std::string::npos) << error;
    EXPECT_NE(error.find("9 unknowns, not a whole number of 6-unknown blocks"), std::string::npos) << error;
}

} // namespace
} // namespace flexgraph
