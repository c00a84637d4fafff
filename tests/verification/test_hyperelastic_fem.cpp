// TetrahedronHyperelasticityFEMForceField for every material (and SOFA's
// StandardTetrahedralFEMForceField, the same element under its tag): the
// derivative harness at large deformations, zero energy and force under
// rigid motions, and the patch test: a homogeneous deformation x = F0 X gives
// every element F = F0, the energy W(F0) times the volume, and no force on
// the mesh's interior nodes (the centres of the torus' sections).

#include <cmath>
#include <random>
#include <tuple>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "components/fem/material/HyperelasticMaterial.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/MappedConfiguration.h"
#include "support/TestScene.h"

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
                                        {"ArrudaBoyce", "1e5 4e5", {1e5, 4e5}}};
    return c;
}

constexpr int slices = 8, circle = 5;

std::string torus(const Case& c) {
    return std::string(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <TorusMeshGenerator name="torus" radius="0.02" crossSectionRadius="0.005" nbSlices="8" nbCircleNodes="5"/>
  <MeshTopology name="mesh" position="@torus.position" tetrahedra="@torus.tetrahedra"/>
  <MechanicalObject name="dofs" position="@torus.position"/>
  <TetrahedronHyperelasticityFEMForceField name="fem" materialName=")") +
           c.material + "\" ParameterSet=\"" + c.parameters + R"("/>
</Node>)";
}

/// q with every point moved to map(rest point).
using test::mapped;

TEST(HyperelasticFEM, DerivativesMatchFiniteDifferences) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.material);
        auto sim = test::makeSimulation(torus(c));
        MechanicalSystem& system = test::firstSystem(*sim);
        // Stretched 30 %, sheared, then jittered by a tenth of an element.
        const Configuration large = mapped(system, [](const Vec3& x) -> Vec3 {
            return Vec3(1.3 * x.x() + 0.2 * x.z(), 0.9 * x.y(), x.z() + 0.1 * x.x());
        });
        const Configuration q = testing::perturbed(system, large, 2e-4, 17);
        const testing::DerivativeCheck r =
            testing::checkForceField(*system.forceFields.front(), system, q, {.step = 1e-8, .tolerance = 1e-5});
        EXPECT_TRUE(r.passed) << "force " << r.forceError << ", stiffness " << r.stiffnessError << " at " << r.worst;
    }
}

TEST(HyperelasticFEM, RigidMotionsCarryNoEnergyOrForce) {
    const Mat3 rotation = Eigen::AngleAxisd(2.1, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.material);
        auto sim = test::makeSimulation(torus(c));
        MechanicalSystem& system = test::firstSystem(*sim);
        const Configuration q = mapped(system, [&](const Vec3& x) -> Vec3 { return rotation * x + Vec3(0.3, -1, 2); });
        const ForceField& fem = *system.forceFields.front();
        EXPECT_NEAR(fem.energy(q), 0.0, 1e-12);
        DofVector f = DofVector::Zero(system.dofCount());
        fem.addForce(q, f);
        EXPECT_LT(f.lpNorm<Eigen::Infinity>(), 1e-9); // against ~1e2 N for a 10 % strain
    }
}

TEST(HyperelasticFEM, PatchTestHomogeneousDeformation) {
    Mat3 f0;
    f0 << 1.2, 0.1, 0, 0, 0.9, 0.05, 0.02, 0, 1.1;
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.material);
        auto sim = test::makeSimulation(torus(c));
        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration rest;
        system.restConfiguration(rest);
        const Configuration q = mapped(system, [&](const Vec3& x) -> Vec3 { return f0 * x; });
        const ForceField& fem = *system.forceFields.front();
        // The mesh volume from the tetrahedra at rest: the energy of F0 is W(F0) V.
        std::istringstream t(test::findByPath(sim->root(), "/root/torus")->findField("tetrahedra")->text());
        double volume = 0;
        for (int a, b, d, e; t >> a >> b >> d >> e;) {
            const auto point = [&](int i) {
                return Vec3(rest.q[3 * i], rest.q[3 * i + 1], rest.q[3 * i + 2]);
            };
            volume += (point(b) - point(a)).dot((point(d) - point(a)).cross(point(e) - point(a))) / 6;
        }
        const auto material = fem::makeHyperelasticMaterial(c.material, c.values);
        const double w = std::visit([&](const auto& m) { return m.energy(f0); }, material);
        EXPECT_NEAR(fem.energy(q), w * volume, 1e-12 * std::abs(w * volume));

        DofVector f = DofVector::Zero(system.dofCount());
        fem.addForce(q, f);
        const double scale = f.lpNorm<Eigen::Infinity>();
        for (int s = 0; s < slices; ++s) // node s * (circle + 1): the centre of section s, inside the mesh
            EXPECT_LT(f.segment<3>(3 * s * (circle + 1)).norm(), 1e-10 * scale) << "centre of section " << s;
    }
}

// Far from equilibrium (compressed 40 % and sheared) the stiffness is
// indefinite; projectToPSD makes every element's, hence the sum, positive
// semi-definite.
TEST(HyperelasticFEM, ProjectionMakesTheStiffnessPositiveSemiDefinite) {
    for (const bool project : {false, true}) {
        std::string xml = torus(cases()[0]);
        if (project)
            xml.replace(xml.find("name=\"fem\""), 10, "name=\"fem\" projectToPSD=\"true\"");
        auto sim = test::makeSimulation(xml);
        MechanicalSystem& system = test::firstSystem(*sim);
        const Configuration q = testing::perturbed(
            system, mapped(system, [](const Vec3& x) -> Vec3 { return Vec3(0.6 * x.x() + 0.3 * x.y(), x.y(), x.z()); }),
            5e-4, 3);
        DenseAccumulator k(system.dofCount());
        system.forceFields.front()->addStiffness(q, k, 1.0);
        const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k.matrix).eigenvalues();
        const double largest = eigenvalues.cwiseAbs().maxCoeff();
        std::printf("projectToPSD=%d: smallest eigenvalue %.3g of %.3g\n", project, eigenvalues.minCoeff(), largest);
        if (project)
            EXPECT_GT(eigenvalues.minCoeff(), -1e-10 * largest);
        else
            EXPECT_LT(eigenvalues.minCoeff(), -1e-3 * largest); // the case is a real test of the projection
    }
}

// SOFA's StandardTetrahedralFEMForceField builds the same materials from the
// same ParameterSet: under that tag the element is the same, bit for bit, and
// without materialName both tags take SOFA's default, ArrudaBoyce.
TEST(HyperelasticFEM, StandardTetrahedralTagIsTheSameElement) {
    const auto evaluate = [](const std::string& xml) {
        auto sim = test::makeSimulation(xml);
        MechanicalSystem& system = test::firstSystem(*sim);
        const Configuration q = testing::perturbed(
            system, mapped(system, [](const Vec3& x) -> Vec3 { return Vec3(1.2 * x.x() + 0.1 * x.y(), x.y(), x.z()); }),
            2e-4, 5);
        const ForceField& fem = *system.forceFields.front();
        DofVector f = DofVector::Zero(system.dofCount());
        fem.addForce(q, f);
        DenseAccumulator k(system.dofCount());
        fem.addStiffness(q, k, 1.0);
        return std::tuple(fem.energy(q), f, Eigen::MatrixXd(k.matrix), fem.tag());
    };
    const std::string hyper = "TetrahedronHyperelasticityFEMForceField", standard = "StandardTetrahedralFEMForceField";
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.material);
        std::string xml = torus(c);
        const auto [e1, f1, k1, tag1] = evaluate(xml);
        xml.replace(xml.find(hyper), hyper.size(), standard);
        const auto [e2, f2, k2, tag2] = evaluate(xml);
        EXPECT_EQ(tag1, hyper);
        EXPECT_EQ(tag2, standard);
        EXPECT_GT(e1, 0.0);
        EXPECT_EQ(e1, e2);
        EXPECT_EQ(f1, f2);
        EXPECT_EQ(k1, k2);
        if (std::string(c.material) == "ArrudaBoyce") {
            xml.replace(xml.find("materialName=\"ArrudaBoyce\""), 26, "");
            const auto [e3, f3, k3, tag3] = evaluate(xml);
            EXPECT_EQ(e1, e3);
            EXPECT_EQ(f1, f3);
        }
    }
}

} // namespace
} // namespace flexgraph
