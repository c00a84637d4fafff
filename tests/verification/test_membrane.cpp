// The triangle membranes (TriangularFEMForceField, TriangleFEMForceField):
// the corotated element's polar factors; the finite-difference harness on one
// triangle at far-from-rest gradients (stress and tangent) and on whole
// meshes for every method and option; rigid motions (no energy or force for
// `large` at any rotation; `small` invariant under translations only).

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "components/shell/CorotatedMembrane.h"

#include "support/DerivativeChecks.h"
#include "support/MappedConfiguration.h"
#include "support/TestScene.h"
#include "support/TriangleSheet.h"

namespace flexgraph {
namespace {

using shell::Mat32;
using shell::Mat6;

/// Deformation gradients far from rest: stretched, sheared, compressed, turned out of plane.
std::vector<Mat32> testGradients() {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-0.4, 0.4);
    std::vector<Mat32> out;
    for (int k = 0; k < 12; ++k) {
        Mat32 F;
        F << 1 + u(random), u(random), u(random), 1 + u(random), u(random), u(random);
        const Mat3 Q = Eigen::AngleAxisd(3 * u(random), Vec3(u(random), u(random), 1).normalized()).toRotationMatrix();
        out.push_back(Q * F);
    }
    Mat32 compressed; // in-plane compression: c = lambda* (t - 2) - 2 mu < 0, the tangent is indefinite
    compressed << 0.6, 0.1, 0, 0.7, 0.05, 0;
    out.push_back(compressed);
    return out;
}

/// The plane of the test meshes.
const Mat3 tilt = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();

// The element's stress and tangent (CorotatedMembrane.h with dR/dF, LinearMembrane.h) at
// each gradient, through the finite-difference harness on one triangle: its
// rest corners X_a in a tilted plane, its corners at F (X_a in the triangle's
// plane), so its deformation gradient is F up to a turn of the rest plane
// (then moved by up to 1e-3 m per DOF).
TEST(Membrane, StressAndTangentAreTheEnergyDerivativesAtEveryGradient) {
    const std::vector<Vec3> planar = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, 0.8, 0)};
    std::vector<Vec3> rest;
    for (const Vec3& X : planar)
        rest.push_back(tilt * X);
    for (const char* method : {"large", "small"})
        for (const Mat32& F : testGradients()) {
            SCOPED_TRACE(method);
            std::vector<Vec3> deformed;
            for (const Vec3& X : planar)
                deformed.push_back(F * X.head<2>());
            auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" triangles="0 1 2"/>
  <MechanicalObject name="dofs" rest_position=")" +
                                            test::TriangleSheet::text(rest) + "\" position=\"" +
                                            test::TriangleSheet::text(deformed) + R"("/>
  <TriangleFEMForceField name="fem" method=")" +
                                            method +
                                            R"(" youngModulus="2e5" poissonRatio="0.3"/>
</Node>)");
            MechanicalSystem& system = test::firstSystem(*sim);
            Configuration q;
            DofVector v;
            system.gather(q, v);
            SCOPED_TRACE(::testing::Message() << "F =\n" << F);
            test::expectDerivativesMatch(*system.forceFields.front(), system, q, 1e-3,
                                         {.step = 1e-7, .tolerance = 1e-6}, 1);
        }
}

// A sheet of 4 x 3 cells, distorted, placed in a tilted plane.
const test::TriangleSheet sheet = test::triangleSheet(4, 3, 0.4, 0.3, 0.25);

std::string membraneScene(const std::string& forceField, bool quads = false) {
    const std::vector<Vec3> placed = sheet.mapped([](const Vec3& x) -> Vec3 { return tilt * x + Vec3(0.1, 0, 0.2); });
    const std::string elements =
        quads ? "quads=\"" + sheet.quadsText() + "\"" : "triangles=\"" + sheet.trianglesText() + "\"";
    return R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")" +
           test::TriangleSheet::text(placed) + "\" " + elements + R"(/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  )" + forceField +
           R"(
</Node>)";
}

struct Variant {
    const char* name;
    std::string forceField;
    bool quads = false;
};

const std::vector<Variant>& variants() {
    static const std::vector<Variant> v = {
        {"TriangularFEM large", R"(<TriangularFEMForceField name="fem" youngModulus="60" poissonRatio="0.3"/>)"},
        {"TriangularFEM small",
         R"(<TriangularFEMForceField name="fem" method="small" youngModulus="60" poissonRatio="0.45"/>)"},
        {"TriangularFEM per-triangle E and nu",
         R"(<TriangularFEMForceField name="fem" youngModulus="10 20 30 40 50 60 70 80 90 100 110 120 130 140 150 160 170 180 190 200 210 220 230 240" poissonRatio="0.3"/>)"},
        {"TriangleFEM large",
         R"(<TriangleFEMForceField name="fem" youngModulus="5000" poissonRatio="0.3" thickness="0.01"/>)"},
        {"TriangleFEM small",
         R"(<TriangleFEMForceField name="fem" method="small" youngModulus="5000" poissonRatio="0.3" thickness="0.01"/>)"},
        {"TriangleFEM plane strain",
         R"(<TriangleFEMForceField name="fem" youngModulus="5000" poissonRatio="0.45" planeStrain="true"/>)"},
        {"TriangleFEM on quads", R"(<TriangleFEMForceField name="fem" youngModulus="5000" poissonRatio="0.3"/>)", true},
    };
    return v;
}

using test::mapped;

TEST(Membrane, DerivativesMatchFiniteDifferencesForEveryVariant) {
    for (const Variant& v : variants()) {
        SCOPED_TRACE(v.name);
        auto sim = test::makeSimulation(membraneScene(v.forceField, v.quads));
        MechanicalSystem& system = test::firstSystem(*sim);
        ASSERT_EQ(system.forceFields.size(), 1u);
        // Stretched 30 % along one in-plane axis, sheared, bent out of the plane, then jittered.
        const Vec3 normal = tilt.col(2), along = tilt.col(0);
        const Configuration large = mapped(system, [&](const Vec3& x) -> Vec3 {
            const double s = along.dot(x), n = normal.dot(x);
            return x + 0.3 * s * along + 0.15 * s * tilt.col(1) + (0.8 * s * s - n) * normal;
        });
        test::expectDerivativesMatch(*system.forceFields.front(), system, large, 0.01,
                                     {.step = 1e-7, .tolerance = 1e-6});
    }
}

TEST(Membrane, LargeCarriesNoEnergyOrForceUnderRigidMotions) {
    for (const Variant& v : variants()) {
        if (v.forceField.find("small") != std::string::npos || v.forceField.find("restScale") != std::string::npos)
            continue; // small is not rotation invariant; a pre-stretched sheet is not at rest
        SCOPED_TRACE(v.name);
        auto sim = test::makeSimulation(membraneScene(v.forceField, v.quads));
        MechanicalSystem& system = test::firstSystem(*sim);
        const ForceField& fem = *system.forceFields.front();
        // The scale: the force of a 10 % stretch.
        DofVector f = DofVector::Zero(system.dofCount());
        fem.addForce(mapped(system, [](const Vec3& x) -> Vec3 { return 1.1 * x; }), f);
        const double scale = f.lpNorm<Eigen::Infinity>();
        for (const double angle : {0.3, 2.1, 3.1}) {
            const Mat3 Q = Eigen::AngleAxisd(angle, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
            const Configuration q = mapped(system, [&](const Vec3& x) -> Vec3 { return Q * x + Vec3(0.3, -1, 2); });
            EXPECT_NEAR(fem.energy(q), 0.0, 1e-14);
            f.setZero();
            fem.addForce(q, f);
            EXPECT_LT(f.lpNorm<Eigen::Infinity>(), 1e-12 * scale) << "rotation by " << angle << " rad";
        }
    }
}

// `small` is linear elasticity: a translation leaves it at rest, a rotation
// does not. Turning the sheet by a about its normal gives eps = (cos a - 1) I
// in every triangle: E = (2 mu + 2 lambda*) (1 - cos a)^2 x area x thickness,
// growing like a^4.
TEST(Membrane, SmallIsInvariantUnderTranslationsOnly) {
    const double young = 60, poisson = 0.45;
    auto sim = test::makeSimulation(
        membraneScene(R"(<TriangularFEMForceField name="fem" method="small" youngModulus="60" poissonRatio="0.45"/>)"));
    MechanicalSystem& system = test::firstSystem(*sim);
    const ForceField& fem = *system.forceFields.front();
    const Configuration moved = mapped(system, [](const Vec3& x) -> Vec3 { return x + Vec3(0.3, -1, 2); });
    EXPECT_LT(std::abs(fem.energy(moved)), 1e-25); // round-off of X + d - d
    DofVector f = DofVector::Zero(system.dofCount());
    fem.addForce(moved, f);
    EXPECT_LT(f.lpNorm<Eigen::Infinity>(), 1e-13);

    const shell::PlaneElasticity e = shell::PlaneElasticity::fromYoungPoisson(young, poisson, false);
    const double area = 0.4 * 0.3; // the sheet's area: distortion moves interior nodes only
    std::printf("small, sheet turned about its normal by a: energy / closed form\n");
    for (const double a : {0.01, 0.1, 0.5, 1.0}) {
        const Mat3 Q = tilt * Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix() * tilt.transpose();
        const Configuration turned = mapped(system, [&](const Vec3& x) -> Vec3 { return Q * x; });
        const double closedForm = 2 * (e.mu + e.lambda) * std::pow(1 - std::cos(a), 2) * area;
        const double energy = fem.energy(turned);
        f.setZero();
        fem.addForce(turned, f);
        std::printf("  a = %.2f rad: E = %.6e J (closed form %.6e), max |f| = %.3e N\n", a, energy, closedForm,
                    f.lpNorm<Eigen::Infinity>());
        EXPECT_NEAR(energy, closedForm, 1e-9 * closedForm);
        EXPECT_GT(f.lpNorm<Eigen::Infinity>(), 0.0);
    }
}

// restScale = s shrinks every rest triangle by s: the sheet as placed is
// stretched by 1/s in every direction, S = I / s, and its energy is
// (2 mu + 2 lambda*) (1/s - 1)^2 per rest area, the rest area being s^2 times
// the placed one; invariant under rigid motions.
TEST(Membrane, OptimRestScaleStretchesTheSheet) {
    auto sim = test::makeSimulation(membraneScene(
        R"(<TriangularFEMForceFieldOptim name="fem" youngModulus="600" poissonRatio="0.3" restScale="0.97"/>)"));
    MechanicalSystem& system = test::firstSystem(*sim);
    const ForceField& fem = *system.forceFields.front();
    const shell::PlaneElasticity e = shell::PlaneElasticity::fromYoungPoisson(600, 0.3, false);
    const double s = 0.97, area = 0.4 * 0.3;
    const double closedForm = 2 * (e.mu + e.lambda) * std::pow(1 / s - 1, 2) * s * s * area;
    const Mat3 Q = Eigen::AngleAxisd(2.1, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
    for (const bool turned : {false, true}) {
        const Configuration q = mapped(system, [&](const Vec3& x) -> Vec3 { return turned ? Q * x : x; });
        EXPECT_NEAR(fem.energy(q), closedForm, 1e-12 * closedForm) << (turned ? "turned" : "as placed");
    }
}

} // namespace
} // namespace flexgraph
