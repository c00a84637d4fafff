// PlaneForceField (SOFA's penalty half-space):
//  - the finite-difference harness on the quadratic, capped (maxForce),
//    bilateral and localRange variants, with tilted normals;
//  - a point mass rests on the plane sunk by m g / k (statics);
//  - SOFA's force k r n - c r v: one explicit step gives the acceleration
//    (k r n - c r v) / m + g exactly, the damping matrix is c r I.

#include <cmath>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/io/ResultReporter.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

TEST(PlaneForceField, DerivativesMatchFiniteDifferences) {
    // Signed distances keep >= 0.1 from the switches (s = 0, k r = maxForce)
    // under the 0.02 perturbation.
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0.4  0 1 1  0.5 0.5 -0.3"/>
  <UniformMass vertexMass="0.1"/>
  <PlaneForceField name="capped" normal="0 0 2" d="0.5" stiffness="100" maxForce="20" damping="0"/>
  <PlaneForceField name="bilateral" normal="1 1 1" d="0.3" stiffness="50" bilateral="1" damping="3"/>
  <PlaneForceField name="range" normal="0 1 0" d="0.5" stiffness="70" localRange="1 2"/>
</Node>)");
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    ASSERT_EQ(system.forceFields.size(), 4u);
    for (unsigned seed = 1; seed <= 3; ++seed) {
        const Configuration qp = testing::perturbed(system, q, 0.02, seed);
        for (const ForceField* ff : system.forceFields) {
            const testing::DerivativeCheck r = testing::checkForceField(*ff, system, qp);
            EXPECT_TRUE(r.passed) << ff->path() << " seed " << seed << ": force error " << r.forceError
                                  << ", stiffness error " << r.stiffnessError << "; worst " << r.worst;
        }
    }
    // The closed forms at q: the capped plane's energy (p0 and p3 capped, p1 quadratic).
    const ForceField& capped = test::componentAt<ForceField>(*sim, "/capped");
    const double tail = 20 * 0.5 - 0.5 * 20 * 20 / 100.0, tail3 = 20 * 0.8 - 0.5 * 20 * 20 / 100.0;
    EXPECT_NEAR(capped.energy(q), tail + 0.5 * 100 * 0.1 * 0.1 + tail3, 1e-12);
    // localRange "1 2": point 1 (0.5 below y = 0.5) acts, point 0 (also below) does not.
    const ForceField& range = test::componentAt<ForceField>(*sim, "/range");
    EXPECT_NEAR(range.energy(q), 0.5 * 70 * 0.5 * 0.5, 1e-12);
}

TEST(PlaneForceField, PointMassRestsSunkByWeightOverStiffness) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 -9.81 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 -0.15 0  0.3 -0.11 0"/>
  <UniformMass vertexMass="0.1"/>
  <PartialFixedProjectiveConstraint fixAll="1" fixedDirections="1 0 1"/>
  <PlaneForceField normal="0 1 0" d="-0.1" stiffness="500"/>
</Node>)");
    // Statics: the plane's stiffness holds y (the start is in contact), x and z are fixed.
    sim->step();
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    for (const Vec3& p : x)
        EXPECT_NEAR(p.y(), -0.1 - 0.1 * 9.81 / 500, 1e-12);
    // The reported plane force carries both weights.
    const auto& plane = test::componentAt<ResultReporter>(*sim, "/PlaneForceField");
    const nlohmann::ordered_json r = plane.result();
    EXPECT_EQ(r["contacts"], 2);
    EXPECT_NEAR(r["normalForce"].get<double>(), 2 * 0.1 * 9.81, 1e-10);
}

TEST(PlaneForceField, DampingIsSofasPenetrationScaledViscosity) {
    const double k = 1000, c = 20, m = 0.5, r = 0.01, h = 1e-3;
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 -9.81 0" dt="0.001">
  <EulerExplicitSolver/>
  <MechanicalObject name="dofs" position="0 -0.01 0  0 1 0" velocity="0.3 -2 0.1  0.3 -2 0.1"/>
  <UniformMass vertexMass="0.5"/>
  <PlaneForceField normal="0 1 0" d="0" stiffness="1000" damping="20"/>
</Node>)");
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    DenseAccumulator damping(system.dofCount());
    system.addDamping(q, damping, 1.0);
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, 6);
    expected.topLeftCorner<3, 3>() = c * r * Mat3::Identity(); // the point above the plane has none
    EXPECT_LT((damping.matrix - expected).norm(), 1e-12);

    sim->step();
    const auto& dofs = test::componentAt<MechanicalObject3>(*sim, "/dofs");
    const Vec3 v0(0.3, -2, 0.1);
    const Vec3 a = (k * r * Vec3::UnitY() - c * r * v0) / m + Vec3(0, -9.81, 0);
    EXPECT_LT((dofs.d_velocity.value()[0] - (v0 + h * a)).norm(), 1e-12);
    EXPECT_LT((dofs.d_velocity.value()[1] - (v0 + h * Vec3(0, -9.81, 0))).norm(), 1e-12);
}

} // namespace
} // namespace flexgraph
