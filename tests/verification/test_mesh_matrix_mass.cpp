// MeshMatrixMass on the paper's tetrahedral torus: the total mass is the
// density times the mesh volume (or the totalMass given), the kinetic energy
// is 1/2 v^T M v of its own matrix, consistent and lumped matrices weigh the
// same, gravity passes the derivative harness, and a falling mesh accelerates
// at exactly g under backward Euler; on triangles and hexahedra the matrix
// is the closed form (rho A / 12 (1 + delta_ij); a box's rho V / 216 (A (x) A
// (x) A)) and weighs rho times the area or volume.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/DenseMass.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

std::string torus(const std::string& massAttributes) {
    return R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <EulerImplicitSolver rayleighMass="0" rayleighStiffness="0"/>
  <SparseLDLSolver/>
  <TorusMeshGenerator name="torus" radius="0.02605" crossSectionRadius="0.00155" nbSlices="16" nbCircleNodes="6"/>
  <MeshTopology name="mesh" position="@torus.position" tetrahedra="@torus.tetrahedra"/>
  <MechanicalObject name="dofs" position="@torus.position"/>
  <MeshMatrixMass name="mass" )" +
           massAttributes + R"(/>
</Node>)";
}

double meshVolume(Simulation& sim) {
    const auto& x = test::componentAt<MechanicalObject3>(sim, "/dofs").d_position.value();
    std::istringstream t(test::findByPath(sim.root(), "/root/torus")->findField("tetrahedra")->text());
    double v = 0;
    for (int a, b, c, d; t >> a >> b >> c >> d;)
        v += (x[b] - x[a]).dot((x[c] - x[a]).cross(x[d] - x[a])) / 6;
    return v;
}

Eigen::MatrixXd massMatrix(Simulation& sim) {
    MechanicalSystem& system = test::firstSystem(sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    DenseAccumulator m(system.dofCount());
    system.addMassMatrix(q, m, 1.0);
    return m.matrix;
}

TEST(MeshMatrixMass, TotalMassAndKineticEnergyOfBothForms) {
    for (const std::string lumping : {"false", "true"}) {
        SCOPED_TRACE("lumping " + lumping);
        auto sim = test::makeSimulation(torus("massDensity=\"1150\" lumping=\"" + lumping + "\""));
        const Eigen::MatrixXd m = massMatrix(*sim);
        const int n = static_cast<int>(m.rows());
        // The x-x entries of M sum to the total mass.
        double total = 0;
        for (int i = 0; i < n; i += 3)
            for (int j = 0; j < n; j += 3)
                total += m(i, j);
        EXPECT_NEAR(total, 1150 * meshVolume(*sim), 1e-15);
        EXPECT_LT((m - m.transpose()).norm(), 1e-18);

        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration q;
        DofVector v;
        system.gather(q, v);
        std::mt19937 random(3);
        std::uniform_real_distribution<double> u(-1, 1);
        for (int i = 0; i < n; ++i)
            v[i] = u(random);
        EXPECT_NEAR(system.kineticEnergy(q, v), 0.5 * v.dot(m * v), 1e-12 * v.dot(m * v));
    }
    auto sim = test::makeSimulation(torus("totalMass=\"0.002\""));
    const Eigen::MatrixXd m = massMatrix(*sim);
    double total = 0;
    for (int i = 0; i < m.rows(); i += 3)
        for (int j = 0; j < m.rows(); j += 3)
            total += m(i, j);
    EXPECT_NEAR(total, 0.002, 1e-15);
}

double kineticEnergyError(Simulation& sim, const Eigen::MatrixXd& m) {
    MechanicalSystem& system = test::firstSystem(sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    v = DofVector::LinSpaced(v.size(), -1, 2);
    return std::abs(system.kineticEnergy(q, v) - 0.5 * v.dot(m * v)) / (0.5 * v.dot(m * v));
}

TEST(MeshMatrixMass, TrianglesAndHexahedraHaveTheirClosedForms) {
    // One triangle of area 1.5 m^2 at 2 kg/m^2: M_ii = rho A / 6, M_ij = rho A / 12.
    auto triangle = test::makeSimulation(R"(<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  3 0 0  0 1 0" triangles="0 1 2"/>
  <MechanicalObject name="dofs"/>
  <MeshMatrixMass massDensity="2"/>
</Node>)");
    const Eigen::MatrixXd mt = massMatrix(*triangle);
    EXPECT_NEAR(mt(0, 0), 2 * 1.5 / 6, 1e-15);
    EXPECT_NEAR(mt(0, 3), 2 * 1.5 / 12, 1e-15);
    EXPECT_NEAR(mt(4, 7), 2 * 1.5 / 12, 1e-15);
    EXPECT_EQ(mt(0, 1), 0.0); // x does not couple with y
    EXPECT_LT(kineticEnergyError(*triangle, mt), 1e-14);

    // A flat grid of 2 x 1.5 m with totalMass 3 kg: the matrix weighs 3 kg.
    auto cloth = test::makeSimulation(R"(<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="3 1 3" min="0 0 0" max="2 0 1.5"/>
  <MechanicalObject name="dofs"/>
  <MeshMatrixMass totalMass="3"/>
</Node>)");
    EXPECT_NEAR(test::totalMass(massMatrix(*cloth)), 3, 1e-14);

    // One 2 x 1 x 0.5 m box at 8 kg/m^3: rho V / 27 on the diagonal, the
    // corner farthest away rho V / 216, and rho V in all.
    auto box = test::makeSimulation(R"(<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="2 2 2" min="0 0 0" max="2 1 0.5"/>
  <MechanicalObject name="dofs"/>
  <MeshMatrixMass massDensity="8"/>
</Node>)");
    const Eigen::MatrixXd mb = massMatrix(*box);
    const double mass = 8 * 2 * 1 * 0.5;
    EXPECT_NEAR(test::totalMass(mb), mass, 1e-14);
    for (int a = 0; a < 8; ++a)
        EXPECT_NEAR(mb(3 * a, 3 * a), mass / 27, 1e-15) << a;
    EXPECT_NEAR(mb(0, 3 * 7), mass / 216, 1e-15); // corners 0 and 7 of the grid are opposite
    EXPECT_LT(kineticEnergyError(*box, mb), 1e-14);
}

TEST(MeshMatrixMass, GravityPassesTheDerivativeHarness) {
    auto sim = test::makeSimulation(torus("massDensity=\"1150\""));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q0;
    DofVector v;
    system.gather(q0, v);
    const testing::DerivativeCheck c =
        testing::checkForceField(*system.masses.front(), system, testing::perturbed(system, q0, 1e-3, 5));
    EXPECT_TRUE(c.passed) << c.worst;
}

TEST(MeshMatrixMass, AFreeMeshFallsAtG) {
    auto sim = test::makeSimulation(torus("massDensity=\"1150\""));
    const std::vector<Vec3> start = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    double z = 0, vz = 0;
    for (int step = 0; step < 20; ++step) {
        sim->step();
        vz -= 9.81 * 0.01; // backward Euler: v1 = v0 + h g, x1 = x0 + h v1
        z += 0.01 * vz;
    }
    const auto& now = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    for (std::size_t i = 0; i < now.size(); ++i)
        EXPECT_LT((now[i] - start[i] - Vec3(0, 0, z)).norm(), 1e-12) << "point " << i;
}

} // namespace
} // namespace flexgraph
