// PCGLinearSolver on the stiffness of a clamped hyperelastic bar (SPD once
// the clamped DOFs are eliminated): an exact factorisation as preconditioner
// converges in one iteration, a stale one (update_step > 1, stiffness taken
// at another configuration) in a few; Jacobi, block Jacobi and SSOR beat
// plain CG on a bar of two materials 10^3 apart; every variant agrees with
// SparseLDLSolver; repeated solves are bit-identical; and in a run the ODE
// solver finds the PCG beside its preconditioner.

#include <cstring>
#include <iostream>
#include <map>

#include <gtest/gtest.h>

#include "framework/linalg/SparseAssembler.h"
#include "framework/solvers/PCGLinearSolver.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/TestScene.h"
#include "support/TetBox.h"

namespace flexgraph {
namespace {

const char* const solvers = R"(
  <StaticSolver linearSolver="@reference"/>
  <SparseLDLSolver name="reference"/>
  <SparseLDLSolver name="ldl"/> <SparseLDLSolver name="ldl3"/>
  <JacobiPreconditioner name="jacobi"/> <BlockJacobiPreconditioner name="blockJacobi"/>
  <SSORPreconditioner name="ssor"/> <SSORPreconditioner name="ssor15" omega="1.5"/>
  <PCGLinearSolver name="exact" preconditioner="@ldl" iterations="1000" tolerance="1e-16"/>
  <PCGLinearSolver name="stale" preconditioner="@ldl3" update_step="3" iterations="1000" tolerance="1e-16"/>
  <SparseLDLSolver name="shared"/>
  <PCGLinearSolver name="shareA" preconditioner="@shared" update_step="100" iterations="1000" tolerance="1e-16"/>
  <PCGLinearSolver name="shareB" preconditioner="@shared" update_step="100" iterations="1000" tolerance="1e-16"/>
  <PCGLinearSolver name="plain" iterations="20000" tolerance="1e-16"/>
  <PCGLinearSolver name="off" preconditioner="@jacobi" use_precond="false" iterations="20000" tolerance="1e-16"/>
  <PCGLinearSolver name="pcgJacobi" preconditioner="@jacobi" iterations="5000" tolerance="1e-16"/>
  <PCGLinearSolver name="pcgBlockJacobi" preconditioner="@blockJacobi" iterations="5000" tolerance="1e-16"/>
  <PCGLinearSolver name="pcgSsor" preconditioner="@ssor" iterations="5000" tolerance="1e-16"/>
  <PCGLinearSolver name="pcgSsor15" preconditioner="@ssor15" iterations="5000" tolerance="1e-16"/>
)";

/// A bar 1 x 1 x 5 m of 2 x 2 x 10 cubes (6 tetrahedra each), clamped at z = 0;
/// the tetrahedra with z > `split` get `stiffMu`, the others mu = 3448 Pa.
std::string barScene(double split, const char* stiffParameters) {
    const test::TetBox box = test::tetBox(2, 2, 10, Vec3(1, 1, 5));
    std::string soft, stiff;
    for (const auto& t : box.tetrahedra) {
        const double z =
            (box.points[t[0]].z() + box.points[t[1]].z() + box.points[t[2]].z() + box.points[t[3]].z()) / 4;
        (z > split ? stiff : soft) += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
                                      " " + std::to_string(t[3]) + "  ";
    }
    std::string xml = std::string(R"(<Node name="root" gravity="0 -9.81 0">)") + solvers +
                      R"(<MechanicalObject name="dofs" position=")" + box.positionText() + R"("/>
  <UniformMass vertexMass="1"/>
  <Node name="soft"><MeshTopology tetrahedra=")" +
                      soft + R"("/>
    <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet="3448.2759 31034.483"/></Node>)";
    if (!stiff.empty())
        xml += R"(<Node name="stiff"><MeshTopology tetrahedra=")" + stiff + R"("/>
    <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet=")" +
               stiffParameters + R"("/></Node>)";
    return xml + R"(<BoxROI name="clamp" box="-0.1 -0.1 -0.01 1.1 1.1 0.01"/>
  <FixedProjectiveConstraint indices="@clamp.indices"/>
</Node>)";
}

class PcgLinearSolver : public ::testing::Test {
protected:
    void load(const std::string& xml) {
        sim = test::makeSimulation(xml);
        system = &test::firstSystem(*sim);
        DofVector v;
        system->gather(q0, v);
        assembler.configure(system->dofMap());
        assembleAt(q0);
        rhs = DofVector::LinSpaced(system->dofCount(), -1, 1);
        system->reduce(q0, rhs);
    }
    void assembleAt(const Configuration& q) {
        assembler.begin();
        system->addStiffness(q, assembler, 1.0);
        if (withMass)
            system->addMassMatrix(q, assembler, 1 / (0.02 * 0.02));
        assembler.finish();
    }
    PCGLinearSolver& pcg(const std::string& name) { return test::componentAt<PCGLinearSolver>(*sim, "/" + name); }
    LinearSolver& solver(const std::string& name) { return test::componentAt<LinearSolver>(*sim, "/" + name); }
    /// Factorises and solves with `name`; returns x.
    DofVector solveWith(const std::string& name) {
        LinearSolver& s = solver(name);
        EXPECT_EQ(s.factorize(assembler.matrix(), assembler.patternVersion()), LinearSolver::Status::Ok) << name;
        DofVector x;
        EXPECT_EQ(s.solve(rhs, x), LinearSolver::Status::Ok) << name << ": " << s.lastMessage();
        return x;
    }

    std::unique_ptr<Simulation> sim;
    MechanicalSystem* system = nullptr;
    Configuration q0;
    SparseAssembler assembler;
    DofVector rhs;
    bool withMass = false; ///< K + M/h^2 (h = 20 ms), backward Euler's matrix, instead of K
};

TEST_F(PcgLinearSolver, AnExactFactorisationConvergesInOneIteration) {
    load(barScene(10, ""));
    const DofVector reference = solveWith("reference");
    const DofVector x = solveWith("exact");
    EXPECT_EQ(pcg("exact").lastIterations(), 1u);
    EXPECT_LT((x - reference).norm(), 1e-12 * reference.norm());
}

TEST_F(PcgLinearSolver, AStaleFactorisationTakesAFewIterationsUntilItsRefresh) {
    withMass = true;
    load(barScene(10, ""));
    PCGLinearSolver& stale = pcg("stale");
    solveWith("stale"); // factorised here (solve 1 of 3)
    EXPECT_EQ(stale.lastIterations(), 1u);
    // The nodes moved by up to 2 cm at random: another stiffness.
    assembleAt(testing::perturbed(*system, q0, 0.02, 3));
    const DofVector reference = solveWith("reference");
    std::vector<unsigned> iterations;
    for (int solve = 2; solve <= 4; ++solve) {
        const DofVector x = solveWith("stale");
        iterations.push_back(stale.lastIterations());
        std::cout << "solve " << solve << ": " << iterations.back() << " iterations\n";
        EXPECT_LT((x - reference).norm(), 1e-7 * reference.norm()) << "solve " << solve;
    }
    // Solves 2 and 3 reuse the factor of solve 1; solve 4 refreshes it.
    // Measured: 9 and 9 iterations, then 1.
    EXPECT_EQ(stale.preconditionerRefreshes(), 2);
    EXPECT_GT(iterations[0], 1u);
    EXPECT_LE(iterations[0], 15u);
    EXPECT_EQ(iterations[1], iterations[0]);
    EXPECT_EQ(iterations[2], 1u);
}

// Two PCGs sharing one preconditioner: each refreshes it when the other has
// factorised it since, instead of applying the other's factor.
TEST_F(PcgLinearSolver, ASharedPreconditionerIsRefreshedForEachUser) {
    withMass = true;
    load(barScene(10, ""));
    solveWith("shareA");
    assembleAt(testing::perturbed(*system, q0, 0.02, 3));
    solveWith("shareB");
    assembleAt(q0);
    const DofVector reference = solveWith("reference");
    const DofVector x = solveWith("shareA");
    EXPECT_EQ(pcg("shareA").preconditionerRefreshes(), 2);
    EXPECT_EQ(pcg("shareA").lastIterations(), 1u);
    EXPECT_LT((x - reference).norm(), 1e-10 * reference.norm());
}

// SOFA v25's form: the refresh rate is a PreconditionedMatrixFreeSystem's assemblingRate.
TEST_F(PcgLinearSolver, APreconditionedMatrixFreeSystemSetsTheRefreshRate) {
    std::string xml = barScene(10, "");
    xml.replace(xml.find(solvers), std::string(solvers).size(),
                R"(<StaticSolver linearSolver="@reference"/> <SparseLDLSolver name="reference"/>
  <Node name="rated"><PreconditionedMatrixFreeSystem assemblingRate="3"/> <SparseLDLSolver name="ldl"/>
    <PCGLinearSolver name="pcg" preconditioner="@ldl" iterations="1000" tolerance="1e-16"/></Node>)");
    load(xml);
    for (int solve = 1; solve <= 4; ++solve)
        solveWith("rated/pcg");
    EXPECT_EQ(pcg("rated/pcg").preconditionerRefreshes(), 2); // solves 1 and 4
}

TEST_F(PcgLinearSolver, PreconditionersBeatPlainCgOnTwoMaterials) {
    load(barScene(2.5, "3.448e6 3.103e7")); // the upper half 10^3 times stiffer
    const DofVector reference = solveWith("reference");
    std::map<std::string, unsigned> iterations;
    for (const std::string name : {"plain", "off", "pcgJacobi", "pcgBlockJacobi", "pcgSsor", "pcgSsor15", "exact"}) {
        const DofVector x = solveWith(name);
        iterations[name] = pcg(name).lastIterations();
        EXPECT_LT((x - reference).norm(), 1e-8 * reference.norm()) << name;
        std::cout << name << ": " << iterations[name] << " iterations\n";
    }
    // Measured (tolerance 1e-16 on the squared preconditioned ratio):
    // plain 3271, Jacobi 377, block Jacobi 341, SSOR 152, SSOR(omega 1.5) 191, exact 1.
    EXPECT_EQ(iterations["off"], iterations["plain"]); // use_precond="false" is plain CG
    EXPECT_LT(iterations["pcgJacobi"], iterations["plain"] / 2);
    EXPECT_LT(iterations["pcgBlockJacobi"], iterations["plain"] / 2);
    EXPECT_LT(iterations["pcgSsor"], iterations["pcgJacobi"]);
    EXPECT_EQ(iterations["exact"], 1u);
}

TEST_F(PcgLinearSolver, RepeatedSolvesAreBitIdentical) {
    load(barScene(2.5, "3.448e6 3.103e7"));
    for (const std::string name : {"pcgJacobi", "pcgSsor", "stale"}) {
        const DofVector first = solveWith(name);
        const DofVector second = solveWith(name);
        ASSERT_EQ(first.size(), second.size());
        EXPECT_EQ(std::memcmp(first.data(), second.data(), sizeof(double) * first.size()), 0) << name;
    }
}

/// SOFA's layout: the ODE solver finds the PCG, not its preconditioner beside it.
std::string dynamicBar(const std::string& linear) {
    std::string xml = barScene(10, "");
    const std::size_t begin = xml.find(solvers);
    xml.replace(begin, std::string(solvers).size(),
                R"(<EulerImplicitSolver rayleighStiffness="0.1" rayleighMass="0.1"/>)" + linear);
    return xml;
}

TEST_F(PcgLinearSolver, ARunAgreesWithSparseLdl) {
    const auto finalPositions = [](const std::string& linear) {
        auto run = test::makeSimulation(dynamicBar(linear));
        for (int step = 0; step < 10; ++step)
            run->step();
        Configuration q;
        DofVector v;
        test::firstSystem(*run).gather(q, v);
        return std::vector<double>(q.q.begin(), q.q.end());
    };
    const std::vector<double> ldl = finalPositions("<SparseLDLSolver/>");
    for (
        const std::string linear :
        {R"(<PCGLinearSolver preconditioner="@p" update_step="4" iterations="1000" tolerance="1e-20"/>
             <SparseLDLSolver name="p"/>)",
         R"(<PCGLinearSolver preconditioner="@p" iterations="5000" tolerance="1e-20"/><SSORPreconditioner name="p"/>)"}) {
        const std::vector<double> pcgRun = finalPositions(linear);
        ASSERT_EQ(pcgRun.size(), ldl.size());
        double worst = 0;
        for (std::size_t i = 0; i < ldl.size(); ++i)
            worst = std::max(worst, std::abs(pcgRun[i] - ldl[i]));
        EXPECT_LT(worst, 1e-9) << linear; // m; the Newton loops stop at 1e-10 N
        EXPECT_EQ(finalPositions(linear), pcgRun) << "not deterministic: " << linear;
    }
}

} // namespace
} // namespace flexgraph
