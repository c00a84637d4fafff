// HexahedronFEMForceFieldAndMass and HexahedralFEMForceFieldAndMass: the
// consistent mass of one hexahedron against its closed form, the mass of a
// grid against density times volume, the kinetic energy 1/2 v^T M v of both
// forms, the finite-difference harness on the elastic part and on the weight,
// no elastic energy or force under rigid motions, the load kinds the static
// solver scales, and a free fall against g t^2 / 2 with backward Euler's
// known error g h t / 2.

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "components/fem/HexahedronMass.h"
#include "components/state/MechanicalObject.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/AllocationCounter.h"
#include "support/DenseMass.h"
#include "support/HexBox.h"
#include "support/MappedConfiguration.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

using fem::hex::Mat8;
using fem::hex::Nodes;

constexpr double density = 1100; // kg/m^3

/// rho V / 216 (A (x) A (x) A), A = [[2, 1], [1, 2]]: entry (a, b) has a
/// factor 2 for each axis where corners a and b agree, 1 where they differ.
Mat8 closedFormMass(double volume) {
    Mat8 m;
    for (int a = 0; a < 8; ++a)
        for (int b = 0; b < 8; ++b)
            m(a, b) = density * volume / 216 *
                      (fem::hex::cornerSign(a).cwiseProduct(fem::hex::cornerSign(b)).array() + 3).prod() / 8;
    return m;
}

std::string gridScene(const std::string& tag, const std::string& attributes, const std::string& gravity = "0 0 -9.81") {
    return R"(<Node name="root" gravity=")" + gravity + R"(" dt="0.01">
  <EulerImplicitSolver rayleighMass="0" rayleighStiffness="0"/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="4 3 5" min="0 0 0" max="0.3 0.2 0.4"/>
  <MechanicalObject name="dofs"/>
  <)" + tag +
           R"( name="fem" youngModulus="2e5" poissonRatio="0.35" density="1100" )" + attributes + R"(/>
</Node>)";
}

std::string meshScene(const test::HexBox& mesh, const std::string& method) {
    return R"(<Node name="root" gravity="0.5 -2 -9.81">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")" +
           mesh.positionText() + R"(" hexahedra=")" + mesh.hexahedraText() + R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <HexahedronFEMForceFieldAndMass name="fem" method=")" +
           method + R"(" youngModulus="1e5" poissonRatio="0.3" density="1100"/>
</Node>)";
}

Eigen::MatrixXd massMatrix(MechanicalSystem& system) {
    return test::denseMassMatrix(system);
}
using test::totalMass;

using test::mapped;

TEST(HexahedronMass, OneHexahedronMatchesTheClosedForm) {
    Nodes box;
    for (int a = 0; a < 8; ++a)
        box.col(a) = (fem::hex::cornerSign(a) + Vec3::Ones()).cwiseProduct(Vec3(0.3, 0.5, 0.7)) / 2;
    const double volume = 0.3 * 0.5 * 0.7;
    const Mat8 exact = closedFormMass(volume);
    const double boxError = (fem::hex::consistentMass(box, density) - exact).cwiseAbs().maxCoeff() / exact.maxCoeff();
    // A parallelepiped (an affine image of the box) has the same closed form with its volume.
    Mat3 a;
    a << 1, 0.3, -0.2, 0.1, 0.9, 0.25, -0.15, 0.2, 1.1;
    const Nodes sheared = a * box;
    const Mat8 exactSheared = closedFormMass(volume * a.determinant());
    const double shearedError =
        (fem::hex::consistentMass(sheared, density) - exactSheared).cwiseAbs().maxCoeff() / exactSheared.maxCoeff();
    std::printf("consistent mass vs rho V/216 (A x A x A): box %.2e, parallelepiped %.2e\n", boxError, shearedError);
    EXPECT_LT(boxError, 1e-15);
    EXPECT_LT(shearedError, 1e-14);
    EXPECT_NEAR(exact(0, 0), density * volume / 27, 1e-15 * density * volume);
    EXPECT_NEAR(exact.row(3).sum(), density * volume / 8, 1e-15 * density * volume);
}

TEST(HexahedronFEMForceFieldAndMass, TheComponentAssemblesTheElementMass) {
    const test::HexBox mesh = test::hexBox(1, 1, 1, Vec3(0.3, 0.5, 0.7), 0);
    auto sim = test::makeSimulation(meshScene(mesh, "large"));
    const Eigen::MatrixXd m = massMatrix(test::firstSystem(*sim));
    const Mat8 exact = closedFormMass(0.3 * 0.5 * 0.7);
    double error = 0;
    for (int a = 0; a < 8; ++a)
        for (int b = 0; b < 8; ++b) {
            const Mat3 block = m.block<3, 3>(3 * mesh.hexahedra[0][a], 3 * mesh.hexahedra[0][b]);
            error = std::max(error, (block - exact(a, b) * Mat3::Identity()).cwiseAbs().maxCoeff());
        }
    EXPECT_LT(error, 1e-15 * exact.maxCoeff());
}

TEST(HexahedronFEMForceFieldAndMass, MassIsDensityTimesVolumeAndKineticEnergyIsHalfVMV) {
    for (const char* tag : {"HexahedronFEMForceFieldAndMass", "HexahedralFEMForceFieldAndMass"})
        for (const std::string lumped : {"false", "true"}) {
            SCOPED_TRACE(std::string(tag) + " lumped " + lumped);
            auto sim = test::makeSimulation(gridScene(tag, "lumpedMass=\"" + lumped + "\""));
            MechanicalSystem& system = test::firstSystem(*sim);
            const Eigen::MatrixXd m = massMatrix(system);
            const double expected = density * 0.3 * 0.2 * 0.4;
            EXPECT_NEAR(totalMass(m), expected, 1e-13 * expected);
            EXPECT_EQ((m - m.transpose()).cwiseAbs().maxCoeff(), 0.0);
            if (lumped == "true") {
                EXPECT_EQ((m - Eigen::MatrixXd(m.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 0.0);
            }
            Configuration q;
            DofVector v;
            system.gather(q, v);
            std::mt19937 random(7);
            std::uniform_real_distribution<double> u(-1, 1);
            for (int i = 0; i < v.size(); ++i)
                v[i] = u(random);
            EXPECT_NEAR(system.kineticEnergy(q, v), 0.5 * v.dot(m * v), 1e-13 * v.dot(m * v));
        }
}

TEST(HexahedronFEMForceFieldAndMass, ElasticityIsInternalAndTheWeightExternal) {
    auto sim = test::makeSimulation(gridScene("HexahedronFEMForceFieldAndMass", "method=\"polar\""));
    MechanicalSystem& system = test::firstSystem(*sim);
    ASSERT_EQ(system.forceFields.size(), 2u);
    ASSERT_EQ(system.masses.size(), 1u);
    const ForceField* elastic =
        system.forceFields[0] == system.masses[0] ? system.forceFields[1] : system.forceFields[0];
    EXPECT_EQ(system.masses[0]->loadKind(), ForceField::LoadKind::External);
    EXPECT_EQ(elastic->loadKind(), ForceField::LoadKind::Internal);
    EXPECT_EQ(elastic->path(), system.masses[0]->path());
    // The weight: E = -g . sum m_a x_a, total m g.
    DofVector f = DofVector::Zero(system.dofCount());
    Configuration q;
    DofVector v;
    system.gather(q, v);
    system.masses[0]->addForce(q, f);
    double fz = 0;
    for (int i = 2; i < f.size(); i += 3)
        fz += f[i];
    EXPECT_NEAR(fz, -9.81 * density * 0.3 * 0.2 * 0.4, 1e-12);
}

TEST(HexahedronFEMForceFieldAndMass, DerivativesMatchFiniteDifferences) {
    const test::HexBox distorted = test::hexBox(2, 2, 2, Vec3::Constant(0.03), 0.15);
    const Mat3 turn = Eigen::AngleAxisd(1.1, Vec3(0.3, -1, 0.4).normalized()).toRotationMatrix();
    for (const char* method : {"small", "large", "polar"}) {
        SCOPED_TRACE(method);
        auto sim = test::makeSimulation(meshScene(distorted, method));
        MechanicalSystem& system = test::firstSystem(*sim);
        const Configuration large = mapped(system, [&](const Vec3& x) -> Vec3 {
            return turn * Vec3(1.2 * x.x() + 0.15 * x.z(), 0.9 * x.y(), x.z() + 0.1 * x.x());
        });
        const Configuration q = testing::perturbed(system, large, 3e-4, 5);
        ASSERT_EQ(system.forceFields.size(), 2u);
        for (const ForceField* ff : system.forceFields) {
            const testing::DerivativeCheck r =
                testing::checkForceField(*ff, system, q, {.step = 1e-8, .tolerance = 1e-5});
            EXPECT_TRUE(r.passed) << "force " << r.forceError << ", stiffness " << r.stiffnessError << ", asymmetry "
                                  << r.symmetryError << ", combined " << r.combinedError << " at " << r.worst;
            std::printf("%s %s: force %.2e, stiffness %.2e\n", method, ff == system.masses[0] ? "weight" : "elastic",
                        r.forceError, r.stiffnessError);
        }
    }
}

TEST(HexahedronFEMForceFieldAndMass, RigidMotionsCarryNoElasticEnergyOrForce) {
    const Mat3 rotation = Eigen::AngleAxisd(2.1, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
    const Vec3 shift(0.4, -1.3, 2.2);
    for (const char* tag : {"HexahedronFEMForceFieldAndMass", "HexahedralFEMForceFieldAndMass"})
        for (const char* method : {"large", "polar"}) {
            SCOPED_TRACE(std::string(tag) + " " + method);
            auto sim = test::makeSimulation(gridScene(tag, std::string("method=\"") + method + "\""));
            MechanicalSystem& system = test::firstSystem(*sim);
            const ForceField& elastic = *system.forceFields[1];
            ASSERT_NE(&elastic, system.masses[0]);
            const Configuration stretched =
                mapped(system, [](const Vec3& x) -> Vec3 { return Vec3(1.01 * x.x(), x.y(), x.z()); });
            DofVector f = DofVector::Zero(system.dofCount());
            const double scaleEnergy = elastic.energyAndForce(stretched, f);
            const double scaleForce = f.cwiseAbs().maxCoeff();
            f.setZero();
            const double e =
                elastic.energyAndForce(mapped(system, [&](const Vec3& x) -> Vec3 { return rotation * x + shift; }), f);
            EXPECT_LT(std::abs(e), 1e-12 * scaleEnergy);
            EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-9 * scaleForce);
        }
}

/// Backward Euler under gravity alone: v_n = n h g, x_n = x_0 + h^2 g n (n + 1) / 2,
/// which is g t^2 / 2 + g h t / 2 at t = n h. The body is free and unstrained, so
/// every point follows it.
TEST(HexahedronFEMForceFieldAndMass, AFreeBodyFallsAsBackwardEulerPredicts) {
    for (const std::string lumped : {"false", "true"}) {
        SCOPED_TRACE("lumped " + lumped);
        auto sim = test::makeSimulation(gridScene("HexahedronFEMForceFieldAndMass", "lumpedMass=\"" + lumped + "\""));
        const std::vector<Vec3> start = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
        const int steps = 20;
        const double h = 0.01, g = 9.81, t = steps * h;
        for (int n = 0; n < steps; ++n)
            sim->step();
        const double euler = -g * h * h * steps * (steps + 1) / 2;
        const auto& now = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
        double worst = 0;
        for (std::size_t i = 0; i < now.size(); ++i)
            worst = std::max(worst, (now[i] - start[i] - Vec3(0, 0, euler)).norm());
        EXPECT_LT(worst, 1e-12);
        const double fall = now[0].z() - start[0].z();
        std::printf("lumped %s: fall %.15g m, -g t^2/2 = %.15g m, difference %.3e m (g h t / 2 = %.3e m), "
                    "worst point off backward Euler %.2e m\n",
                    lumped.c_str(), fall, -g * t * t / 2, fall + g * t * t / 2, g * h * t / 2, worst);
        EXPECT_NEAR(fall + g * t * t / 2, -g * h * t / 2, 1e-12);
    }
}

TEST(HexahedronFEMForceFieldAndMass, NoAllocationInATimeStep) {
    for (const std::string lumped : {"false", "true"}) {
        SCOPED_TRACE("lumped " + lumped);
        std::string text = gridScene("HexahedronFEMForceFieldAndMass", "lumpedMass=\"" + lumped + "\"");
        text.replace(text.find("<SparseLDLSolver/>"), 18,
                     "<CholmodSolver/><FixedProjectiveConstraint indices=\"0 1 2\"/>");
        auto sim = test::makeSimulation(text);
        EXPECT_EQ(test::allocationsDuringSteps(*sim, 10), 0);
    }
}

} // namespace
} // namespace flexgraph
