// How the corotated membrane's `large` relates to SOFA's (docs/verification.md,
// "Membranes and bending springs"). SOFA's TriangularFEMForceField and
// TriangleFEMForceField compute, per triangle, as their documentation and
// TriangleFEMUtils describe (written again here, from that description):
//   a frame R: x axis along the current edge b - a, z the normal, y = z x x;
//   local current corners b' = R (b - a) = (l, 0), c' = R (c - a), the rest
//   ones B', C' in the rest triangle's own frame;
//   the displacement D = (0, 0, B'x - b'x, 0, C'x - c'x, C'y - c'y);
//   the strain-displacement matrix J (6 x 3) of the current local triangle;
//   strain J^T D, stress K J^T D (K the plane-stress matrix times the rest
//   area), local forces J K J^T D, turned back by R^T.
// That force has no energy. Checked here: it vanishes at rest and under rigid
// motions; its linearisation at rest is this element's stiffness there; away
// from rest the two forces differ by a relative O(strain); SOFA's depends on
// which corner comes first and its Jacobian is not symmetric (no energy has it
// as gradient), while this element's is symmetric and the same for any order.

#include <cmath>
#include <cstdio>
#include <functional>

#include <gtest/gtest.h>

#include "framework/linalg/MatrixAccumulator.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

using Corners = std::array<Vec3, 3>;
using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

const double young = 1000, poisson = 0.3;

Mat3 sofaFrame(const Corners& p) {
    const Vec3 ex = (p[1] - p[0]).normalized();
    const Vec3 ez = ex.cross(p[2] - p[0]).normalized();
    const Vec3 ey = ez.cross(ex);
    Mat3 r;
    r.row(0) = ex;
    r.row(1) = ey;
    r.row(2) = ez;
    return r;
}

/// SOFA's `large` force on the three corners (N), from the description above.
Vec9 sofaLargeForce(const Corners& rest, const Corners& x) {
    const Mat3 R0 = sofaFrame(rest), R = sofaFrame(x);
    const Vec3 B0 = R0 * (rest[1] - rest[0]), C0 = R0 * (rest[2] - rest[0]);
    const Vec3 b = R * (x[1] - x[0]), c = R * (x[2] - x[0]);
    Eigen::Matrix<double, 6, 1> D;
    D << 0, 0, B0.x() - b.x(), 0, C0.x() - c.x(), C0.y() - c.y();
    const double det = b.x() * c.y();
    Eigen::Matrix<double, 6, 3> J = Eigen::Matrix<double, 6, 3>::Zero();
    J(0, 0) = J(1, 2) = -c.y() / det;
    J(0, 2) = J(1, 1) = (c.x() - b.x()) / det;
    J(2, 0) = J(3, 2) = c.y() / det;
    J(2, 2) = J(3, 1) = -c.x() / det;
    J(4, 2) = J(5, 1) = b.x() / det;
    Mat3 K;
    K << 1, poisson, 0, poisson, 1, 0, 0, 0, (1 - poisson) / 2;
    K *= young / (1 - poisson * poisson) * 0.5 * B0.x() * C0.y(); // times the rest area
    const Eigen::Matrix<double, 6, 1> local = J * (K * (J.transpose() * D));
    Vec9 f;
    for (int a = 0; a < 3; ++a)
        f.segment<3>(3 * a) = R.transpose() * Vec3(local[2 * a], local[2 * a + 1], 0);
    return f;
}

const Corners restCorners{Vec3(0.1, 0.2, -0.1), Vec3(0.5, 0.25, 0.05), Vec3(0.2, 0.6, 0.1)};

/// One TriangularFEMForceField triangle with the corners in `order`.
struct OneTriangle {
    std::unique_ptr<Simulation> sim;
    const ForceField* fem = nullptr;
    MechanicalSystem* system = nullptr;

    explicit OneTriangle(const char* order = "0 1 2") {
        std::string points;
        for (const Vec3& p : restCorners)
            points += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "  ";
        sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")" +
                                   points + "\" triangles=\"" + order +
                                   R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangularFEMForceField name="fem" youngModulus="1000" poissonRatio="0.3"/>
</Node>)");
        system = &test::firstSystem(*sim);
        fem = system->forceFields.front();
    }
    Corners rest() const {
        Configuration q;
        system->restConfiguration(q);
        Corners c;
        for (int a = 0; a < 3; ++a)
            c[a] = Vec3(q.q[3 * a], q.q[3 * a + 1], q.q[3 * a + 2]);
        return c;
    }
    Vec9 force(const Corners& x) const {
        Configuration q;
        system->restConfiguration(q);
        for (int a = 0; a < 3; ++a)
            for (int k = 0; k < 3; ++k)
                q.q[3 * a + k] = x[a][k];
        DofVector f = DofVector::Zero(9);
        fem->addForce(q, f);
        return f;
    }
    Mat9 stiffness(const Corners& x) const {
        Configuration q;
        system->restConfiguration(q);
        for (int a = 0; a < 3; ++a)
            for (int k = 0; k < 3; ++k)
                q.q[3 * a + k] = x[a][k];
        DenseAccumulator k(9);
        fem->addStiffness(q, k, 1.0);
        return k.matrix;
    }
};

/// The corners moved by x = Q (X + eps H (X - X0)) + c: an in-plane strain whose
/// principal axes are not along the first edge, then a rigid motion.
Corners deformed(const Corners& rest, double eps) {
    const Vec3 n = (rest[1] - rest[0]).cross(rest[2] - rest[0]).normalized();
    const Vec3 e1 = (rest[2] - rest[0]).normalized(), e2 = n.cross(e1);
    const Mat3 H =
        0.8 * e1 * e1.transpose() - 0.3 * e2 * e2.transpose() + 0.5 * (e1 * e2.transpose() + e2 * e1.transpose());
    const Mat3 Q = Eigen::AngleAxisd(1.2, Vec3(0.2, -1, 0.4).normalized()).toRotationMatrix();
    Corners x;
    for (int a = 0; a < 3; ++a)
        x[a] = Q * (rest[a] + eps * H * (rest[a] - rest[0])) + Vec3(0.3, 0.1, -0.2);
    return x;
}

Mat9 jacobianOf(const std::function<Vec9(const Corners&)>& force, const Corners& x, double h) {
    Mat9 j;
    for (int k = 0; k < 9; ++k) {
        Corners up = x, down = x;
        up[k / 3][k % 3] += h;
        down[k / 3][k % 3] -= h;
        j.col(k) = (force(up) - force(down)) / (2 * h);
    }
    return j;
}

TEST(MembraneSofaLarge, SameLinearisationAtRest) {
    const OneTriangle one;
    const Corners rest = one.rest();
    EXPECT_LT(sofaLargeForce(rest, rest).norm(), 1e-12);
    const Mat9 sofa = -jacobianOf([&](const Corners& x) { return sofaLargeForce(rest, x); }, rest, 1e-7);
    const Mat9 ours = one.stiffness(rest);
    std::printf("stiffness at rest: |K_sofa - K| / |K| = %.2e\n", (sofa - ours).norm() / ours.norm());
    EXPECT_LT((sofa - ours).norm(), 1e-6 * ours.norm());
}

TEST(MembraneSofaLarge, ForcesDifferByARelativeOrderOfTheStrain) {
    const OneTriangle one;
    const Corners rest = one.rest();
    std::printf("strain  |f_sofa - f| / |f|  (divided by the strain)\n");
    for (const double eps : {1e-4, 1e-3, 1e-2, 1e-1, 3e-1}) {
        const Corners x = deformed(rest, eps);
        const Vec9 ours = one.force(x), sofa = sofaLargeForce(rest, x);
        const double relative = (sofa - ours).norm() / ours.norm();
        std::printf("%.0e  %.3e  (%.3f)\n", eps, relative, relative / eps);
        // About 2.3 eps here (the strain's largest principal value is about 1.0 eps): O(strain), not round-off.
        EXPECT_LT(relative, 4 * eps);
        EXPECT_GT(relative, 1 * eps);
    }
    // Rigid motions: both are zero.
    const Corners moved = deformed(rest, 0);
    EXPECT_LT(sofaLargeForce(rest, moved).norm(), 1e-12);
    EXPECT_LT(one.force(moved).norm(), 1e-12);
}

TEST(MembraneSofaLarge, SofaDependsOnTheCornerOrderAndHasNoEnergy) {
    const OneTriangle first("0 1 2"), second("1 2 0");
    const Corners rest = first.rest();
    const Corners x = deformed(rest, 0.2);
    // This element: the same force whichever corner comes first, a symmetric Jacobian.
    EXPECT_LT((first.force(x) - second.force(x)).norm(), 1e-12 * first.force(x).norm());
    const Mat9 k = first.stiffness(x);
    EXPECT_LT((k - k.transpose()).norm(), 1e-12 * k.norm());
    // SOFA's: corners (b, c, a) give another force, and its Jacobian has a skew part.
    const auto rotate = [](const Corners& c) {
        return Corners{c[1], c[2], c[0]};
    };
    Vec9 sofaSecond, sofaFirst = sofaLargeForce(rest, x);
    const Vec9 turned = sofaLargeForce(rotate(rest), rotate(x)); // corners b c a
    for (int a = 0; a < 3; ++a)
        sofaSecond.segment<3>(3 * a) = turned.segment<3>(3 * ((a + 2) % 3));
    const Mat9 j = jacobianOf([&](const Corners& y) { return sofaLargeForce(rest, y); }, x, 1e-7);
    const double orderDifference = (sofaFirst - sofaSecond).norm() / sofaFirst.norm();
    const double skew = (j - j.transpose()).norm() / j.norm();
    std::printf("at 20 %% strain: SOFA's force with corners (b c a) differs by %.2e relative; its Jacobian's skew "
                "part is %.2e of it\n",
                orderDifference, skew);
    EXPECT_GT(orderDifference, 1e-3);
    EXPECT_GT(skew, 1e-3);
}

} // namespace
} // namespace flexgraph
