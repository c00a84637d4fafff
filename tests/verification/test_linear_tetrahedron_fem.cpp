// TetrahedronFEMForceField (SOFA's linear tetrahedron) for each method:
// the derivative harness (force = -dE/dx, stiffness = dforce/dx, symmetric),
// also through an inverted element for svd; zero energy and force under rigid
// motions (small: under translations only, and shown not rotation invariant);
// the patch test (x = F0 X + b gives every element F = F0, one stress, the
// energy W(F0) V and no force on interior nodes); the exact corotated energy's
// closed forms; and how `large` (evaluated as polar) differs from SOFA's
// Gram-Schmidt-frame force, written out here from SOFA's definition.

#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "components/fem/material/CorotatedElastic.h"
#include "components/fem/material/SmallStrainElastic.h"
#include "framework/core/Error.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/MappedConfiguration.h"
#include "support/TestScene.h"
#include "support/TetBox.h"

namespace flexgraph {
namespace {

constexpr double young = 2e5, poisson = 0.3; // Pa
const double mu = young / (2 * (1 + poisson)), lambda = young * poisson / ((1 + poisson) * (1 - 2 * poisson));
const test::TetBox box = test::tetBox(3, 3, 3, Vec3(0.03, 0.03, 0.03)); // 162 tetrahedra, 8 interior nodes

std::string scene(const std::string& method, const std::string& extra = "") {
    return R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")" +
           box.positionText() + R"(" tetrahedra=")" + box.tetrahedraText() + R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronFEMForceField name="fem" method=")" +
           method + "\" youngModulus=\"" + std::to_string(young) + "\" poissonRatio=\"" + std::to_string(poisson) +
           "\" " + extra + R"(/>
</Node>)";
}

using test::mapped;

double boxVolume() {
    return 0.03 * 0.03 * 0.03;
}

const std::vector<std::string> methods = {"small", "polar", "svd", "large"};

TEST(LinearTetrahedronFEM, DerivativesMatchFiniteDifferences) {
    const Mat3 rotation = Eigen::AngleAxisd(0.9, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
    for (const std::string& method : methods) {
        SCOPED_TRACE(method);
        auto sim = test::makeSimulation(scene(method));
        MechanicalSystem& system = test::firstSystem(*sim);
        // Rotated by 0.9 rad, stretched 20 % and sheared, jittered by a tenth of an element.
        const Configuration large = mapped(system, [&](const Vec3& x) -> Vec3 {
            return rotation * Vec3(1.2 * x.x() + 0.15 * x.z(), 0.9 * x.y(), x.z() + 0.1 * x.y());
        });
        for (unsigned seed = 1; seed <= 2; ++seed) {
            const Configuration q = testing::perturbed(system, large, 1e-3, seed);
            const testing::DerivativeCheck r =
                testing::checkForceField(*system.forceFields.front(), system, q, {.step = 1e-8, .tolerance = 1e-5});
            EXPECT_TRUE(r.passed) << "force " << r.forceError << ", stiffness " << r.stiffnessError << ", asymmetry "
                                  << r.symmetryError << ", combined " << r.combinedError << " at " << r.worst;
        }
    }
}

// svd: an element pushed through its opposite face keeps a finite energy and
// exact derivatives; polar calls the same configuration invalid and says where.
TEST(LinearTetrahedronFEM, SvdHandlesAnInvertedElementPolarRefusesIt) {
    for (const std::string& method : {std::string("svd"), std::string("polar")}) {
        auto sim = test::makeSimulation(scene(method));
        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration q;
        system.restConfiguration(q);
        const Index corner = box.node(0, 0, 0); // in one tetrahedron only: push it through that one's far face
        q.q[3 * corner] += 0.015, q.q[3 * corner + 1] += 0.015, q.q[3 * corner + 2] += 0.015;
        const ForceField& fem = *system.forceFields.front();
        const double e = fem.energy(q);
        if (method == "polar") {
            EXPECT_TRUE(std::isinf(e));
            EXPECT_NE(fem.explainInvalid(q).find("inverted or flat"), std::string::npos) << fem.explainInvalid(q);
            continue;
        }
        ASSERT_TRUE(std::isfinite(e));
        const testing::DerivativeCheck r = testing::checkForceField(fem, system, testing::perturbed(system, q, 1e-4, 5),
                                                                    {.step = 1e-8, .tolerance = 1e-5});
        EXPECT_TRUE(r.passed) << "force " << r.forceError << ", stiffness " << r.stiffnessError << " at " << r.worst;
        // The inverted element pushes its corner back towards the rest side.
        DofVector f = DofVector::Zero(system.dofCount());
        fem.addForce(q, f);
        EXPECT_LT(f.segment<3>(3 * static_cast<int>(corner)).sum(), 0.0);
    }
}

TEST(LinearTetrahedronFEM, RigidMotionsCarryNoEnergyOrForce) {
    const Mat3 rotation = Eigen::AngleAxisd(2.1, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
    const Vec3 shift(0.3, -1, 2);
    for (const std::string& method : methods) {
        SCOPED_TRACE(method);
        auto sim = test::makeSimulation(scene(method));
        MechanicalSystem& system = test::firstSystem(*sim);
        const ForceField& fem = *system.forceFields.front();
        const auto check = [&](const Configuration& q, bool expectZero, const char* what) {
            DofVector f = DofVector::Zero(system.dofCount());
            fem.addForce(q, f);
            const double e = fem.energy(q), fmax = f.lpNorm<Eigen::Infinity>();
            std::printf("%s, %s: energy %.3e J, max |f| %.3e N\n", method.c_str(), what, e, fmax);
            if (expectZero) {
                EXPECT_NEAR(e, 0.0, 1e-14) << what;
                EXPECT_LT(fmax, 1e-9) << what; // against ~1 N at a 1 % strain
            } else {
                // small on a rotation by 2.1 rad: eps = sym(R) - I, an energy of order mu V.
                EXPECT_GT(e, 0.1 * mu * boxVolume()) << what;
                EXPECT_GT(fmax, 1.0) << what;
            }
        };
        check(mapped(system, [&](const Vec3& x) -> Vec3 { return x + shift; }), true, "translation");
        check(mapped(system, [&](const Vec3& x) -> Vec3 { return rotation * x + shift; }), method != "small",
              "rotation");
    }
}

// Patch test: a homogeneous deformation x = F0 X + b.
TEST(LinearTetrahedronFEM, PatchTestHomogeneousDeformation) {
    Mat3 f0;
    f0 << 1.02, 0.01, 0, 0, 0.99, 0.005, 0.002, 0, 1.01;
    const Mat3 turn = Eigen::AngleAxisd(0.4, Vec3(0, 0, 1)).toRotationMatrix();
    for (const std::string& method : methods) {
        SCOPED_TRACE(method);
        // The corotated methods are tested on a rotated patch too (x = R F0 X + b).
        const Mat3 F = method == "small" ? f0 : Mat3(turn * f0);
        auto sim = test::makeSimulation(scene(method, "computeVonMisesStress=\"2\""));
        MechanicalSystem& system = test::firstSystem(*sim);
        const Configuration q = mapped(system, [&](const Vec3& x) -> Vec3 { return F * x + Vec3(0.1, 0.2, 0.3); });
        const ForceField& fem = *system.forceFields.front();
        const double w = method == "small" ? fem::SmallStrainElastic{mu, lambda}.energy(F)
                                           : fem::CorotatedElastic{mu, lambda, false}.energy(F);
        EXPECT_NEAR(fem.energy(q), w * boxVolume(), 1e-12 * w * boxVolume());

        DofVector f = DofVector::Zero(system.dofCount());
        fem.addForce(q, f);
        const double scale = f.lpNorm<Eigen::Infinity>();
        EXPECT_GT(scale, 0.1); // N: the patch is loaded
        for (int k = 1; k < 3; ++k)
            for (int j = 1; j < 3; ++j)
                for (int i = 1; i < 3; ++i)
                    EXPECT_LT(f.segment<3>(3 * box.node(i, j, k)).norm(), 1e-11 * scale)
                        << "interior node " << i << j << k;
        // One stress in every element: vonMisesPerElement (Green strain) after publishing q.
        system.publish(q, DofVector::Zero(system.dofCount()));
        const auto* field = test::findByPath(sim->root(), "/root/fem")->findField("vonMisesPerElement");
        std::istringstream values(field->text());
        std::vector<double> vm;
        for (double v; values >> v;)
            vm.push_back(v);
        ASSERT_EQ(vm.size(), box.tetrahedra.size());
        for (double v : vm)
            EXPECT_NEAR(v, vm.front(), 1e-9 * vm.front());
    }
}

// The material's closed forms: P = 2 mu (F - R) + lambda tr(R^T F - I) R
// (SOFA's corotated force per unit volume), and small strain equals polar to
// first order.
TEST(LinearTetrahedronFEM, CorotatedStressIsTheRotatedLinearStress) {
    Mat3 F;
    F << 1.1, 0.2, -0.1, 0.05, 0.9, 0.3, -0.2, 0.1, 1.3;
    const fem::CorotatedElastic m{mu, lambda, false};
    const Eigen::JacobiSVD<Mat3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Mat3 R = svd.matrixU() * svd.matrixV().transpose(); // det F > 0: a rotation
    ASSERT_GT(R.determinant(), 0);
    const Mat3 expected = 2 * mu * (F - R) + lambda * (R.transpose() * F - Mat3::Identity()).trace() * R;
    EXPECT_LT((m.stress(F) - expected).norm(), 1e-10 * expected.norm());
    // Hooke's law on the rotated-back strain: R sigma(R^T F - I), sigma the small-strain stress.
    const fem::SmallStrainElastic linear{mu, lambda};
    EXPECT_LT((m.stress(F) - R * linear.stress(R.transpose() * F)).norm(), 1e-10 * expected.norm());
    // Near F = I both materials agree to first order in the strain.
    Mat3 h;
    h << 0.3, -0.1, 0.2, 0.05, -0.2, 0.1, 0.4, 0.0, 0.1;
    for (double t : {1e-3, 1e-4}) {
        const Mat3 Ft = Mat3::Identity() + t * h;
        const double gap = (m.stress(Ft) - linear.stress(Ft)).norm() / linear.stress(Ft).norm();
        std::printf("strain %.0e: |P_polar - P_small| / |P_small| = %.3e\n", t, gap);
        EXPECT_LT(gap, 2 * t);
    }
}

// SOFA's `large` force, written out from its definition: R from the
// Gram-Schmidt frame of edges x1-x0 and x2-x0 (rows ex, ey, ez), f = R^T K
// (R x - R0 X) with K the linear element stiffness in the rest frame. flexgraph
// evaluates `large` as the polar energy. The two are equal on rigid motions and
// to first order in the strain; the gap is of second order.
Mat3 gramSchmidtFrame(const Vec3& e1, const Vec3& e2) {
    const Vec3 x = e1.normalized();
    const Vec3 z = x.cross(e2).normalized();
    Mat3 r;
    r.row(0) = x, r.row(1) = z.cross(x), r.row(2) = z;
    return r;
}

TEST(LinearTetrahedronFEM, LargeDiffersFromSofasFrameForceAtSecondOrder) {
    // One element with an irregular rest shape, so that no frame is special.
    const std::array<Vec3, 4> X = {Vec3(0, 0, 0), Vec3(1, 0.1, 0), Vec3(0.2, 0.9, 0.1), Vec3(0.1, 0.3, 1.2)};
    Mat3 dm;
    for (int a = 0; a < 3; ++a)
        dm.col(a) = X[a + 1] - X[0];
    const Mat3 dmInverse = dm.inverse();
    const double volume = dm.determinant() / 6;
    const fem::SmallStrainElastic linear{mu, lambda};
    const fem::CorotatedElastic polar{mu, lambda, false};
    // Nodal forces of stress P: f_a = -V P Dm^-T g_a.
    const auto nodal = [&](const Mat3& P) {
        Eigen::Matrix<double, 3, 4> f;
        const Mat3 h = -volume * P * dmInverse.transpose();
        f.rightCols<3>() = h;
        f.col(0) = -h.rowwise().sum();
        return f;
    };
    const Mat3 R0 = gramSchmidtFrame(X[1] - X[0], X[2] - X[0]);
    const Mat3 turn = Eigen::AngleAxisd(1.3, Vec3(0.3, -1, 0.2).normalized()).toRotationMatrix();
    Mat3 h;
    h << 0.3, -0.1, 0.2, 0.05, -0.2, 0.1, 0.4, 0.0, 0.1;
    for (double t : {0.0, 1e-2, 1e-3}) {
        const Mat3 F = turn * (Mat3::Identity() + t * h);
        std::array<Vec3, 4> x;
        for (int a = 0; a < 4; ++a)
            x[a] = F * X[a];
        // SOFA: the rotation taking the rest frame to the current one is R^T R0 (world to world).
        const Mat3 Rsofa = gramSchmidtFrame(x[1] - x[0], x[2] - x[0]).transpose() * R0;
        const Eigen::Matrix<double, 3, 4> fSofa = Rsofa * nodal(linear.stress(Rsofa.transpose() * F));
        const Eigen::Matrix<double, 3, 4> fOurs = nodal(polar.stress(F));
        const double scale = std::max(fOurs.norm(), 1e-300);
        const double gap = (fOurs - fSofa).norm();
        std::printf("strain %.0e: |f_large - f_SOFA large| = %.3e N, relative %.3e\n", t, gap, gap / scale);
        if (t == 0) {
            EXPECT_LT(gap, 1e-9 * mu * volume); // both vanish on a rigid motion
        } else {
            EXPECT_GT(gap / scale, 0.05 * t); // a real, first-order-in-t relative gap (second order in force)
            EXPECT_LT(gap / scale, 3 * t);
        }
    }
}

} // namespace
} // namespace flexgraph

namespace flexgraph {
namespace {

// On a RegularGridTopology alone the element splits the cells as SOFA's
// TetrahedronFEMForceField does, which is Hexa2TetraTopologicalMapping with
// swapping: the same tetrahedra in the same order, so the same energy, force
// and stiffness at any configuration.
TEST(LinearTetrahedronFEM, SplitsAGridAsHexa2TetraWithSwapping) {
    const std::string head = R"(<Node name="root" gravity="0 0 0"><StaticSolver/> <SparseLDLSolver/>
  <RegularGridTopology name="grid" min="0 0 0" max="0.04 0.03 0.05" n="5 4 6"/>
  <MechanicalObject name="dofs"/>)";
    const std::string fem =
        R"(<TetrahedronFEMForceField youngModulus="1e5" poissonRatio="0.35" method="polar"/></Node>)";
    auto alone = test::makeSimulation(head + fem);
    auto mapped = test::makeSimulation(head + R"(<TetrahedronSetTopologyContainer name="tetrahedra"/>
  <Hexa2TetraTopologicalMapping input="@grid" output="@tetrahedra" swapping="true"/>)" +
                                       fem);
    MechanicalSystem& a = test::firstSystem(*alone);
    MechanicalSystem& b = test::firstSystem(*mapped);
    Configuration rest;
    a.restConfiguration(rest);
    const Configuration q = testing::perturbed(a, rest, 2e-3, 11);
    DofVector fa = DofVector::Zero(a.dofCount()), fb = DofVector::Zero(b.dofCount());
    EXPECT_EQ(a.forceFields.front()->energyAndForce(q, fa), b.forceFields.front()->energyAndForce(q, fb));
    EXPECT_EQ(fa, fb);
    EXPECT_GT(fa.norm(), 0.0);
}

} // namespace
} // namespace flexgraph

namespace flexgraph {
namespace {

// A static solve from a configuration with an inverted element: svd's energy
// is finite there and Newton brings the element back to its rest shape;
// polar's is infinite, and the solve fails with the element named.
TEST(LinearTetrahedronFEM, InvertedStartSvdRecoversPolarNamesTheElement) {
    for (const std::string method : {"svd", "polar"}) {
        const std::string xml = R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" tetrahedra="0 1 2 3  1 2 3 4"/>
  <MechanicalObject name="dofs" rest_position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1"
                    position="0.6 0.6 0.6  1 0 0  0 1 0  0 0 1  1 1 1"/>
  <FixedProjectiveConstraint indices="1 2 3"/>
  <TetrahedronFEMForceField name="fem" method=")" +
                                method +
                                R"(" youngModulus="1e4" poissonRatio="0.3"/>
</Node>)";
        auto sim = test::makeSimulation(xml);
        if (method == "polar") {
            try {
                sim->step();
                ADD_FAILURE() << "polar solved from an inverted element";
            } catch (const SceneError& e) {
                EXPECT_NE(std::string(e.what()).find("tetrahedron 0 (nodes 0 1 2 3) is inverted or flat"),
                          std::string::npos)
                    << e.what();
            }
            continue;
        }
        sim->step();
        const auto* field = test::findByPath(sim->root(), "/root/dofs")->findField("position");
        std::istringstream values(field->text());
        Vec3 x0;
        values >> x0.x() >> x0.y() >> x0.z();
        EXPECT_LT(x0.norm(), 1e-9) << field->text();
    }
}

} // namespace
} // namespace flexgraph
