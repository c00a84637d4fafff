// DiagonalMass: the total mass is the density times the mesh volume (or the
// totalMass given, or the sum of vertexMass), its matrix equals
// MeshMatrixMass with lumping, a 1-D chain weighs density x length, gravity
// passes the derivative harness, a free mesh falls at exactly g, a free
// elastic body keeps its momentum, and hexahedra give an eighth of their
// volume (the trilinear element's, a frustum's in closed form) to each corner.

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

std::string torus(const std::string& mass, const std::string& gravity = "0 0 -9.81") {
    return R"(<Node name="root" gravity=")" + gravity + R"(" dt="0.01">
  <EulerImplicitSolver rayleighMass="0" rayleighStiffness="0"/>
  <SparseLDLSolver/>
  <TorusMeshGenerator name="torus" radius="0.02605" crossSectionRadius="0.00155" nbSlices="16" nbCircleNodes="6"/>
  <MeshTopology name="mesh" position="@torus.position" tetrahedra="@torus.tetrahedra"/>
  <MechanicalObject name="dofs" position="@torus.position"/>
  )" + mass +
           "\n</Node>";
}

Eigen::MatrixXd massMatrix(Simulation& sim) {
    return test::denseMassMatrix(test::firstSystem(sim));
}

double meshVolume(Simulation& sim) {
    const auto& x = test::componentAt<MechanicalObject3>(sim, "/dofs").d_position.value();
    std::istringstream t(test::findByPath(sim.root(), "/root/torus")->findField("tetrahedra")->text());
    double v = 0;
    for (int a, b, c, d; t >> a >> b >> c >> d;)
        v += (x[b] - x[a]).dot((x[c] - x[a]).cross(x[d] - x[a])) / 6;
    return v;
}

TEST(DiagonalMass, TotalMassAndLumpedMeshMatrixMass) {
    auto sim = test::makeSimulation(torus(R"(<DiagonalMass name="mass" massDensity="1150"/>)"));
    const Eigen::MatrixXd m = massMatrix(*sim);
    const double volume = meshVolume(*sim);
    EXPECT_NEAR(test::totalMass(m), 1150 * volume, 1e-15);
    // Diagonal.
    EXPECT_EQ((m - Eigen::MatrixXd(m.diagonal().asDiagonal())).norm(), 0.0);
    auto lumped = test::makeSimulation(torus(R"(<MeshMatrixMass name="mass" massDensity="1150" lumping="true"/>)"));
    const Eigen::MatrixXd ml = massMatrix(*lumped);
    EXPECT_LT((m - ml).cwiseAbs().maxCoeff(), 1e-18);
    std::printf("torus: DiagonalMass total %.12g kg = 1150 x %.12g m^3; max |M - lumped MeshMatrixMass| = %.3g\n",
                test::totalMass(m), volume, (m - ml).cwiseAbs().maxCoeff());

    auto byTotal = test::makeSimulation(torus(R"(<DiagonalMass name="mass" totalMass="0.002"/>)"));
    EXPECT_NEAR(test::totalMass(massMatrix(*byTotal)), 0.002, 1e-15);

    // Kinetic energy is 1/2 v^T M v.
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    std::mt19937 random(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < v.size(); ++i)
        v[i] = u(random);
    EXPECT_NEAR(system.kineticEnergy(q, v), 0.5 * v.dot(m * v), 1e-14 * v.dot(m * v));
}

TEST(DiagonalMass, VertexMassTrianglesAndEdges) {
    auto given = test::makeSimulation(R"(<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  3 0 0"/>
  <DiagonalMass vertexMass="1 2 4"/>
</Node>)");
    const Eigen::MatrixXd mg = massMatrix(*given);
    EXPECT_EQ(mg(0, 0), 1.0);
    EXPECT_EQ(mg(4, 4), 2.0);
    EXPECT_EQ(mg(8, 8), 4.0);
    // A chain of edges: 0.5 kg/m over 3 m; the middle point carries half of each edge.
    auto chain = test::makeSimulation(R"(<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  3 0 0" edges="0 1  1 2"/>
  <MechanicalObject name="dofs"/>
  <DiagonalMass massDensity="0.5"/>
</Node>)");
    const Eigen::MatrixXd mc = massMatrix(*chain);
    EXPECT_NEAR(test::totalMass(mc), 1.5, 1e-15);
    EXPECT_NEAR(mc(3, 3), 0.25 + 0.5, 1e-15);
    // A flat grid (a cloth): 2 x 1.5 m at 0.2 kg/m^2; the centre node carries a third of its 6 triangles.
    auto cloth = test::makeSimulation(R"(<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="3 1 3" min="0 0 0" max="2 0 1.5"/>
  <MechanicalObject name="dofs"/>
  <DiagonalMass massDensity="0.2"/>
</Node>)");
    const Eigen::MatrixXd mt = massMatrix(*cloth);
    EXPECT_NEAR(test::totalMass(mt), 0.2 * 3, 1e-15);
    EXPECT_NEAR(mt(3 * 4, 3 * 4), 0.2 * 6 * (0.5 * 1 * 0.75) / 3, 1e-15);
}

TEST(DiagonalMass, HexahedraGiveAnEighthOfTheirVolumeToEachCorner) {
    // A 3 x 3 x 3-node grid of 2 x 2 x 2 cells of 1 x 0.5 x 1.5 m at 10 kg/m^3.
    auto grid = test::makeSimulation(R"(<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="3 3 3" min="0 0 0" max="2 1 3"/>
  <MechanicalObject name="dofs"/>
  <DiagonalMass massDensity="10"/>
</Node>)");
    const Eigen::MatrixXd m = massMatrix(*grid);
    const double cell = 10 * 1 * 0.5 * 1.5;
    EXPECT_NEAR(test::totalMass(m), 8 * cell, 1e-13);
    EXPECT_NEAR(m(0, 0), cell / 8, 1e-15);       // a corner of the grid: one cell
    EXPECT_NEAR(m(3 * 13, 3 * 13), cell, 1e-14); // the centre node: eight cells
    // A square frustum (sides 2 and 1 m, height 1.5 m): V = h (a^2 + a b + b^2) / 3.
    auto frustum = test::makeSimulation(R"(<Node name="root">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" hexahedra="0 1 2 3 4 5 6 7"
                position="-1 -1 0  1 -1 0  1 1 0  -1 1 0  -0.5 -0.5 1.5  0.5 -0.5 1.5  0.5 0.5 1.5  -0.5 0.5 1.5"/>
  <MechanicalObject name="dofs"/>
  <DiagonalMass massDensity="3"/>
</Node>)");
    const Eigen::MatrixXd mf = massMatrix(*frustum);
    const double volume = 1.5 * (4 + 2 + 1) / 3.0;
    EXPECT_NEAR(test::totalMass(mf), 3 * volume, 1e-13);
    EXPECT_NEAR(mf(0, 0), 3 * volume / 8, 1e-14); // SOFA's equal split, not the row sums
}

TEST(DiagonalMass, GravityPassesTheDerivativeHarness) {
    auto sim = test::makeSimulation(torus(R"(<DiagonalMass name="mass" massDensity="1150"/>)"));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q0;
    DofVector v;
    system.gather(q0, v);
    const testing::DerivativeCheck c =
        testing::checkForceField(*system.masses.front(), system, testing::perturbed(system, q0, 1e-3, 5));
    EXPECT_TRUE(c.passed) << c.worst;
    // E = -sum m g . x at q0.
    const Eigen::MatrixXd m = massMatrix(*sim);
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    double expected = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        expected += m(3 * i, 3 * i) * 9.81 * x[i].z();
    EXPECT_NEAR(system.masses.front()->energy(q0), expected, 1e-15 + 1e-12 * std::abs(expected));
}

TEST(DiagonalMass, AFreeMeshFallsAtG) {
    auto sim = test::makeSimulation(torus(R"(<DiagonalMass name="mass" massDensity="1150"/>)"));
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

TEST(DiagonalMass, AFreeElasticBodyKeepsItsMomentum) {
    // No gravity; the ring starts stretched 10% along x (rest: the generated
    // ring) and drifting: it vibrates, and its internal forces sum to zero.
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0" dt="0.001">
  <EulerImplicitSolver rayleighMass="0" rayleighStiffness="0"/>
  <SparseLDLSolver/>
  <TorusMeshGenerator name="torus" radius="0.02605" crossSectionRadius="0.00155" nbSlices="16" nbCircleNodes="6"/>
  <MeshTopology name="mesh" tetrahedra="@torus.tetrahedra"/>
  <MechanicalObject name="dofs" position="@torus.position" rest_position="@torus.position" scale3d="1.1 1 1"
                    velocity="0.1 0.02 -0.05"/>
  <DiagonalMass name="mass" massDensity="1150" computeMassOnRest="true"/>
  <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet="1e5 1e6"/>
</Node>)");
    auto& dofs = test::componentAt<MechanicalObject3>(*sim, "/dofs");
    const Eigen::MatrixXd m = massMatrix(*sim);
    const auto momentum = [&]() {
        Vec3 p = Vec3::Zero();
        const auto& vel = dofs.d_velocity.value();
        for (std::size_t i = 0; i < vel.size(); ++i)
            p += m(3 * i, 3 * i) * vel[i];
        return p;
    };
    const std::vector<Vec3> start = dofs.d_position.value();
    const Vec3 p0 = momentum();
    for (int step = 0; step < 10; ++step)
        sim->step();
    const Vec3 p1 = momentum();
    EXPECT_LT((p1 - p0).norm(), 1e-9 * p0.norm()) << p0.transpose() << " -> " << p1.transpose();
    // It did vibrate: the points moved relative to the drift.
    double relative = 0;
    for (std::size_t i = 0; i < start.size(); ++i)
        relative = std::max(relative, (dofs.d_position.value()[i] - start[i] - 0.01 * Vec3(0.1, 0.02, -0.05)).norm());
    EXPECT_GT(relative, 1e-5);
    std::printf("momentum |p| %.12g -> %.12g kg m/s over 10 steps (|dp| %.3g); largest vibration %.3g m\n", p0.norm(),
                p1.norm(), (p1 - p0).norm(), relative);
}

} // namespace
} // namespace flexgraph
