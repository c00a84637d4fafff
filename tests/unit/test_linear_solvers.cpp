// The linear solvers against each other and against a dense solve, on one
// assembled stiffness (SparseLDLSolver with and without its envelope
// factorisation, CHOLMOD, CG, Eigen's LLT, LU and SVD); symbolic analysis
// reuse; indefinite and singular matrices.

#include <gtest/gtest.h>

#include "framework/linalg/SparseAssembler.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

/// A small 3D spring lattice (3 x 3 x 3 points, edges and face diagonals), one face fixed.
std::string latticeScene() {
    std::string positions, edges;
    const auto id = [](int i, int j, int k) {
        return i + 3 * (j + 3 * k);
    };
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) {
                positions += std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(k) + "  ";
                if (i < 2)
                    edges += std::to_string(id(i, j, k)) + " " + std::to_string(id(i + 1, j, k)) + "  ";
                if (j < 2)
                    edges += std::to_string(id(i, j, k)) + " " + std::to_string(id(i, j + 1, k)) + "  ";
                if (k < 2)
                    edges += std::to_string(id(i, j, k)) + " " + std::to_string(id(i, j, k + 1)) + "  ";
                if (i < 2 && j < 2)
                    edges += std::to_string(id(i, j, k)) + " " + std::to_string(id(i + 1, j + 1, k)) + "  ";
                if (j < 2 && k < 2)
                    edges += std::to_string(id(i, j, k)) + " " + std::to_string(id(i, j + 1, k + 1)) + "  ";
                if (i < 2 && k < 2)
                    edges += std::to_string(id(i, j, k)) + " " + std::to_string(id(i + 1, j, k + 1)) + "  ";
            }
    return R"(<Node name="root">
  <StaticSolver linearSolver="@ldl"/>
  <SparseLDLSolver name="ldl"/>
  <SparseLDLSolver name="envelope" envelope="always"/>
  <SparseLDLSolver name="simplicialLdl" envelope="never"/>
  <Node name="metis"><MetisOrderingMethod/><SparseLDLSolver name="ldl"/><CholmodSolver name="cholmod"/></Node>
  <CholmodSolver name="cholmod"/>
  <CholmodSolver name="simplicial" method="simplicial"/>
  <CGLinearSolver name="cg" iterations="2000" tolerance="1e-13" threshold="1e-300"/>
  <EigenSimplicialLLT name="llt"/>
  <EigenSparseLU name="lu"/>
  <SVDLinearSolver name="svd"/>
  <Node name="natural"><NaturalOrderingMethod/><EigenSimplicialLLT name="llt"/><EigenSparseLU name="lu"/></Node>
  <MechanicalObject name="dofs" position=")" +
           positions + R"("/>
  <MeshTopology edges=")" +
           edges + R"("/>
  <MeshSpringForceField stiffness="100"/>
  <BoxROI name="face" box="-0.1 -0.1 -0.1 0.1 2.1 2.1"/>
  <FixedProjectiveConstraint indices="@face.indices"/>
</Node>)";
}

class LinearSolvers : public ::testing::Test {
protected:
    void SetUp() override {
        sim = test::makeSimulation(latticeScene());
        system = &test::firstSystem(*sim);
        Configuration q0;
        DofVector v;
        system->gather(q0, v);
        q = testing::perturbed(*system, q0, 0.2, 7);
        assembler.configure(system->dofMap());
        assembler.begin();
        system->addStiffness(q, assembler, 1.0);
        assembler.finish();
        rhs = DofVector::LinSpaced(system->dofCount(), -1, 1);
        system->reduce(q, rhs);
    }
    LinearSolver& solver(const std::string& name) { return test::componentAt<LinearSolver>(*sim, "/" + name); }

    std::unique_ptr<Simulation> sim;
    MechanicalSystem* system = nullptr;
    Configuration q;
    SparseAssembler assembler;
    DofVector rhs;
};

TEST_F(LinearSolvers, AllAgreeWithADenseSolve) {
    const Eigen::MatrixXd dense = Eigen::MatrixXd(assembler.matrix()).selfadjointView<Eigen::Lower>();
    const DofVector reference = dense.ldlt().solve(rhs);
    ASSERT_GT(system->freeDofCount(), 50);
    for (const std::string name : {"ldl", "envelope", "simplicialLdl", "cholmod", "simplicial", "cg", "metis/ldl",
                                   "metis/cholmod", "llt", "lu", "svd", "natural/llt", "natural/lu"}) {
        LinearSolver& s = solver(name);
        ASSERT_EQ(s.factorize(assembler.matrix(), assembler.patternVersion()), LinearSolver::Status::Ok) << name;
        DofVector x;
        ASSERT_EQ(s.solve(rhs, x), LinearSolver::Status::Ok) << name << ": " << s.lastMessage();
        EXPECT_LT((x - reference).norm(), 1e-10 * reference.norm()) << name;
    }
}

TEST_F(LinearSolvers, SymbolicAnalysisIsReusedWhileThePatternHolds) {
    for (const std::string name : {"ldl", "envelope", "simplicialLdl", "cholmod", "llt", "lu"}) {
        LinearSolver& s = solver(name);
        for (int k = 0; k < 4; ++k) {
            assembler.begin();
            system->addStiffness(q, assembler, 1.0 + k);
            assembler.finish();
            ASSERT_EQ(s.factorize(assembler.matrix(), assembler.patternVersion()), LinearSolver::Status::Ok);
        }
        EXPECT_EQ(s.analysisCount(), 1) << name;
        EXPECT_EQ(s.factorizationCount(), 4) << name;
    }
}

TEST_F(LinearSolvers, CholeskyRejectsAnIndefiniteMatrixAndLdlLuAndSvdSolveIt) {
    DofVector shift = DofVector::Constant(system->dofCount(), -1e5);
    assembler.addToDiagonal(shift); // now negative definite on the free DOFs
    for (const std::string name : {"cholmod", "llt"})
        EXPECT_EQ(solver(name).factorize(assembler.matrix(), assembler.patternVersion()),
                  LinearSolver::Status::NotPositiveDefinite)
            << name;
    for (const std::string name : {"ldl", "envelope", "simplicialLdl", "lu", "svd"}) {
        LinearSolver& ldl = solver(name);
        ASSERT_EQ(ldl.factorize(assembler.matrix(), assembler.patternVersion()), LinearSolver::Status::Ok) << name;
        DofVector x;
        ASSERT_EQ(ldl.solve(rhs, x), LinearSolver::Status::Ok) << name;
        DofVector residual;
        assembler.multiply(x, residual);
        EXPECT_LT((residual - rhs).norm(), 1e-9 * rhs.norm()) << name;
    }
}

// A singular system: the SVD drops the zero singular value and gives the
// least-squares solution of least norm; the LU reports the matrix singular.
TEST_F(LinearSolvers, SvdSolvesASingularSystemInTheLeastSquaresSense) {
    SparseMatrix a(3, 3); // lower triangle of [[2, 1, 0], [1, 2, 0], [0, 0, 0]]
    a.insert(0, 0) = 2;
    a.insert(1, 0) = 1;
    a.insert(1, 1) = 2;
    a.makeCompressed();
    LinearSolver& svd = solver("svd");
    ASSERT_EQ(svd.factorize(a, 1234), LinearSolver::Status::Ok);
    DofVector x;
    ASSERT_EQ(svd.solve(DofVector::Constant(3, 3.0), x), LinearSolver::Status::Ok);
    EXPECT_LT((x - Eigen::Vector3d(1, 1, 0)).norm(), 1e-14) << x.transpose(); // b's third row has no solution
    EXPECT_NE(solver("lu").factorize(a, 1234), LinearSolver::Status::Ok);
}

} // namespace
} // namespace flexgraph
