// SOFA's element-FEM API in statics and as a mass:
// * a cantilever of LinearSmallStrainFEMForceField hexahedra, and of prisms
//   made SOFA's way (RegularGridTopology + Hexa2PrismTopologicalMapping),
//   under a tip load, against Timoshenko's beam theory at small load (the bar
//   and load of test_hexahedron_cantilever.cpp); the hexahedra against
//   HexahedronFEMForceField small (the same element: to the solver's tolerance);
// * CorotationalFEMForceField agrees with LinearSmallStrain at small load,
//   and converges in few Newton iterations at a large one;
// * FEMMass: total mass rho V on distorted meshes of every kind, the mass
//   and first moment of a linearly varying NodalMassDensity (exact
//   integrals), kinetic energy 1/2 v^T M v, gravity's potential through the
//   finite-difference harness, and the density found in an ancestor node.

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "components/topology/MeshTopology.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/CantileverBar.h"
#include "support/ElementMeshes.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

using test::cantilever::inertia;
using test::cantilever::length;
using test::cantilever::poissonRatio;
using test::cantilever::Result;
using test::cantilever::side;
using test::cantilever::smallLoad;
using test::cantilever::timoshenko;
using test::cantilever::youngModulus;

/// `forceField` is the tag and its attributes; `prisms` splits the grid's cells with Hexa2PrismTopologicalMapping.
Result solve(int cellsX, int cellsYZ, const std::string& forceField, bool prisms, double load) {
    const std::string split =
        prisms ? R"(<MeshTopology name="prisms"/> <Hexa2PrismTopologicalMapping input="@../grid" output="@prisms"/>)"
               : "";
    return test::cantilever::solve(cellsX, cellsYZ,
                                   "<Node name=\"elements\">\n    " + split + "\n    <" + forceField +
                                       R"( youngModulus="1e7" poissonRatio="0.3"/>
  </Node>)",
                                   load);
}

TEST(ElementFEMCantilever, SmallLoadConvergesToTimoshenko) {
    const double reference = timoshenko(smallLoad);
    std::printf("Timoshenko tip deflection %.6e m\n", reference);
    double previousHex = 1, previousPrism = 1;
    for (const auto& [cellsX, cellsYZ] : {std::pair{10, 1}, std::pair{20, 2}, std::pair{40, 4}, std::pair{80, 8}}) {
        const Result hex =
            solve(cellsX, cellsYZ, "LinearSmallStrainFEMForceField template=\"Vec3,Hexahedron\"", false, smallLoad);
        const Result prism =
            solve(cellsX, cellsYZ, "LinearSmallStrainFEMForceField template=\"Vec3,Prism\"", true, smallLoad);
        const double hexError = std::abs(hex.tipDeflection / reference - 1);
        const double prismError = std::abs(prism.tipDeflection / reference - 1);
        std::printf("%d x %d x %d cells: hexahedra %.6e m (error %.3f %%, %ld Newton iterations), prisms %.6e m "
                    "(error %.3f %%, %ld)\n",
                    cellsX, cellsYZ, cellsYZ, hex.tipDeflection, 100 * hexError, hex.newtonIterations,
                    prism.tipDeflection, 100 * prismError, prism.newtonIterations);
        EXPECT_LT(hexError, previousHex);
        EXPECT_LT(prismError, previousPrism);
        previousHex = hexError, previousPrism = prismError;
        if (cellsX <= 20) { // the same element as HexahedronFEMForceField small
            const Result sofaHex = solve(cellsX, cellsYZ, "HexahedronFEMForceField method=\"small\"", false, smallLoad);
            EXPECT_NEAR(hex.tipDeflection / sofaHex.tipDeflection, 1, 1e-9); // the solver's tolerance
        }
    }
    EXPECT_LT(previousHex, 0.02);
    EXPECT_LT(previousPrism, 0.02);
}

TEST(ElementFEMCantilever, CorotationalAgreesWithLinearAtSmallLoad) {
    for (const char* method : {"polar", "polar_affine"}) {
        const std::string attributes = std::string("rotationMethod=\"") + method + "\"";
        const Result linear = solve(20, 2, "LinearSmallStrainFEMForceField template=\"Vec3,Prism\"", true, smallLoad);
        const Result corotated =
            solve(20, 2, "CorotationalFEMForceField template=\"Vec3,Prism\" " + attributes, true, smallLoad);
        std::printf("%s prisms 20 x 2 x 2: corotational %.8e m, linear %.8e m (ratio - 1 = %.2e)\n", method,
                    corotated.tipDeflection, linear.tipDeflection, corotated.tipDeflection / linear.tipDeflection - 1);
        EXPECT_NEAR(corotated.tipDeflection / linear.tipDeflection, 1, 1e-4);
    }
}

TEST(ElementFEMCantilever, LargeDeflectionNewtonIterations) {
    const double load = 2000 * smallLoad;
    for (const char* kind : {"Prism", "Hexahedron"}) {
        const Result r = solve(20, 2, std::string("CorotationalFEMForceField template=\"Vec3,") + kind + "\"",
                               std::string(kind) == "Prism", load);
        std::printf("%s, 20 x 2 x 2 cells, P = %g N: tip deflection %.5f m (linear theory %.5f m), %ld Newton "
                    "iterations\n",
                    kind, load, r.tipDeflection, timoshenko(load), r.newtonIterations);
        EXPECT_LT(r.newtonIterations, 20) << kind;
        EXPECT_GT(r.tipDeflection, 0.1 * length);
        EXPECT_LT(r.tipDeflection, timoshenko(load)); // rotating the tip shortens its lever arm
    }
}

std::string massScene(const test::ElementMesh& mesh, const std::string& density, bool densityInParent = false) {
    const std::string densityTag = "<NodalMassDensity name=\"rho\" property=\"" + density + "\"/>";
    return R"(<Node name="root" gravity="0.5 -9.81 1.5">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  )" + (densityInParent ? densityTag : "") +
           R"(
  <Node name="body">
    )" + mesh.topologyText() +
           R"(
    <MechanicalObject name="dofs" position="@mesh.position"/>
    )" + (densityInParent ? "" : densityTag) +
           R"(
    <FEMMass name="mass" template="Vec3,)" +
           mesh.kind + R"("/>
  </Node>
</Node>)";
}

/// 1^T M 1 / 3 (the total mass) and 1^T M X (the first moment, per axis).
void moments(MechanicalSystem& system, const Mass& mass, double& total, Vec3& first) {
    Configuration q;
    system.restConfiguration(q);
    DenseAccumulator m(system.dofCount());
    mass.addMassMatrix(q, m, 1.0);
    total = 0, first.setZero();
    const int n = system.dofCount() / 3;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
            for (int k = 0; k < 3; ++k) {
                total += m.matrix(3 * a + k, 3 * b + k) / 3;
                first[k] += m.matrix(3 * a + k, 3 * b + k) * q.q[3 * b + k];
            }
}

TEST(ElementFEMMass, TotalMassIsRhoVOnDistortedMeshes) {
    const Vec3 size(0.04, 0.03, 0.035);
    const test::HexBox box = test::hexBox(2, 2, 2, size, 0.15);
    for (const char* kind : {"Tetrahedron", "Pyramid", "Prism", "Hexahedron"}) {
        auto sim = test::makeSimulation(massScene(test::elementMesh(kind, box), "1100"));
        MechanicalSystem& system = test::firstSystem(*sim);
        double total = 0;
        Vec3 first;
        moments(system, *system.masses.front(), total, first);
        const double expected = 1100 * size.prod();
        std::printf("%s: total mass %.15e kg, rho V %.15e kg\n", kind, total, expected);
        EXPECT_NEAR(total / expected, 1, 1e-12) << kind;
    }
}

TEST(ElementFEMMass, ConsistentMassIntegratesALinearDensityExactly) {
    const Vec3 size(0.04, 0.03, 0.035), slope(20, -15, 10); // rho = rho0 (1 + slope . X), 1/m
    const double rho0 = 1000;
    const test::HexBox box = test::hexBox(2, 2, 2, size, 0);
    for (const char* kind : {"Tetrahedron", "Pyramid", "Prism", "Hexahedron"}) {
        const test::ElementMesh mesh = test::elementMesh(kind, box);
        std::ostringstream density;
        density.precision(17);
        for (const Vec3& x : mesh.points)
            density << rho0 * (1 + slope.dot(x)) << ' ';
        auto sim = test::makeSimulation(massScene(mesh, density.str()));
        MechanicalSystem& system = test::firstSystem(*sim);
        double total = 0;
        Vec3 first;
        moments(system, *system.masses.front(), total, first);
        // Over the box [0, L]: integral rho = rho0 V (1 + slope . L/2); integral rho X_k =
        // rho0 V (L_k/2 + slope_k L_k^2/3 + sum_{j != k} slope_j L_j L_k / 4).
        const double volume = size.prod();
        const double expectedTotal = rho0 * volume * (1 + slope.dot(size / 2));
        Vec3 expectedFirst;
        for (int k = 0; k < 3; ++k) {
            double sum = size[k] / 2 + slope[k] * size[k] * size[k] / 3;
            for (int j = 0; j < 3; ++j)
                if (j != k)
                    sum += slope[j] * size[j] * size[k] / 4;
            expectedFirst[k] = rho0 * volume * sum;
        }
        std::printf("%s: mass %.12e (exact %.12e) kg, first moment error %.1e\n", kind, total, expectedTotal,
                    (first - expectedFirst).cwiseAbs().maxCoeff() / expectedFirst.cwiseAbs().maxCoeff());
        EXPECT_NEAR(total / expectedTotal, 1, 1e-12) << kind;
        EXPECT_LT((first - expectedFirst).cwiseAbs().maxCoeff(), 1e-12 * expectedFirst.cwiseAbs().maxCoeff()) << kind;
    }
}

TEST(ElementFEMMass, KineticEnergyGravityAndDensityInAnAncestor) {
    const test::HexBox box = test::hexBox(2, 1, 2, Vec3(0.04, 0.03, 0.035), 0.1);
    for (const char* kind : {"Pyramid", "Prism"}) {
        SCOPED_TRACE(kind);
        auto sim = test::makeSimulation(massScene(test::elementMesh(kind, box), "800", true));
        MechanicalSystem& system = test::firstSystem(*sim);
        const Mass& mass = *system.masses.front();
        Configuration q;
        system.restConfiguration(q);
        DenseAccumulator m(system.dofCount());
        mass.addMassMatrix(q, m, 1.0);
        DofVector v(system.dofCount());
        for (int i = 0; i < v.size(); ++i)
            v[i] = std::sin(1.3 * i + 0.2);
        EXPECT_NEAR(mass.kineticEnergy(q, v), 0.5 * v.dot(m.matrix * v), 1e-13 * v.dot(m.matrix * v));
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m.matrix).eigenvalues().minCoeff(), 0);
        // Gravity's potential: -g . sum_ab M_ab x_b, its force the gradient (the harness).
        const testing::DerivativeCheck r =
            testing::checkForceField(mass, system, testing::perturbed(system, q, 1e-3, 5), {.step = 1e-6});
        EXPECT_TRUE(r.passed) << r.forceError << " " << r.worst;
        DofVector f = DofVector::Zero(system.dofCount());
        mass.addForce(q, f);
        double total = 0;
        Vec3 first;
        moments(system, mass, total, first);
        Vec3 weight = Vec3::Zero();
        for (int i = 0; i < system.dofCount() / 3; ++i)
            weight += f.segment<3>(3 * i);
        EXPECT_LT((weight - total * Vec3(0.5, -9.81, 1.5)).norm(), 1e-12 * total * 9.81);
    }
}

// SOFA's split: c0 c5 c1 | c3 c6 c2 and c0 c4 c5 | c3 c7 c6, volumes summing to the cell's.
TEST(ElementFEMMass, Hexa2PrismSplitsEachCellIntoSofasTwoPrisms) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="3 2 2" min="0 0 0" max="0.2 0.1 0.05"/>
  <MechanicalObject name="dofs"/>
  <Node name="prisms">
    <MeshTopology name="mesh"/>
    <Hexa2PrismTopologicalMapping input="@../grid" output="@mesh"/>
    <NodalMassDensity property="1000"/>
    <FEMMass template="Vec3,Prism"/>
  </Node>
</Node>)");
    const auto& prisms = test::componentAt<MeshTopology>(*sim, "/prisms/mesh").prisms();
    ASSERT_EQ(prisms.size(), 4u);
    // Cell 0 of the grid: corners 0 1 4 3 (z = 0), 6 7 10 9 (z = 0.05).
    EXPECT_EQ(prisms[0], (Prism{0, 7, 1, 3, 10, 4}));
    EXPECT_EQ(prisms[1], (Prism{0, 6, 7, 3, 9, 10}));
    MechanicalSystem& system = test::firstSystem(*sim);
    double total = 0;
    Vec3 first;
    moments(system, *system.masses.front(), total, first);
    EXPECT_NEAR(total, 1000 * 0.2 * 0.1 * 0.05, 1e-15);
}

} // namespace
} // namespace flexgraph
