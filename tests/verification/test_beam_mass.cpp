// BeamMass: total mass and rotational inertia of a straight rod and of the
// paper's ring against analytic values, read through the mass's public
// interface (kinetic energy of rigid motions); its weight against finite
// differences.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "framework/testing/ForceFieldChecker.h"

#include "support/BeamScenes.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double rho = 1100;

/// The rigid motion's kinetic energy with angular velocity w about c: 1/2 w^T I_c w.
double rotationalEnergy(const MechanicalSystem& system, const Configuration& q, const Vec3& w, const Vec3& c) {
    DofVector v = DofVector::Zero(system.dofCount());
    for (const MechanicalState* s : system.states)
        for (int i = 0; i < s->size(); ++i) {
            const int d = dofIndex<Rigid3Types>(s->layout(), static_cast<Index>(i));
            v.segment<3>(d) = w.cross(q.frame(s->layout(), static_cast<Index>(i)).center - c);
            v.segment<3>(d + 3) = w;
        }
    return system.kineticEnergy(q, v);
}

double totalMass(const MechanicalSystem& system, const Configuration& q) {
    DofVector v = DofVector::Zero(system.dofCount());
    for (int i = 0; i < v.size(); i += 6)
        v[i] = 1; // unit velocity along x for every frame
    return 2 * system.kineticEnergy(q, v);
}

struct Fixture {
    std::unique_ptr<Simulation> sim;
    MechanicalSystem* system;
    Configuration q;
    explicit Fixture(const std::string& xml)
        : sim(test::makeSimulation(xml))
        , system(&test::firstSystem(*sim)) {
        DofVector v;
        system->gather(q, v);
    }
};

TEST(BeamMass, StraightHollowRod) {
    const int n = 10;
    const double length = 2, r = 0.01, ri = 0.004;
    std::vector<Rigid3> frames(n + 1);
    std::string lines;
    for (int i = 0; i <= n; ++i) {
        frames[i].center = Vec3(length * i / n - 1, 0, 0); // centred on the origin
        frames[i].orientation = Quat(Eigen::AngleAxisd(0.3 * i, Vec3(0.2, 1, -0.5).normalized())); // any frames
        if (i < n)
            lines += std::to_string(i) + " " + std::to_string(i + 1) + " ";
    }
    Fixture f(R"(<Node name="root" gravity="0 -9.81 0">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" position=")" +
              test::framesText(frames) + R"("/>
  <MeshTopology lines=")" +
              lines +
              R"("/>
  <BeamFEMForceField youngModulus="1e6" radius="0.01" radiusInner="0.004"/>
  <BeamMass massDensity="1100"/>
</Node>)");
    const double area = pi * (r * r - ri * ri), second = pi * (std::pow(r, 4) - std::pow(ri, 4)) / 4;
    const double mass = rho * area * length;
    EXPECT_NEAR(totalMass(*f.system, f.q), mass, 1e-12 * mass);
    // About the rod's axis: the section's polar moment, exactly.
    const double axial = 2 * rotationalEnergy(*f.system, f.q, Vec3::UnitX(), Vec3::Zero());
    EXPECT_NEAR(axial, rho * 2 * second * length, 1e-12 * axial);
    // About a transverse axis: lumped point masses (trapezoidal rule, exactly
    // M L^2 / 12 (1 + 2 / n^2)) plus the sections' rotary inertia.
    const double lumped = mass * length * length / 12 * (1 + 2.0 / (n * n)) + rho * second * length;
    const double continuum = mass * length * length / 12 + rho * second * length;
    for (const Vec3& axis : {Vec3(0, 1, 0), Vec3(0, 0, 1)}) {
        const double transverse = 2 * rotationalEnergy(*f.system, f.q, axis, Vec3::Zero());
        EXPECT_NEAR(transverse, lumped, 1e-12 * lumped);
        EXPECT_NEAR(transverse, continuum, 2.5e-2 * continuum);
    }
    // The weight: -M g . x_c, consistent with its force.
    EXPECT_NEAR(f.system->masses.at(0)->energy(f.q), 0.0, 1e-15);
    const Configuration moved = testing::perturbed(*f.system, f.q, 0.1, 3);
    EXPECT_TRUE(testing::checkForceField(*f.system->masses.at(0), *f.system, moved).passed);
}

TEST(BeamMass, PaperRingMatchesTorus) {
    const double radius = 26.05e-3, r = 1.55e-3;
    Fixture f(R"(<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <RingGenerator name="ring" radius="0.02605" nbNodes="40" axis="0 0 1"/>
  <MechanicalObject template="Rigid3d" position="@ring.position"/>
  <MeshTopology lines="@ring.lines"/>
  <BeamFEMForceField youngModulus="4.1e6" radius="1.55e-3"/>
  <BeamMass massDensity="1100"/>
</Node>)");
    const double area = pi * r * r;
    const double polygon = rho * area * 40 * 2 * radius * std::sin(pi / 40); // the 40 chords
    const double torus = rho * 2 * pi * pi * radius * r * r;
    const double mass = totalMass(*f.system, f.q);
    EXPECT_NEAR(mass, polygon, 1e-12 * polygon);
    EXPECT_NEAR(mass, torus, 2e-3 * torus);
    // A torus: M (R^2 + 3 r^2 / 4) about its axis, M (R^2 / 2 + 5 r^2 / 8) about a diameter.
    const double axial = 2 * rotationalEnergy(*f.system, f.q, Vec3::UnitZ(), Vec3::Zero());
    EXPECT_NEAR(axial, torus * (radius * radius + 0.75 * r * r), 5e-3 * axial);
    for (const Vec3& diameter : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(Vec3(1, 1, 0).normalized())}) {
        const double about = 2 * rotationalEnergy(*f.system, f.q, diameter, Vec3::Zero());
        EXPECT_NEAR(about, torus * (radius * radius / 2 + 5.0 / 8 * r * r), 5e-3 * about);
    }
}

} // namespace
} // namespace flexgraph
