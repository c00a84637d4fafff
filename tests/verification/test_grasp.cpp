// GraspConstraint against references:
//  - a chain grasped by a fixed Vec3 hand is the chain fixed at that point
//    (closed form), and the grasp force is the chain's weight;
//  - with a Rigid3 hand held by springs, the eliminated system's gradient
//    P^T g and Hessian P^T H P + curvature match finite differences of the
//    energy of the reduced coordinates, and the reported grasp force and
//    moment balance the hand's springs;
//  - release and late closing: free fall follows backward Euler exactly.

#include <cmath>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/core/BaseData.h"
#include "framework/solvers/Objectives.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr int links = 6;
constexpr double mass = 0.2, stiffness = 300.0, restLength = 0.1, gravity = 9.81;

std::string springs(int first, int last) {
    std::ostringstream s;
    s << "<SpringForceField stiffness=\"" << stiffness << "\" damping=\"0\" lengths=\"" << restLength
      << "\" indices1=\"";
    for (int i = first; i < last; ++i)
        s << i << ' ';
    s << "\" indices2=\"";
    for (int i = first + 1; i <= last; ++i)
        s << i << ' ';
    s << "\"/>";
    return s.str();
}

/// Points 0..links of a vertical chain hanging from (x, 0, 0).
std::string verticalChain(double x = 0) {
    std::ostringstream s;
    for (int i = 0; i <= links; ++i)
        s << x << " 0 " << -i * restLength << "  ";
    return s.str();
}

Vec3 vec3Field(Simulation& sim, const std::string& path, const std::string& field) {
    std::istringstream in(test::findByPath(sim.root(), path)->findField(field)->text());
    Vec3 v;
    in >> v.x() >> v.y() >> v.z();
    return v;
}

TEST(Grasp, ChainHeldByAFixedHandMatchesTheClosedForm) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81">
  <NewtonRaphsonSolver name="newton" absoluteResidualStoppingThreshold="1e-12" relativeInitialStoppingThreshold="0"/>
  <StaticSolver newtonSolver="@newton"/>
  <SparseLDLSolver/>
  <Node name="hand">
    <MechanicalObject name="dofs" position="0.3 0.2 0.1"/>
    <FixedProjectiveConstraint indices="0"/>
  </Node>
  <Node name="chain">
    <MechanicalObject name="dofs" position=")" +
                                    verticalChain() + R"("/>
    <UniformMass vertexMass="0.2"/>
    )" + springs(0, links) + R"(
    <GraspConstraint name="grasp" indices="0" hand="@/hand/dofs"/>
  </Node>
</Node>)");
    sim->step();
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/chain/dofs").d_position.value();
    // The hand does not move, so point 0 stays where the grasp closed.
    double z = 0;
    for (int i = 1; i <= links; ++i) {
        z -= restLength + (links - i + 1) * mass * gravity / stiffness;
        EXPECT_NEAR(x[static_cast<std::size_t>(i)].z(), z, 1e-10) << "point " << i;
        EXPECT_NEAR(x[static_cast<std::size_t>(i)].x(), 0.0, 1e-12);
    }
    EXPECT_EQ(x[0], Vec3::Zero());
    const Vec3 force = vec3Field(*sim, "/chain/grasp", "reactionForce");
    EXPECT_NEAR(force.z(), (links + 1) * mass * gravity, 1e-9);
    EXPECT_NEAR(force.x(), 0.0, 1e-12);
}

/// A Vec3 chain hanging from two points of a Rigid3 hand frame, the hand held
/// near its start by translational and angular springs; the chain hangs 4 cm
/// off the hand's axis, so the hand tilts and sinks.
std::string rigidHandScene() {
    return R"(<Node name="root" gravity="0 0 -9.81">
  <NewtonRaphsonSolver name="newton" absoluteResidualStoppingThreshold="1e-11" relativeInitialStoppingThreshold="0"/>
  <StaticSolver newtonSolver="@newton"/>
  <SparseLDLSolver/>
  <Node name="hand">
    <MechanicalObject template="Rigid3d" name="dofs" position="0 0 0.05  0 0 0 1"/>
    <RestShapeSpringsForceField template="Rigid3d" stiffness="500" angularStiffness="2"/>
  </Node>
  <Node name="chain">
    <MechanicalObject name="dofs" position="-0.05 0 0  )" +
           verticalChain(0.04) + R"("/>
    <UniformMass vertexMass="0.2"/>
    )" + springs(1, links + 1) +
           R"(
    <SpringForceField spring="0 1 300 0 0.09"/>
    <GraspConstraint name="grasp" indices="0 1" hand="@/hand/dofs"/>
  </Node>
</Node>)";
}

TEST(Grasp, RigidHandEquilibriumBalancesTheHandSprings) {
    auto sim = test::makeSimulation(rigidHandScene());
    sim->step();
    EXPECT_LE(sim->statistics().newtonIterations, 12);
    const auto& hand = test::componentAt<MechanicalObjectRigid3>(*sim, "/hand/dofs").d_position.value()[0];
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/chain/dofs").d_position.value();
    // The grasped points keep their offsets (-0.05, 0, -0.05) and (0.04, 0, -0.05) in the hand frame.
    EXPECT_LT((x[0] - (hand.center + hand.orientation * Vec3(-0.05, 0, -0.05))).norm(), 1e-14);
    EXPECT_LT((x[1] - (hand.center + hand.orientation * Vec3(0.04, 0, -0.05))).norm(), 1e-14);
    const double tilt = 2 * std::acos(std::min(1.0, std::abs(hand.orientation.w())));
    EXPECT_GT(tilt, 0.01) << "the off-centre load must tilt the hand";

    // The hand is in equilibrium between its springs and the object.
    const Vec3 force = vec3Field(*sim, "/chain/grasp", "reactionForce");
    const Vec3 moment = vec3Field(*sim, "/chain/grasp", "reactionMoment");
    const Vec3 springForce = -500.0 * (hand.center - Vec3(0, 0, 0.05));
    const Eigen::AngleAxisd turn(hand.orientation);
    const Vec3 springMoment = -2.0 * turn.angle() * turn.axis();
    EXPECT_GT(moment.norm(), 0.01); // the off-axis chain turns the hand
    EXPECT_LT((force - springForce).norm(), 1e-8 * force.norm());
    EXPECT_LT((moment - springMoment).norm(), 1e-8 * moment.norm());
    EXPECT_NEAR(force.z(), (links + 2) * mass * gravity, 1e-8);
}

/// Dense lower-triangle matrix of an assembler, mirrored.
Eigen::MatrixXd dense(const SparseAssembler& a) {
    Eigen::MatrixXd m = Eigen::MatrixXd(a.matrix());
    return m.selfadjointView<Eigen::Lower>();
}

TEST(Grasp, EliminatedGradientAndHessianMatchFiniteDifferences) {
    auto sim = test::makeSimulation(rigidHandScene());
    MechanicalSystem& system = test::firstSystem(*sim);
    StaticObjective energy(system);
    Configuration q0, q;
    DofVector v;
    system.gather(q0, v);
    // A random configuration of the free DOFs, hand rotated by ~0.3 rad.
    std::mt19937 random(11);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    DofVector dx(system.dofCount());
    for (int i = 0; i < dx.size(); ++i)
        dx[i] = system.dofMap().isFree(i) ? u(random) * (i < 6 ? 1.0 : 0.1) : 0.0;
    system.retract(q0, dx, 1.0, q);
    system.enforceConstraints(q);

    const auto reducedGradient = [&](const Configuration& at) {
        DofVector g;
        energy.gradient(at, g);
        system.reduce(at, g);
        return g;
    };
    const auto moved = [&](int dof, double h) {
        DofVector e = DofVector::Zero(system.dofCount());
        e[dof] = h;
        Configuration out;
        system.retract(q, e, 1.0, out);
        system.enforceConstraints(out);
        return out;
    };
    const DofVector g = reducedGradient(q);
    DofVector full;
    energy.gradient(q, full);
    SparseAssembler hessian;
    hessian.configure(system.dofMap());
    system.linearizeConstraints(q);
    hessian.begin();
    energy.hessian(q, hessian);
    system.addMapStiffness(q, full, hessian);
    hessian.finish();
    const Eigen::MatrixXd k = dense(hessian);

    const double h = 1e-6;
    Eigen::MatrixXd kfd = Eigen::MatrixXd::Zero(system.dofCount(), system.dofCount());
    int checked = 0;
    for (int j = 0; j < system.dofCount(); ++j) {
        if (!system.dofMap().isFree(j))
            continue;
        const double fd = (energy.value(moved(j, h)) - energy.value(moved(j, -h))) / (2 * h);
        EXPECT_NEAR(g[j], fd, 1e-6 * std::max(1.0, std::abs(fd))) << system.describeDof(j);
        kfd.col(j) = (reducedGradient(moved(j, h)) - reducedGradient(moved(j, -h))) / (2 * h);
        ++checked;
    }
    EXPECT_EQ(checked, 6 + 3 * links);
    // On rotations the derivative of the gradient has a skew part away from
    // equilibrium; the Hessian is its symmetric part.
    const Eigen::MatrixXd symmetric = 0.5 * (kfd + kfd.transpose());
    for (int i = 0; i < system.dofCount(); ++i)
        for (int j = 0; j < system.dofCount(); ++j) {
            if (!system.dofMap().isFree(i) || !system.dofMap().isFree(j))
                continue;
            EXPECT_NEAR(k(i, j), symmetric(i, j), 1e-5 * std::max(1.0, std::abs(symmetric(i, j))))
                << system.describeDof(i) << " / " << system.describeDof(j);
        }
}

// The offsets come from the states' own values wherever they sit in the
// system: here the hand is the second state, and frames, not points, are held.
TEST(Grasp, FramesHeldByAHandDeclaredAfterThemStayPut) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <Node name="object">
    <MechanicalObject name="frames" template="Rigid3d"
                      position="0.1 0 0 0 0 0.3826834323650898 0.9238795325112867  0.2 0.1 0 0 0 0 1"/>
    <UniformMass template="Rigid3d" vertexMass="1 1 [0.01 0 0,0 0.01 0,0 0 0.01]"/>
    <GraspConstraint template="Rigid3d" indices="0 1" hand="@/hand/frame"/>
  </Node>
  <Node name="hand">
    <MechanicalObject name="frame" template="Rigid3d" position="0.3 0.2 0.1 0 0 0 1"/>
    <FixedProjectiveConstraint template="Rigid3d" indices="0"/>
  </Node>
</Node>)");
    const auto start = test::componentAt<MechanicalObjectRigid3>(*sim, "/object/frames").d_position.value();
    for (int i = 0; i < 5; ++i)
        sim->step();
    const auto& now = test::componentAt<MechanicalObjectRigid3>(*sim, "/object/frames").d_position.value();
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_LT((now[i].center - start[i].center).norm(), 1e-15) << "frame " << i;
        EXPECT_LT(now[i].orientation.angularDistance(start[i].orientation), 1e-15) << "frame " << i;
    }
}

TEST(Grasp, ReleaseAndLateClosingFollowBackwardEuler) {
    // Point 0 is held until 0.1 s, then falls. Point 1 falls from the start
    // and is caught by the same fixed hand at 0.05 s.
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <EulerImplicitSolver rayleighStiffness="0" rayleighMass="0"/>
  <SparseLDLSolver/>
  <Node name="hand">
    <MechanicalObject name="dofs" position="0 0 0"/>
    <FixedProjectiveConstraint indices="0"/>
  </Node>
  <Node name="points">
    <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
    <UniformMass vertexMass="0.1"/>
    <GraspConstraint name="held" indices="0" hand="@/hand/dofs" releaseTime="0.1"/>
    <GraspConstraint name="caught" indices="1" hand="@/hand/dofs" graspTime="0.05"/>
  </Node>
</Node>)");
    double z0 = 0, v0 = 0, z1 = 0, v1 = 0, caughtAt = 0;
    const double h = 0.01;
    for (int step = 1; step <= 30; ++step) {
        sim->step();
        const double t = step * h; // the time the step solved for
        if (t >= 0.1) {
            v0 -= gravity * h;
            z0 += h * v0;
        }
        if (t < 0.05) {
            v1 -= gravity * h;
            z1 += h * v1;
            caughtAt = z1;
        }
        const auto& x = test::componentAt<MechanicalObject3>(*sim, "/points/dofs").d_position.value();
        EXPECT_NEAR(x[0].z(), z0, 1e-12) << "step " << step;
        EXPECT_NEAR(x[1].z(), t < 0.05 ? z1 : caughtAt, 1e-12) << "step " << step;
    }
    EXPECT_LT(z0, -0.1);
}

} // namespace
} // namespace flexgraph
