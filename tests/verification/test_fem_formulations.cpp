// TetrahedronHyperelasticityFEMForceField's formulations (displacement,
// mixed u/p, nodalPressure) for every material: the derivative harness on a
// deformed torus and on a deformed box, also with a bulk modulus 1e4 times
// the shear modulus; zero energy and force under rigid motion; the patch
// test (x = F0 X: every element and every node has J = det F0, so the energy
// is V [W(F0 J^-1/3) + kappa/2 (J - 1)^2] and the interior nodes carry no
// force); infinite energy for an inverted element.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "components/fem/material/HyperelasticMaterial.h"
#include "components/fem/material/Isochoric.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/AllocationCounter.h"
#include "support/MappedConfiguration.h"
#include "support/TestScene.h"
#include "support/TetBox.h"

namespace flexgraph {
namespace {

struct Case {
    const char* material;
    const char* parameters;
    std::vector<double> values;
};

const std::vector<Case>& cases() {
    static const std::vector<Case> c = {{"NeoHookean", "1e5 4e5", {1e5, 4e5}},
                                        {"MooneyRivlin", "2e5 5e4 1e7", {2e5, 5e4, 1e7}},
                                        {"StVenantKirchhoff", "1e5 4e5", {1e5, 4e5}},
                                        // kappa / mu = 1e4: the near-incompressible regime.
                                        {"MooneyRivlin", "2e5 5e4 5e9", {2e5, 5e4, 5e9}}};
    return c;
}

const std::vector<std::string> formulations{"displacement", "mixed", "nodalPressure"};

std::string femLine(const Case& c, const std::string& formulation) {
    return std::string("<TetrahedronHyperelasticityFEMForceField name=\"fem\" formulation=\"") + formulation +
           "\" materialName=\"" + c.material + "\" ParameterSet=\"" + c.parameters + "\"/>";
}

std::string torus(const Case& c, const std::string& formulation) {
    return std::string(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <TorusMeshGenerator name="torus" radius="0.02" crossSectionRadius="0.005" nbSlices="8" nbCircleNodes="5"/>
  <MeshTopology name="mesh" position="@torus.position" tetrahedra="@torus.tetrahedra"/>
  <MechanicalObject name="dofs" position="@torus.position"/>
  )") + femLine(c, formulation) +
           "\n</Node>";
}

const test::TetBox& box() {
    static const test::TetBox b = test::tetBox(3, 2, 2, Vec3(0.03, 0.02, 0.02));
    return b;
}

std::string boxScene(const Case& c, const std::string& formulation) {
    return std::string(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" tetrahedra=")") +
           box().tetrahedraText() + "\"/>\n  <MechanicalObject name=\"dofs\" position=\"" + box().positionText() +
           "\"/>\n  " + femLine(c, formulation) + "\n</Node>";
}

using test::mapped;

TEST(FemFormulations, DerivativesMatchFiniteDifferences) {
    for (const Case& c : cases())
        for (const std::string& formulation : formulations)
            for (const bool onBox : {false, true}) {
                SCOPED_TRACE(std::string(c.material) + " " + c.parameters + ", " + formulation +
                             (onBox ? ", box" : ", torus"));
                auto sim = test::makeSimulation(onBox ? boxScene(c, formulation) : torus(c, formulation));
                MechanicalSystem& system = test::firstSystem(*sim);
                // Stretched, sheared and bent, then jittered by a tenth of an element.
                const Configuration large = mapped(system, [](const Vec3& x) -> Vec3 {
                    return Vec3(1.3 * x.x() + 0.2 * x.z(), 0.9 * x.y() + 4 * x.x() * x.x(), x.z() + 0.1 * x.x());
                });
                const Configuration q = testing::perturbed(system, large, 2e-4, 17);
                const testing::DerivativeCheck r =
                    testing::checkForceField(*system.forceFields.front(), system, q, {.step = 1e-8, .tolerance = 1e-5});
                EXPECT_TRUE(r.passed) << "force " << r.forceError << ", stiffness " << r.stiffnessError << ", symmetry "
                                      << r.symmetryError << " at " << r.worst;
            }
}

TEST(FemFormulations, RigidMotionsCarryNoEnergyOrForce) {
    const Mat3 rotation = Eigen::AngleAxisd(2.1, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
    for (const Case& c : cases())
        for (const std::string& formulation : formulations) {
            SCOPED_TRACE(std::string(c.material) + " " + c.parameters + ", " + formulation);
            auto sim = test::makeSimulation(torus(c, formulation));
            MechanicalSystem& system = test::firstSystem(*sim);
            const Configuration q =
                mapped(system, [&](const Vec3& x) -> Vec3 { return rotation * x + Vec3(0.3, -1, 2); });
            const ForceField& fem = *system.forceFields.front();
            // Round-off of kappa (J - 1) ~ kappa 1e-16 sets the floors.
            const double kappa = std::max(1e7, c.values.back());
            EXPECT_NEAR(fem.energy(q), 0.0, 1e-12 * kappa / 1e7);
            DofVector f = DofVector::Zero(system.dofCount());
            fem.addForce(q, f);
            EXPECT_LT(f.lpNorm<Eigen::Infinity>(), 1e-9 * kappa / 1e7);
        }
}

double torusVolume(Simulation& sim, const Configuration& rest) {
    std::istringstream t(test::findByPath(sim.root(), "/root/torus")->findField("tetrahedra")->text());
    double volume = 0;
    for (int a, b, d, e; t >> a >> b >> d >> e;) {
        const auto point = [&](int i) {
            return Vec3(rest.q[3 * i], rest.q[3 * i + 1], rest.q[3 * i + 2]);
        };
        volume += (point(b) - point(a)).dot((point(d) - point(a)).cross(point(e) - point(a))) / 6;
    }
    return volume;
}

TEST(FemFormulations, PatchTestForMixedAndNodalPressure) {
    Mat3 f0;
    f0 << 1.2, 0.1, 0, 0, 0.9, 0.05, 0.02, 0, 1.1;
    constexpr int slices = 8, circle = 5;
    for (const Case& c : cases())
        for (const std::string formulation : {"mixed", "nodalPressure"}) {
            SCOPED_TRACE(std::string(c.material) + " " + c.parameters + ", " + formulation);
            auto sim = test::makeSimulation(torus(c, formulation));
            MechanicalSystem& system = test::firstSystem(*sim);
            Configuration rest;
            system.restConfiguration(rest);
            const Configuration q = mapped(system, [&](const Vec3& x) -> Vec3 { return f0 * x; });
            const ForceField& fem = *system.forceFields.front();
            const auto material = fem::makeHyperelasticMaterial(c.material, c.values);
            const double J = f0.determinant();
            const double w = std::visit(
                [&](const auto& m) { return fem::isochoric(m).energy(f0) + 0.5 * m.bulkModulus() * (J - 1) * (J - 1); },
                material);
            const double volume = torusVolume(*sim, rest);
            EXPECT_NEAR(fem.energy(q), w * volume, 1e-11 * std::abs(w * volume));

            DofVector f = DofVector::Zero(system.dofCount());
            fem.addForce(q, f);
            const double scale = f.lpNorm<Eigen::Infinity>();
            for (int s = 0; s < slices; ++s) // the centre of section s, inside the mesh
                EXPECT_LT(f.segment<3>(3 * s * (circle + 1)).norm(), 1e-10 * scale) << "centre of section " << s;
        }
}

TEST(FemFormulations, InvertedElementHasInfiniteEnergy) {
    for (const std::string& formulation : formulations) {
        SCOPED_TRACE(formulation);
        auto sim = test::makeSimulation(boxScene(cases()[1], formulation));
        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration q;
        system.restConfiguration(q);
        // Push the box's centre-most top node through the bottom: its tetrahedra invert, but the
        // nodal volumes around it may stay positive; the isochoric part must still refuse.
        const int n = box().node(1, 1, 2);
        q.q[3 * n + 2] = -0.05;
        EXPECT_EQ(system.forceFields.front()->energy(q), ForceField::invalidEnergy);
    }
}

// The node patches and work arrays are built in init: a dynamic step of the
// torus hanging from one section allocates nothing in any formulation.
TEST(FemFormulations, NoAllocationInATimeStep) {
    for (const std::string& formulation : formulations) {
        SCOPED_TRACE(formulation);
        std::string xml = torus(cases()[1], formulation);
        xml.replace(xml.find("gravity=\"0 0 0\""), 15, "gravity=\"0 0 -9.81\"");
        xml.replace(xml.find("<StaticSolver/> <SparseLDLSolver/>"), 34, "<EulerImplicitSolver/> <CholmodSolver/>");
        xml.replace(xml.find("<Tetra"), 0,
                    "<UniformMass totalMass=\"0.01\"/> <FixedProjectiveConstraint indices=\"0 1 2 3 4 5\"/>\n  ");
        auto sim = test::makeSimulation(xml);
        EXPECT_EQ(test::allocationsDuringSteps(*sim, 10), 0);
    }
}

} // namespace
} // namespace flexgraph
