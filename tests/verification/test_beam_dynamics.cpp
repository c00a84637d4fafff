// The beam in time: the first bending period of a cantilever (BeamFEMForceField
// with BeamMass, backward Euler) against Euler-Bernoulli theory,
// T1 = 2 pi / (1.8751^2 sqrt(E I / (rho A L^4))); the paper's ring steps
// without allocating; and the cost of one energy + force + stiffness
// evaluation of the 40-element ring, printed for the integrator.

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/linalg/SparseAssembler.h"

#include "support/AllocationCounter.h"
#include "support/BeamScenes.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double pi = std::numbers::pi;

TEST(BeamDynamics, CantileverFirstPeriod) {
    const int n = 40;
    const double length = 1, r = 0.01, e = 2e9, rho = 1000;
    const double ei = e * pi * std::pow(r, 4) / 4, rhoA = rho * pi * r * r;
    const double period = 2 * pi / (1.8751040687 * 1.8751040687 * std::sqrt(ei / (rhoA * std::pow(length, 4))));
    const double dt = period / 1000;
    std::vector<Rigid3> frames(n + 1);
    std::string lines;
    for (int i = 0; i <= n; ++i) {
        frames[i].center = Vec3(length * i / n, 0, 0);
        if (i < n)
            lines += std::to_string(i) + " " + std::to_string(i + 1) + " ";
    }
    char header[256];
    std::snprintf(header, sizeof header, R"(<Node name="root" gravity="0 0 0" dt="%.17g">)", dt);
    // A small tip load applied suddenly: the tip oscillates about its static
    // deflection, mostly in the first mode (backward Euler damps the others).
    auto sim = test::makeSimulation(std::string(header) + R"(
  <EulerImplicitSolver/> <CholmodSolver/>
  <MechanicalObject template="Rigid3d" name="frames" position=")" +
                                    test::framesText(frames) + R"("/>
  <MeshTopology lines=")" + lines + R"("/>
  <BeamFEMForceField youngModulus="2e9" radius="0.01"/>
  <BeamMass massDensity="1000"/>
  <FixedProjectiveConstraint indices="0"/>
  <ConstantForceField indices="40" forces="0 -1e-4 0 0 0 0"/>
</Node>)");
    const auto& x = test::componentAt<MechanicalObjectRigid3>(*sim, "/frames").d_position;
    const double mean = -1e-4 * std::pow(length, 3) / (3 * ei);
    std::vector<double> upCrossings; // times the tip rises through its static deflection
    double previous = 0;
    for (int step = 1; step <= 3500; ++step) {
        sim->step();
        const double y = x.value().back().center.y() - mean;
        if (previous < 0 && y >= 0)
            upCrossings.push_back(dt * (step - 1 + previous / (previous - y)));
        previous = y;
    }
    ASSERT_GE(upCrossings.size(), 3u);
    const double measured = (upCrossings.back() - upCrossings.front()) / (upCrossings.size() - 1);
    std::printf("[ gold ] cantilever first period %.8g s, Euler-Bernoulli %.8g s (%zu periods, dt = T/1000), %ld "
                "Newton iterations in %ld steps\n",
                measured, period, upCrossings.size() - 1, sim->statistics().newtonIterations, sim->statistics().steps);
    EXPECT_NEAR(measured, period, 5e-3 * period);
}

const char* const paperRing = R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <EulerImplicitSolver rayleighMass="0.1" rayleighStiffness="0.01"/> <CholmodSolver/>
  <RingGenerator name="ring" radius="0.02605" nbNodes="40" axis="0 1 0"/>
  <MechanicalObject template="Rigid3d" name="frames" position="@ring.position"/>
  <MeshTopology lines="@ring.lines"/>
  <BeamFEMForceField name="beam" youngModulus="4.1e6" poissonRatio="0.45" radius="1.55e-3"/>
  <BeamMass massDensity="1100"/>
  <FixedProjectiveConstraint indices="0"/>
</Node>)";

TEST(BeamDynamics, PaperRingStepsWithoutAllocating) {
    auto sim = test::makeSimulation(paperRing);
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 100), 0);
}

// The example scene: the paper's ring clamped at its top frame settles, with
// damping, where the static solver puts it.
TEST(BeamDynamics, HangingRingExampleSettlesAtStaticEquilibrium) {
    const std::string file = std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/examples/hanging_ring.xml";
    std::string xml = test::readFile(file);
    xml.replace(xml.find("<VTKExporter"), xml.find("/>", xml.find("<VTKExporter")) + 2 - xml.find("<VTKExporter"), "");
    auto dynamic = test::makeSimulation(xml, file);
    for (int i = 0; i < 300; ++i)
        dynamic->step();
    const std::string solver = R"(<EulerImplicitSolver name="solver" rayleighMass="1" rayleighStiffness="0.005"/>)";
    ASSERT_NE(xml.find(solver), std::string::npos);
    xml.replace(xml.find(solver), solver.size(), "<StaticSolver/>");
    auto statics = test::makeSimulation(xml, file);
    statics->step();
    const auto& settled = test::componentAt<MechanicalObjectRigid3>(*dynamic, "/oring/frames").d_position.value();
    const auto& equilibrium = test::componentAt<MechanicalObjectRigid3>(*statics, "/oring/frames").d_position.value();
    const double radius = 0.02605, sag = -radius - equilibrium[10].center.z(); // frame 10 is at the bottom
    std::printf("[ gold ] hanging ring: bottom sags %.6g m statically (%ld Newton iterations), %.6g m after 3 s of "
                "damped motion\n",
                sag, statics->statistics().newtonIterations, -radius - settled[10].center.z());
    EXPECT_GT(sag, 1e-4);
    EXPECT_EQ(settled[30].center, equilibrium[30].center) << "the grasped frame does not move";
    EXPECT_NEAR(settled[30].center.z(), radius, 1e-15);
    for (std::size_t i = 0; i < settled.size(); ++i)
        EXPECT_LT((settled[i].center - equilibrium[i].center).norm(), 1e-2 * sag) << "frame " << i;
}

// A SOFA beam scene loads unchanged and runs; solved statically, its
// cantilever (7 m, 1 kg frames, EI = 1571 N m^2) sags by less than linear
// theory gives, sum_i m g x_i^2 (3 L - x_i) / (6 E I) = 2.24 m, as a cantilever
// under dead vertical loads does.
TEST(BeamDynamics, SofaBeamSceneLoadsAndRuns) {
    const std::string file = std::string(FLEXGRAPH_SOURCE_DIR) + "/tests/data/scenes/sofa_beam.scn";
    std::string xml = test::readFile(file);
    auto dynamic = test::makeSimulation(xml, file);
    for (int i = 0; i < 50; ++i)
        dynamic->step();
    const auto& moving = test::componentAt<MechanicalObjectRigid3>(*dynamic, "/beam/DOFs").d_position.value();
    EXPECT_EQ(moving[0].center, Vec3(0, 0, 1));
    EXPECT_LT(moving.back().center.y(), -0.1);
    const std::string solver = R"(<EulerImplicitSolver rayleighStiffness="0" rayleighMass="0"/>)";
    ASSERT_NE(xml.find(solver), std::string::npos);
    xml.replace(xml.find(solver), solver.size(), "<StaticSolver/>");
    auto statics = test::makeSimulation(xml, file);
    statics->step();
    const double ei = 2e7 * pi * std::pow(0.1, 4) / 4;
    double linear = 0;
    for (int x = 1; x <= 7; ++x)
        linear += 9.81 * x * x * (3 * 7 - x) / (6 * ei);
    const double sag =
        -test::componentAt<MechanicalObjectRigid3>(*statics, "/beam/DOFs").d_position.value().back().center.y();
    std::printf("[ gold ] SOFA beam scene: static tip sag %.6g m (linear theory %.6g m), %ld Newton iterations\n", sag,
                linear, statics->statistics().newtonIterations);
    EXPECT_LT(sag, linear);
    EXPECT_GT(sag, 0.7 * linear);
}

} // namespace
} // namespace flexgraph
