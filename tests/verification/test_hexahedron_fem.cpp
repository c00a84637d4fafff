// HexahedronFEMForceField (small, large, polar): the finite-difference
// harness at large deformations of a distorted mesh; zero energy and force
// under rigid motions (large rotations too), where the stiffness is SOFA's
// R^T K R; how the force (-dE/dx) differs from SOFA's corotated force -Q K u
// (by O(|u|^2): a relative difference proportional to the strain); and the
// patch test (a homogeneous deformation gives a uniform strain and no force
// on interior nodes).

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "components/fem/CorotatedHexahedron.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/AllocationCounter.h"
#include "support/HexBox.h"
#include "support/MappedConfiguration.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

using fem::hex::CorotatedHexahedron;
using fem::hex::HexahedronMethod;
using fem::hex::Nodes;
using fem::hex::Vec24;

constexpr double youngModulus = 1e5, poissonRatio = 0.3, edge = 0.03; // Pa, -, m
const char* const methods[] = {"small", "large", "polar"};

HexahedronMethod methodOf(const std::string& m) {
    return m == "small" ? HexahedronMethod::Small : m == "large" ? HexahedronMethod::Large : HexahedronMethod::Polar;
}

std::string scene(const test::HexBox& mesh, const std::string& method) {
    return R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")" +
           mesh.positionText() + R"(" hexahedra=")" + mesh.hexahedraText() + R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <HexahedronFEMForceField name="fem" method=")" +
           method + R"(" youngModulus="1e5" poissonRatio="0.3"/>
</Node>)";
}

/// q with every point moved to map(rest point).
using test::mapped;

Nodes cellCorners(const test::HexBox& mesh, std::size_t e) {
    Nodes x;
    for (int a = 0; a < 8; ++a)
        x.col(a) = mesh.points[static_cast<std::size_t>(mesh.hexahedra[e][a])];
    return x;
}

/// The frames' first and second derivatives (AutoDiff for large, the implicit
/// function's closed form for polar) against central differences of the frame
/// and of its first derivatives.
TEST(HexahedronFEM, FrameDerivativesMatchFiniteDifferences) {
    using fem::hex::FrameDerivatives;
    using fem::hex::FrameMethod;
    using fem::hex::FrameSecondDerivatives;
    Mat3 m;
    m << 1.2, 0.3, -0.2, -0.4, 0.9, 0.25, 0.1, -0.3, 1.4; // stretched, sheared, turned
    const double h = 1e-6;
    for (FrameMethod method : {FrameMethod::Large, FrameMethod::Polar}) {
        FrameSecondDerivatives exact;
        fem::hex::frame(method, m, exact);
        double first = 0, second = 0;
        for (int k = 0; k < 9; ++k) {
            Mat3 step = Mat3::Zero();
            step(k % 3, k / 3) = h;
            const Mat3 fd = (fem::hex::frame(method, m + step) - fem::hex::frame(method, m - step)) / (2 * h);
            first = std::max(first, (fd - exact.d[k]).cwiseAbs().maxCoeff());
            FrameDerivatives plus, minus;
            fem::hex::frame(method, m + step, plus);
            fem::hex::frame(method, m - step, minus);
            for (int j = 0; j < 9; ++j)
                second =
                    std::max(second, ((plus.d[j] - minus.d[j]) / (2 * h) - exact.dd[j + 9 * k]).cwiseAbs().maxCoeff());
        }
        std::printf("%s frame: |dQ - fd| %.2e, |d2Q - fd| %.2e\n", method == FrameMethod::Large ? "large" : "polar",
                    first, second);
        EXPECT_LT(first, 1e-8);
        EXPECT_LT(second, 1e-7);
    }
}

TEST(HexahedronFEM, DerivativesMatchFiniteDifferences) {
    const test::HexBox mesh = test::hexBox(2, 2, 2, Vec3::Constant(edge), 0.15);
    const Mat3 turn = Eigen::AngleAxisd(1.1, Vec3(0.3, -1, 0.4).normalized()).toRotationMatrix();
    for (const char* method : methods) {
        SCOPED_TRACE(method);
        auto sim = test::makeSimulation(scene(mesh, method));
        MechanicalSystem& system = test::firstSystem(*sim);
        // Stretched 20 %, sheared, turned by 1.1 rad, then jittered by a fiftieth of a cell.
        const Configuration large = mapped(system, [&](const Vec3& x) -> Vec3 {
            return turn * Vec3(1.2 * x.x() + 0.15 * x.z(), 0.9 * x.y(), x.z() + 0.1 * x.x());
        });
        for (unsigned seed : {3u, 11u}) {
            const Configuration q = testing::perturbed(system, large, 3e-4, seed);
            const testing::DerivativeCheck r =
                testing::checkForceField(*system.forceFields.front(), system, q, {.step = 1e-8, .tolerance = 1e-5});
            EXPECT_TRUE(r.passed) << "seed " << seed << ": force " << r.forceError << ", stiffness " << r.stiffnessError
                                  << ", asymmetry " << r.symmetryError << ", combined " << r.combinedError << " at "
                                  << r.worst;
            std::printf("%s seed %u: force %.2e, stiffness %.2e, asymmetry %.2e\n", method, seed, r.forceError,
                        r.stiffnessError, r.symmetryError);
        }
    }
}

TEST(HexahedronFEM, RigidMotionsCarryNoEnergyOrForceAndTheStiffnessIsSofas) {
    const test::HexBox mesh = test::hexBox(2, 2, 2, Vec3::Constant(edge), 0.15);
    const Mat3 rotation = Eigen::AngleAxisd(2.1, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
    const Vec3 shift(0.4, -1.3, 2.2);
    for (const char* method : {"large", "polar"}) {
        SCOPED_TRACE(method);
        auto sim = test::makeSimulation(scene(mesh, method));
        MechanicalSystem& system = test::firstSystem(*sim);
        const ForceField& fem = *system.forceFields.front();
        // The scale: 1 % stretch along x.
        const Configuration stretched =
            mapped(system, [](const Vec3& x) -> Vec3 { return Vec3(1.01 * x.x(), x.y(), x.z()); });
        DofVector f = DofVector::Zero(system.dofCount());
        const double scaleEnergy = fem.energyAndForce(stretched, f);
        const double scaleForce = f.cwiseAbs().maxCoeff();

        const Configuration moved = mapped(system, [&](const Vec3& x) -> Vec3 { return rotation * x + shift; });
        f.setZero();
        const double e = fem.energyAndForce(moved, f);
        EXPECT_LT(std::abs(e), 1e-12 * scaleEnergy);
        EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-9 * scaleForce);

        // There the Hessian is SOFA's stiffness: each element's R^T K R (K of the rest frame).
        DenseAccumulator k(system.dofCount());
        fem.addStiffness(moved, k, 1.0);
        Eigen::MatrixXd sofa = Eigen::MatrixXd::Zero(system.dofCount(), system.dofCount());
        for (std::size_t el = 0; el < mesh.hexahedra.size(); ++el) {
            const Nodes rest = cellCorners(mesh, el);
            const CorotatedHexahedron h(methodOf(method), rest, youngModulus, poissonRatio);
            const Mat3 r = h.rotation(rotation * rest);
            for (int a = 0; a < 8; ++a)
                for (int b = 0; b < 8; ++b)
                    sofa.block<3, 3>(3 * mesh.hexahedra[el][a], 3 * mesh.hexahedra[el][b]) +=
                        r * h.stiffness().block<3, 3>(3 * a, 3 * b) * r.transpose();
        }
        const double difference = (k.matrix - sofa).cwiseAbs().maxCoeff() / sofa.cwiseAbs().maxCoeff();
        EXPECT_LT(difference, 1e-12);
        std::printf("%s: rigid energy %.2e J (1 %% stretch: %.2e J), force %.2e N (%.2e N), |H - R^T K R| %.2e\n",
                    method, e, scaleEnergy, f.cwiseAbs().maxCoeff(), scaleForce, difference);
    }
}

TEST(HexahedronFEM, SmallIsLinearElasticityAndNotRotationInvariant) {
    const test::HexBox mesh = test::hexBox(2, 2, 2, Vec3::Constant(edge), 0.15);
    auto sim = test::makeSimulation(scene(mesh, "small"));
    MechanicalSystem& system = test::firstSystem(*sim);
    const ForceField& fem = *system.forceFields.front();
    const Configuration shifted = mapped(system, [](const Vec3& x) -> Vec3 { return x + Vec3(0.3, -0.2, 0.1); });
    const Configuration stretched =
        mapped(system, [](const Vec3& x) -> Vec3 { return Vec3(1.01 * x.x(), x.y(), x.z()); });
    const Mat3 quarter = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
    const Configuration turned = mapped(system, [&](const Vec3& x) -> Vec3 { return quarter * x; });
    EXPECT_LT(fem.energy(shifted), 1e-12 * fem.energy(stretched));
    // Linear: a quarter turn strains it (by far more than the stretch does).
    EXPECT_GT(fem.energy(turned), 100 * fem.energy(stretched));
}

/// The element's force -dE/dx against SOFA's -Q K u at x = R (X + eps D X):
/// max difference over max force, which is quadratic in u over linear in u.
double sofaDifference(HexahedronMethod method, const Nodes& rest, double eps) {
    const CorotatedHexahedron h(method, rest, youngModulus, poissonRatio);
    Mat3 d;
    d << 0.7, -0.3, 0.5, 0.2, -0.6, 0.4, -0.5, 0.9, 0.3; // a general gradient: stretch, shear and spin
    const Mat3 turn = Eigen::AngleAxisd(0.8, Vec3(1, 1, 0).normalized()).toRotationMatrix();
    const Nodes x = turn * (rest + eps * d * rest);
    Vec24 gradient;
    h.energyAndGradient(x, gradient);
    const Vec24 sofa = h.sofaForce(x);
    return (-gradient - sofa).cwiseAbs().maxCoeff() / sofa.cwiseAbs().maxCoeff();
}

TEST(HexahedronFEM, ForceDiffersFromSofasByASecondOrderTerm) {
    const test::HexBox mesh = test::hexBox(1, 1, 1, Vec3(0.02, 0.01, 0.015), 0);
    Nodes rest = cellCorners(mesh, 0);
    rest.col(6) += Vec3(0.003, -0.002, 0.002); // a distorted cell
    rest.col(1) += Vec3(0.001, 0.001, -0.001);
    for (HexahedronMethod method : {HexahedronMethod::Large, HexahedronMethod::Polar}) {
        const double coarse = sofaDifference(method, rest, 1e-2), fine = sofaDifference(method, rest, 1e-3),
                     finer = sofaDifference(method, rest, 1e-4);
        std::printf("%s: |f - f_SOFA| / |f_SOFA| = %.3e, %.3e, %.3e at strain 1e-2, 1e-3, 1e-4\n",
                    method == HexahedronMethod::Large ? "large" : "polar", coarse, fine, finer);
        // Proportional to the strain: a tenth of it at a tenth of the strain, and below the strain itself.
        EXPECT_LT(coarse, 1e-2);
        EXPECT_NEAR(fine / coarse, 0.1, 0.03);
        EXPECT_NEAR(finer / fine, 0.1, 0.03);
    }
}

/// Why SOFA's force needs replacing: its Jacobian is not symmetric away from
/// rest (it is no gradient), while the energy's Hessian is by construction.
TEST(HexahedronFEM, SofasForceIsNotAGradient) {
    const test::HexBox mesh = test::hexBox(1, 1, 1, Vec3(0.02, 0.01, 0.015), 0);
    const Nodes rest = cellCorners(mesh, 0);
    Mat3 d;
    d << 0.7, -0.3, 0.5, 0.2, -0.6, 0.4, -0.5, 0.9, 0.3;
    const Nodes x = rest + 0.05 * d * rest;
    for (HexahedronMethod method : {HexahedronMethod::Large, HexahedronMethod::Polar}) {
        const CorotatedHexahedron h(method, rest, youngModulus, poissonRatio);
        fem::hex::Mat24 jacobian;
        const double step = 1e-9;
        for (int k = 0; k < 24; ++k) {
            Nodes plus = x, minus = x;
            plus(k % 3, k / 3) += step;
            minus(k % 3, k / 3) -= step;
            jacobian.col(k) = (h.sofaForce(plus) - h.sofaForce(minus)) / (2 * step);
        }
        const double asymmetry =
            (jacobian - jacobian.transpose()).cwiseAbs().maxCoeff() / jacobian.cwiseAbs().maxCoeff();
        std::printf("%s: SOFA's force Jacobian at 5 %% strain: asymmetry %.2e of its largest entry\n",
                    method == HexahedronMethod::Large ? "large" : "polar", asymmetry);
        EXPECT_GT(asymmetry, 1e-3); // far above the differences' round-off (~1e-6)
    }
}

/// Patch test: x = F X gives each element the strain of F and no force on
/// the interior nodes. Returns max |interior force| / max |force| and the
/// largest deviation of an element's strain (back in the world) from
/// sym(F - I) over |sym(F - I)|, F = I + a (meaningful for small a).
void patch(const test::HexBox& mesh, const char* method, const Mat3& a, double& interiorForce, double& strainError) {
    auto sim = test::makeSimulation(scene(mesh, method));
    MechanicalSystem& system = test::firstSystem(*sim);
    const Configuration q = mapped(system, [&](const Vec3& x) -> Vec3 { return x + a * x; });
    DofVector f = DofVector::Zero(system.dofCount());
    system.forceFields.front()->addForce(q, f);
    double interior = 0;
    for (std::size_t p = 0; p < mesh.points.size(); ++p)
        if (mesh.interior(static_cast<int>(p)))
            interior = std::max(interior, f.segment<3>(3 * static_cast<int>(p)).norm());
    interiorForce = interior / f.cwiseAbs().maxCoeff();
    const Mat3 strain = 0.5 * (a + a.transpose());
    strainError = 0;
    for (std::size_t e = 0; e < mesh.hexahedra.size(); ++e) {
        const Nodes rest = cellCorners(mesh, e);
        const CorotatedHexahedron h(methodOf(method), rest, youngModulus, poissonRatio);
        const Nodes x = rest + a * rest;
        const Mat3 restFrame = h.rotation(rest); // the local strain is in the rest frame
        for (const Vec3& xi : fem::hex::gaussPoints()) {
            const Vec6 v = h.corotatedStrain(x, xi);
            Mat3 local;
            local << v[0], v[3] / 2, v[5] / 2, v[3] / 2, v[1], v[4] / 2, v[5] / 2, v[4] / 2, v[2];
            const Mat3 world = restFrame * local * restFrame.transpose();
            strainError = std::max(strainError, (world - strain).cwiseAbs().maxCoeff() / strain.cwiseAbs().maxCoeff());
        }
    }
}

TEST(HexahedronFEM, PatchTest) {
    Mat3 a;
    a << 0.6, 0.2, -0.3, 0.1, -0.4, 0.5, 0.3, 0.2, 0.8;
    const test::HexBox regular = test::hexBox(3, 3, 3, Vec3::Constant(edge), 0);
    const test::HexBox distorted = test::hexBox(3, 3, 3, Vec3::Constant(edge), 0.15);
    for (const char* method : methods) {
        SCOPED_TRACE(method);
        double force = 0, strain = 0;
        patch(distorted, method, 1e-3 * a, force, strain);
        std::printf("%s, distorted mesh, |F - I| ~ 1e-3: interior force %.2e, strain deviation %.2e\n", method, force,
                    strain);
        if (std::string(method) == "small") { // linear elasticity passes it exactly on any mesh
            EXPECT_LT(force, 1e-10);
            EXPECT_LT(strain, 1e-10);
        } else { // frames differ from cell to cell by O(|F - I|)
            EXPECT_LT(force, 1e-2);
            EXPECT_LT(strain, 1e-2);
            // On a regular mesh every cell has the same frame: exact at any deformation, 0.9 rad turn included.
            const Mat3 turn = Eigen::AngleAxisd(0.9, Vec3(2, -1, 1).normalized()).toRotationMatrix();
            patch(regular, method, turn * (Mat3::Identity() + 0.1 * a) - Mat3::Identity(), force, strain);
            std::printf("%s, regular mesh, 10 %% strain turned 0.9 rad: interior force %.2e\n", method, force);
            EXPECT_LT(force, 1e-10);
        }
    }
}

/// SOFA's GPU and drawing fields load with a notice each; HexahedralFEMForceField runs on a grid.
TEST(HexahedronFEM, SofaOnlyFieldsAreAcceptedWithNotices) {
    const std::string dir = test::temporaryFolder("hexahedron-fields");
    test::writeFile(dir + "/scene.xml", R"(<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <RegularGridTopology name="grid" n="3 2 2" min="0 0 0" max="2 1 1"/>
  <MechanicalObject name="dofs"/>
  <HexahedronFEMForceField name="fem" template="Vec3" youngModulus="1e5" poissonRatio="0.3" drawing="false"
                           drawPercentageOffset="0.1" gatherPt="8" gatherBsize="16" updateStiffnessMatrix="false"/>
  <HexahedralFEMForceField name="other" method="polar" youngModulus="2e5" poissonRatio="0.2"/>
</Node>)");
    const test::CommandResult r = test::runFlexgraph("check '" + dir + "/scene.xml'");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    for (const char* notice : {"'drawing' is a display-only attribute", "'drawPercentageOffset' is a display-only",
                               "gatherPt has no effect", "gatherBsize has no effect"})
        EXPECT_NE(r.output.find(notice), std::string::npos) << notice << " in " << r.output;
}

/// A warmed-up time step allocates nothing (frames, their derivatives and
/// the element matrices are fixed-size), for each method.
TEST(HexahedronFEM, NoAllocationInATimeStep) {
    for (const char* method : methods) {
        SCOPED_TRACE(method);
        auto sim = test::makeSimulation(std::string(R"(<Node name="root" gravity="0 -9.81 0">
  <EulerImplicitSolver rayleighMass="0.1" rayleighStiffness="0.01"/> <CholmodSolver/>
  <RegularGridTopology name="grid" n="3 3 5" min="0 0 0" max="0.1 0.1 0.4"/>
  <MechanicalObject name="dofs"/>
  <UniformMass totalMass="1"/>
  <HexahedronFEMForceField method=")") + method +
                                        R"(" youngModulus="1e5" poissonRatio="0.3"/>
  <FixedProjectiveConstraint indices="0 1 2 3 4 5 6 7 8"/>
</Node>)");
        EXPECT_EQ(test::allocationsDuringSteps(*sim, 10), 0);
    }
}

} // namespace
} // namespace flexgraph
