// SOFA's element-FEM API (LinearSmallStrainFEMForceField,
// CorotationalFEMForceField) on every element kind: the quadrature rules
// against exact integrals; the finite-difference harness at large
// deformations of distorted meshes; zero energy and force under rigid
// motions; the patch test (a linear displacement gives the same strain at
// every quadrature point, so a uniform stress, and no force on interior
// nodes); and the corotated force against SOFA's -Q K u (a relative O(strain)
// difference). The cantilever and the masses are in
// test_element_fem_statics.cpp.

#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "components/fem/element/CorotatedElement.h"
#include "components/fem/element/IsoparametricElement.h"
#include "components/fem/element/LinearPrismShape.h"
#include "components/fem/element/LinearPyramidShape.h"
#include "components/fem/element/LinearTetrahedronShape.h"
#include "components/fem/element/TrilinearHexahedronShape.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/AllocationCounter.h"
#include "support/ElementMeshes.h"
#include "support/MappedConfiguration.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

using namespace fem::element;

const char* const kinds[] = {"Tetrahedron", "Pyramid", "Prism", "Hexahedron"};
const char* const rotationMethods[] = {"polar", "stable_polar", "polar_affine", "identity"};

double factorial(int n) {
    return n <= 1 ? 1.0 : n * factorial(n - 1);
}

/// The largest error of a rule over the monomials xi^i eta^j zeta^k of total degree <= 3.
template <class Shape, class Exact>
double ruleError(Exact exact) {
    double worst = 0;
    for (int i = 0; i <= 3; ++i)
        for (int j = 0; i + j <= 3; ++j)
            for (int k = 0; i + j + k <= 3; ++k) {
                double sum = 0;
                for (const QuadraturePoint& q : Shape::quadrature())
                    sum += q.weight * std::pow(q.xi.x(), i) * std::pow(q.xi.y(), j) * std::pow(q.xi.z(), k);
                worst = std::max(worst, std::abs(sum - exact(i, j, k)));
            }
    return worst;
}

double interval(int i) { // integral of x^i over [-1, 1]
    return i % 2 == 1 ? 0.0 : 2.0 / (i + 1);
}

TEST(ElementFEM, QuadratureRulesAreExactForCubics) {
    const double tet = ruleError<LinearTetrahedronShape>(
        [](int i, int j, int k) { return factorial(i) * factorial(j) * factorial(k) / factorial(i + j + k + 3); });
    const double prism = ruleError<LinearPrismShape>(
        [](int i, int j, int k) { return factorial(i) * factorial(j) / factorial(i + j + 2) * interval(k); });
    // Over the pyramid: 4 / ((i+1)(j+1)) B(k+1, i+j+3) for even i, j.
    const double pyramid = ruleError<LinearPyramidShape>([](int i, int j, int k) {
        return interval(i) * interval(j) * factorial(k) * factorial(i + j + 2) / factorial(i + j + k + 3);
    });
    const double hex = ruleError<TrilinearHexahedronShape>(
        [](int i, int j, int k) { return interval(i) * interval(j) * interval(k); });
    std::printf("rule errors over cubics: tetrahedron %.1e, prism %.1e, pyramid %.1e, hexahedron %.1e\n", tet, prism,
                pyramid, hex);
    for (double e : {tet, prism, pyramid, hex})
        EXPECT_LT(e, 1e-15);
}

/// Partition of unity, gradients that sum to zero, and linear completeness
/// (sum_a X_a N_a = X for the reference nodes) at every quadrature point.
template <class Shape>
double shapeError(const Eigen::Matrix<double, 3, Shape::nodes>& referenceNodes) {
    double worst = 0;
    for (const QuadraturePoint& q : Shape::quadrature()) {
        worst = std::max(worst, std::abs(Shape::values(q.xi).sum() - 1));
        worst = std::max(worst, Shape::gradients(q.xi).colwise().sum().cwiseAbs().maxCoeff());
        worst = std::max(worst, (referenceNodes * Shape::values(q.xi) - q.xi).cwiseAbs().maxCoeff());
        worst = std::max(worst, (referenceNodes * Shape::gradients(q.xi) - Mat3::Identity()).cwiseAbs().maxCoeff());
    }
    return worst;
}

TEST(ElementFEM, ShapeFunctionsAreCompleteToFirstOrder) {
    Eigen::Matrix<double, 3, 4> tet;
    tet << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
    Eigen::Matrix<double, 3, 5> pyramid;
    pyramid << -1, 1, 1, -1, 0, -1, -1, 1, 1, 0, 0, 0, 0, 0, 1;
    Eigen::Matrix<double, 3, 6> prism;
    prism << 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, -1, -1, -1, 1, 1, 1;
    Eigen::Matrix<double, 3, 8> hex;
    for (int a = 0; a < 8; ++a)
        hex.col(a) = fem::hex::cornerSign(a);
    EXPECT_LT(shapeError<LinearTetrahedronShape>(tet), 1e-15);
    EXPECT_LT(shapeError<LinearPyramidShape>(pyramid), 1e-15);
    EXPECT_LT(shapeError<LinearPrismShape>(prism), 1e-15);
    EXPECT_LT(shapeError<TrilinearHexahedronShape>(hex), 1e-15);
}

test::HexBox distortedBox() {
    return test::hexBox(2, 2, 2, Vec3(0.04, 0.03, 0.035), 0.15);
}

std::string scene(const test::ElementMesh& mesh, const std::string& forceField, const std::string& extra = "") {
    return R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  )" + mesh.topologyText() +
           R"(
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <)" + forceField +
           R"( name="fem" template="Vec3,)" + mesh.kind + R"(" youngModulus="1e5" poissonRatio="0.3" )" + extra +
           R"(/>
</Node>)";
}

using test::mapped;

TEST(ElementFEM, DerivativesMatchFiniteDifferences) {
    const Mat3 turn = Eigen::AngleAxisd(1.1, Vec3(0.3, -1, 0.4).normalized()).toRotationMatrix();
    for (const char* kind : kinds) {
        const test::ElementMesh mesh = test::elementMesh(kind, distortedBox());
        std::vector<std::string> methods = {"linear", "polar", "polar_affine"};
        if (std::string(kind) == "Hexahedron" || std::string(kind) == "Tetrahedron")
            methods.push_back(std::string(kind) == "Hexahedron" ? "hexahedron" : "triangle");
        for (const std::string& method : methods) {
            SCOPED_TRACE(std::string(kind) + " " + method);
            const bool linear = method == "linear";
            auto sim = test::makeSimulation(
                scene(mesh, linear ? "LinearSmallStrainFEMForceField" : "CorotationalFEMForceField",
                      linear ? "" : std::string("rotationMethod=\"") + method + "\""));
            MechanicalSystem& system = test::firstSystem(*sim);
            // Stretched 20 %, sheared, turned by 1.1 rad, jittered by a hundredth of a cell.
            const Configuration large = mapped(system, [&](const Vec3& x) -> Vec3 {
                return turn * Vec3(1.2 * x.x() + 0.15 * x.z(), 0.9 * x.y(), x.z() + 0.1 * x.x());
            });
            const Configuration q = testing::perturbed(system, large, 2e-4, 7);
            const testing::DerivativeCheck r =
                testing::checkForceField(*system.forceFields.front(), system, q, {.step = 1e-8, .tolerance = 1e-5});
            EXPECT_TRUE(r.passed) << "force " << r.forceError << ", stiffness " << r.stiffnessError << ", asymmetry "
                                  << r.symmetryError << ", combined " << r.combinedError << " at " << r.worst;
            std::printf("%s %s: force %.2e, stiffness %.2e, asymmetry %.2e\n", kind, method.c_str(), r.forceError,
                        r.stiffnessError, r.symmetryError);
        }
    }
}

TEST(ElementFEM, RigidMotionsCarryNoEnergyOrForce) {
    const Mat3 rotation = Eigen::AngleAxisd(2.1, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
    const Vec3 shift(0.4, -1.3, 2.2);
    for (const char* kind : kinds) {
        const test::ElementMesh mesh = test::elementMesh(kind, distortedBox());
        std::vector<std::string> methods(std::begin(rotationMethods), std::end(rotationMethods));
        if (std::string(kind) == "Hexahedron" || std::string(kind) == "Tetrahedron")
            methods.push_back(std::string(kind) == "Hexahedron" ? "hexahedron" : "triangle");
        for (const std::string& method : methods) {
            SCOPED_TRACE(std::string(kind) + " " + method);
            auto sim = test::makeSimulation(
                scene(mesh, "CorotationalFEMForceField", std::string("rotationMethod=\"") + method + "\""));
            MechanicalSystem& system = test::firstSystem(*sim);
            const ForceField& fem = *system.forceFields.front();
            const Configuration stretched =
                mapped(system, [](const Vec3& x) -> Vec3 { return Vec3(1.01 * x.x(), x.y(), x.z()); });
            DofVector f = DofVector::Zero(system.dofCount());
            const double scaleEnergy = fem.energyAndForce(stretched, f);
            const double scaleForce = f.cwiseAbs().maxCoeff();
            const bool identity = method == "identity";
            const Configuration moved = mapped(
                system, [&](const Vec3& x) -> Vec3 { return identity ? Vec3(x + shift) : Vec3(rotation * x + shift); });
            f.setZero();
            const double e = fem.energyAndForce(moved, f);
            EXPECT_LT(std::abs(e), 1e-12 * scaleEnergy);
            EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-9 * scaleForce);
            std::printf("%s %s: rigid energy %.1e J (1 %% stretch %.1e J), force %.1e N (%.1e N)\n", kind,
                        method.c_str(), e, scaleEnergy, f.cwiseAbs().maxCoeff(), scaleForce);
            if (identity) { // linear elasticity: a quarter turn strains it far more than the stretch
                const Mat3 quarter = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
                EXPECT_GT(fem.energy(mapped(system, [&](const Vec3& x) -> Vec3 { return quarter * x; })),
                          100 * scaleEnergy);
            }
        }
    }
}

/// rotationMethod="hexahedron" is HexahedronFEMForceField's large element
/// (the same K, the same frame): equal energy and force at a large
/// deformation of a distorted mesh.
TEST(ElementFEM, HexahedronFrameIsHexahedronFEMForceFieldLarge) {
    const test::ElementMesh mesh = test::elementMesh("Hexahedron", distortedBox());
    auto ours = test::makeSimulation(scene(mesh, "CorotationalFEMForceField", "rotationMethod=\"hexahedron\""));
    auto theirs = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  )" + mesh.topologyText() + R"(
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <HexahedronFEMForceField method="large" youngModulus="1e5" poissonRatio="0.3"/>
</Node>)");
    MechanicalSystem& a = test::firstSystem(*ours);
    MechanicalSystem& b = test::firstSystem(*theirs);
    const Mat3 turn = Eigen::AngleAxisd(0.9, Vec3(0.3, -1, 0.4).normalized()).toRotationMatrix();
    const Configuration q = testing::perturbed(
        a,
        mapped(a, [&](const Vec3& x) -> Vec3 { return turn * Vec3(1.1 * x.x() + 0.1 * x.z(), 0.95 * x.y(), x.z()); }),
        2e-4, 3);
    DofVector fa = DofVector::Zero(a.dofCount()), fb = DofVector::Zero(b.dofCount());
    const double ea = a.forceFields.front()->energyAndForce(q, fa), eb = b.forceFields.front()->energyAndForce(q, fb);
    const double force = (fa - fb).cwiseAbs().maxCoeff() / fb.cwiseAbs().maxCoeff();
    std::printf("hexahedron frame against HexahedronFEMForceField large: energy %.3e / %.3e J, force difference %.1e\n",
                ea, eb, force);
    EXPECT_NEAR(ea / eb, 1, 1e-12);
    EXPECT_LT(force, 1e-11);
}

/// The patch test of one kind: x = X + A X. Returns the largest deviation of
/// a quadrature point's engineering strain from sym(A)'s over |A|, and the
/// largest interior-node force over the largest force.
template <class Shape>
void patch(const test::ElementMesh& mesh, const test::HexBox& box, const Mat3& a, double& strainError,
           double& interiorForce) {
    using Iso = IsoparametricElement<Shape>;
    Vec6 expected;
    expected << a(0, 0), a(1, 1), a(2, 2), a(0, 1) + a(1, 0), a(1, 2) + a(2, 1), a(2, 0) + a(0, 2);
    strainError = 0;
    for (const auto& cell : mesh.cells) {
        typename Iso::Nodes x;
        Eigen::Matrix<double, 3 * Shape::nodes, 1> u;
        for (int n = 0; n < Shape::nodes; ++n) {
            x.col(n) = mesh.points[static_cast<std::size_t>(cell[n])];
            u.template segment<3>(3 * n) = a * x.col(n);
        }
        const Iso iso(x);
        for (std::size_t q = 0; q < iso.pointCount(); ++q)
            strainError = std::max(strainError, (iso.strainMap(q) * u - expected).cwiseAbs().maxCoeff() / a.norm());
    }
    auto sim = test::makeSimulation(scene(mesh, "LinearSmallStrainFEMForceField"));
    MechanicalSystem& system = test::firstSystem(*sim);
    const Configuration q = mapped(system, [&](const Vec3& x) -> Vec3 { return x + a * x; });
    DofVector f = DofVector::Zero(system.dofCount());
    system.forceFields.front()->addForce(q, f);
    double interior = 0;
    for (std::size_t p = 0; p < mesh.points.size(); ++p)
        if (p >= box.points.size() || box.interior(static_cast<int>(p))) // cell centres are interior too
            interior = std::max(interior, f.segment<3>(3 * static_cast<int>(p)).norm());
    interiorForce = interior / f.cwiseAbs().maxCoeff();
}

TEST(ElementFEM, PatchTestGivesAUniformStrainAndNoInteriorForce) {
    const test::HexBox box = test::hexBox(3, 3, 3, Vec3(0.03, 0.03, 0.03), 0.2);
    Mat3 a;
    a << 0.003, -0.001, 0.002, 0.0015, -0.002, 0.0005, -0.001, 0.0025, 0.001;
    for (const char* kind : kinds) {
        const test::ElementMesh mesh = test::elementMesh(kind, box);
        double strain = 0, interior = 0;
        const std::string k = kind;
        if (k == "Tetrahedron")
            patch<LinearTetrahedronShape>(mesh, box, a, strain, interior);
        else if (k == "Pyramid")
            patch<LinearPyramidShape>(mesh, box, a, strain, interior);
        else if (k == "Prism")
            patch<LinearPrismShape>(mesh, box, a, strain, interior);
        else
            patch<TrilinearHexahedronShape>(mesh, box, a, strain, interior);
        std::printf("patch %s: strain error %.2e, interior force %.2e\n", kind, strain, interior);
        EXPECT_LT(strain, 1e-11) << kind;
        EXPECT_LT(interior, 1e-11) << kind;
    }
}

/// |(-dE/dx) - (-Q K u)| / |Q K u| for one element at x = R (X + eps D X).
template <class Shape>
double sofaDifference(const typename IsoparametricElement<Shape>::Nodes& rest, bool affine, double eps,
                      bool affineMotion) {
    using Model = CorotatedElement<Shape::nodes>;
    const IsoparametricElement<Shape> iso(rest);
    const Model m(ElementRotation::Polar, rest, affine ? Model::affineFit(rest) : Model::rigidFit(rest),
                  iso.stiffness(1e5, 0.3));
    Mat3 d;
    d << 0.7, -0.3, 0.5, 0.2, -0.6, 0.4, -0.5, 0.9, 0.3;
    const Mat3 turn = Eigen::AngleAxisd(0.8, Vec3(1, 1, 0).normalized()).toRotationMatrix();
    // A non-affine part: each node moved by its own pseudo-random offset, of the element's size.
    typename Model::Nodes jitter;
    for (int a = 0; a < Shape::nodes; ++a)
        jitter.col(a) = 0.01 * Vec3(std::sin(3.1 * a + 1), std::cos(1.7 * a + 2), std::sin(2.3 * a + 0.5));
    const typename Model::Nodes x = turn * (rest + eps * (d * rest + (affineMotion ? 0.0 : 1.0) * jitter));
    typename Model::Vec gradient = Model::Vec::Zero();
    m.energyAndGradient(x, gradient);
    const typename Model::Vec sofa = m.sofaForce(x);
    return (-gradient - sofa).cwiseAbs().maxCoeff() / sofa.cwiseAbs().maxCoeff();
}

TEST(ElementFEM, CorotatedForceDiffersFromSofasByASecondOrderTerm) {
    Eigen::Matrix<double, 3, 6> prism;
    prism << 0, 0.02, 0.001, 0.001, 0.021, 0.0, 0, 0.002, 0.015, 0.001, 0.001, 0.016, 0, 0.001, -0.001, 0.012, 0.013,
        0.011;
    Eigen::Matrix<double, 3, 5> pyramid;
    pyramid << 0, 0.02, 0.021, -0.001, 0.01, 0, 0, 0.018, 0.017, 0.008, 0, 0.001, 0, -0.001, 0.014;
    for (bool affine : {false, true}) {
        const double p1 = sofaDifference<LinearPrismShape>(prism, affine, 1e-2, false),
                     p2 = sofaDifference<LinearPrismShape>(prism, affine, 1e-3, false);
        const double y1 = sofaDifference<LinearPyramidShape>(pyramid, affine, 1e-2, false),
                     y2 = sofaDifference<LinearPyramidShape>(pyramid, affine, 1e-3, false);
        const double exactPrism = sofaDifference<LinearPrismShape>(prism, affine, 1e-2, true),
                     exactPyramid = sofaDifference<LinearPyramidShape>(pyramid, affine, 1e-2, true);
        std::printf("%s fit: |f - f_SOFA| / |f_SOFA| prism %.2e, %.2e; pyramid %.2e, %.2e at strain 1e-2, 1e-3; "
                    "under an affine motion: prism %.2e, pyramid %.2e\n",
                    affine ? "affine" : "rigid", p1, p2, y1, y2, exactPrism, exactPyramid);
        EXPECT_LT(p1, 2e-2);
        EXPECT_LT(y1, 2e-2);
        EXPECT_NEAR(p2 / p1, 0.1, 0.03);
        EXPECT_NEAR(y2 / y1, 0.1, 0.03);
        if (affine) { // the affine fit is then exact, Q K u has no moment, and the forces are SOFA's
            EXPECT_LT(exactPrism, 1e-12);
            EXPECT_LT(exactPyramid, 1e-12);
        }
    }
}

// A dynamic run of each kind (CorotationalFEMForceField, FEMMass, a clamped
// face) allocates nothing once warmed up (MuJoCo's discipline, test_no_allocation.cpp).
TEST(ElementFEM, TimeStepsAllocateNothing) {
    const test::HexBox box = test::hexBox(3, 1, 1, Vec3(0.06, 0.02, 0.02), 0.1);
    for (const char* kind : kinds) {
        const test::ElementMesh mesh = test::elementMesh(kind, box);
        std::string fixed;
        for (int p : box.pointsOn(0, 0))
            fixed += std::to_string(p) + " ";
        auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 -9.81 0">
  <EulerImplicitSolver rayleighMass="0.1" rayleighStiffness="0.01"/> <CholmodSolver/>
  )" + mesh.topologyText() + R"(
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <NodalMassDensity property="1000"/>
  <FEMMass template="Vec3,)" + std::string(kind) +
                                        R"("/>
  <CorotationalFEMForceField template="Vec3,)" +
                                        kind + R"(" youngModulus="1e5" poissonRatio="0.3"/>
  <FixedProjectiveConstraint indices=")" +
                                        fixed + R"("/>
</Node>)");
        EXPECT_EQ(test::allocationsDuringSteps(*sim, 20), 0) << kind;
    }
}

} // namespace
} // namespace flexgraph
