// CorotationalFEMForceField's statics against SOFA's force model on the same
// prisms: SOFA's force -Q K u (one polar rotation of the rigid fit per
// element, rotationMethod stable_polar, SOFA's default) is not the
// gradient of anything; flexgraph's element is its energy 1/2 u^T K u,
// whose force differs from SOFA's by O(|u|^2) (test_element_fem.cpp). Here
// the cantilever of test_element_fem_statics.cpp (1 x 0.1 x 0.1 m, 20 x 2 x 2
// cells split into SOFA's prisms, E = 10 MPa, nu = 0.3, tip load P) is
// solved both ways: flexgraph's StaticSolver, and SOFA's equilibrium
// sum_e -Q K u + P = 0 iterated with SOFA's stiffness Q K Q^T (as SOFA's
// static solver does) from flexgraph's solution. The force difference is
// O(|u|^2), so the equilibria differ by O(deflection / L) relative (measured:
// 0.07 deflection / L, a first-order difference, where the hexahedron's
// averaged-edge frame gives a second-order one: test_hexahedron_cantilever.cpp).

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include "components/fem/element/CorotatedElement.h"
#include "components/fem/element/IsoparametricElement.h"
#include "components/fem/element/LinearPrismShape.h"
#include "components/state/MechanicalObject.h"

#include "support/ElementMeshes.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

using namespace fem::element;
using Model = CorotatedElement<6>;

constexpr double length = 1.0, side = 0.1, youngModulus = 1e7, poissonRatio = 0.3, smallLoad = 0.025;
constexpr int cellsX = 20, cellsYZ = 2;

/// The tip face's nodal loads (bilinear weights of a uniform traction), -y.
Eigen::VectorXd tipLoads(int pointCount, double load) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * pointCount);
    const auto weight = [](int s) {
        return s == 0 || s == cellsYZ ? 0.5 : 1.0;
    };
    for (int k = 0; k <= cellsYZ; ++k)
        for (int j = 0; j <= cellsYZ; ++j)
            f[3 * (cellsX + (cellsX + 1) * (j + (cellsYZ + 1) * k)) + 1] =
                -load * weight(j) * weight(k) / (cellsYZ * cellsYZ);
    return f;
}

std::vector<Vec3> flexgraphEquilibrium(const test::ElementMesh& mesh, double load, bool affine) {
    const Eigen::VectorXd f = tipLoads(static_cast<int>(mesh.points.size()), load);
    std::ostringstream clamped, forces, tip;
    forces.precision(17);
    for (int p = 0; p < static_cast<int>(mesh.points.size()); ++p) {
        if (mesh.points[p].x() == 0)
            clamped << p << ' ';
        if (f.segment<3>(3 * p).norm() > 0) {
            tip << p << ' ';
            forces << "0 " << f[3 * p + 1] << " 0  ";
        }
    }
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="50" absoluteResidualStoppingThreshold="1e-12"
                       relativeInitialStoppingThreshold="1e-11"/>
  <StaticSolver newtonSolver="@newton"/> <SparseLDLSolver/>
  )" + mesh.topologyText() + R"(
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <CorotationalFEMForceField template="Vec3,Prism" youngModulus="1e7" poissonRatio="0.3" rotationMethod=")" +
                                    (affine ? "polar_affine" : "polar") + R"("/>
  <FixedProjectiveConstraint indices=")" +
                                    clamped.str() + R"("/>
  <ConstantForceField indices=")" + tip.str() +
                                    R"(" forces=")" + forces.str() + R"("/>
</Node>)");
    sim->step();
    return test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
}

/// SOFA's equilibrium, iterated from x with SOFA's stiffness.
std::vector<Vec3> sofaEquilibrium(const test::ElementMesh& mesh, double load, bool affine, std::vector<Vec3> x,
                                  int& iterations) {
    std::vector<Model> elements;
    for (const auto& c : mesh.cells) {
        Model::Nodes rest;
        for (int a = 0; a < 6; ++a)
            rest.col(a) = mesh.points[static_cast<std::size_t>(c[a])];
        const IsoparametricElement<LinearPrismShape> iso(rest);
        elements.emplace_back(ElementRotation::Polar, rest, affine ? Model::affineFit(rest) : Model::rigidFit(rest),
                              iso.stiffness(youngModulus, poissonRatio));
    }
    const int n = static_cast<int>(mesh.points.size());
    const Eigen::VectorXd external = tipLoads(n, load);
    for (iterations = 0; iterations < 200; ++iterations) {
        Eigen::VectorXd residual = external;
        std::vector<Eigen::Triplet<double>> entries;
        for (std::size_t e = 0; e < elements.size(); ++e) {
            Model::Nodes nodes;
            for (int a = 0; a < 6; ++a)
                nodes.col(a) = x[static_cast<std::size_t>(mesh.cells[e][a])];
            const Model::Vec f = elements[e].sofaForce(nodes);
            const Mat3 q = elements[e].rotation(nodes);
            for (int a = 0; a < 6; ++a) {
                const int pa = mesh.cells[e][a];
                residual.segment<3>(3 * pa) += f.segment<3>(3 * a);
                for (int b = 0; b < 6; ++b) {
                    const Mat3 block = q * elements[e].stiffness().block<3, 3>(3 * a, 3 * b) * q.transpose();
                    for (int r = 0; r < 3; ++r)
                        for (int c = 0; c < 3; ++c)
                            entries.emplace_back(3 * pa + r, 3 * mesh.cells[e][b] + c, block(r, c));
                }
            }
        }
        for (int p = 0; p < n; ++p)
            if (mesh.points[static_cast<std::size_t>(p)].x() == 0)
                for (int r = 0; r < 3; ++r) {
                    residual[3 * p + r] = 0;
                    entries.emplace_back(3 * p + r, 3 * p + r, 1.0); // decoupled below
                }
        if (residual.cwiseAbs().maxCoeff() < 1e-10 * load)
            break;
        Eigen::SparseMatrix<double> k(3 * n, 3 * n);
        k.setFromTriplets(entries.begin(), entries.end());
        k.prune([&](int row, int col, double) {
            const bool fixedRow = mesh.points[static_cast<std::size_t>(row / 3)].x() == 0;
            const bool fixedCol = mesh.points[static_cast<std::size_t>(col / 3)].x() == 0;
            return (!fixedRow && !fixedCol) || row == col;
        });
        for (int p = 0; p < n; ++p)
            if (mesh.points[static_cast<std::size_t>(p)].x() == 0)
                for (int r = 0; r < 3; ++r)
                    k.coeffRef(3 * p + r, 3 * p + r) = 1;
        const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(k);
        const Eigen::VectorXd dx = solver.solve(residual);
        for (int p = 0; p < n; ++p)
            x[static_cast<std::size_t>(p)] += dx.segment<3>(3 * p);
        if (dx.cwiseAbs().maxCoeff() < 1e-14 * length)
            break;
    }
    return x;
}

TEST(ElementFEMSofaStatics, PrismEquilibriumAgainstSofasForceModel) {
    const test::ElementMesh mesh =
        test::elementMesh("Prism", test::hexBox(cellsX, cellsYZ, cellsYZ, Vec3(length, side, side)));
    for (bool affine : {false, true})
        for (const double load : {smallLoad, 200 * smallLoad, 2000 * smallLoad}) {
            const std::vector<Vec3> ours = flexgraphEquilibrium(mesh, load, affine);
            int iterations = 0;
            const std::vector<Vec3> sofa = sofaEquilibrium(mesh, load, affine, ours, iterations);
            double largest = 0, difference = 0;
            for (std::size_t p = 0; p < sofa.size(); ++p) {
                largest = std::max(largest, (sofa[p] - mesh.points[p]).norm());
                difference = std::max(difference, (sofa[p] - ours[p]).norm());
            }
            std::printf("%s fit, P = %g N: max |u| %.4e m, max |x - x_SOFA| / max |u| = %.3e (SOFA model: %d "
                        "iterations)\n",
                        affine ? "affine" : "rigid", load, largest, difference / largest, iterations);
            EXPECT_LT(iterations, 200) << load;
            // The force difference is quadratic in u, so the equilibria differ relatively by O(|u| / L).
            EXPECT_LT(difference / largest, 0.1 * largest / length + 1e-8) << load;
        }
}

} // namespace
} // namespace flexgraph
