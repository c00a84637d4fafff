// QuadBendingFEMForceField, the bilinear Mindlin plate quad with its nodal
// rotations held at zero (components/shell/QuadPlateElement.h), and the mass
// of quads, against closed forms (docs/verification.md, "Quad plates"):
//   rectangle     SOFA's element stiffness of a rectangle in a z = const
//                 plane, written out by hand from its shape functions;
//   rotations     K of a quad moved rigidly is Q K Q^T: the element follows
//                 its own plane (SOFA's takes z as every quad's normal);
//   patch test    a linear displacement field (in plane and along the
//                 normal) on a distorted mesh in a tilted plane: the energy
//                 is A (t W(eps) + k G t |grad w|^2 / 2), interior nodes carry
//                 no force;
//   tension       a strip pulled at one end: u = F x / (E t b), v = -nu eps y;
//   shear layer   a strip clamped at one end, loaded across at the other:
//                 w = F x / (k G t b), linear in x;
//   mass          DiagonalMass gives each corner rho A / 4; MeshMatrixMass
//                 integrates N_a N_b, so a uniform velocity carries rho A v^2 / 2.
// The force field's derivatives are checked in test_force_derivatives.cpp.

#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "components/shell/BilinearQuad.h"
#include "components/shell/QuadPlateElement.h"
#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"
#include "support/TriangleSheet.h"

namespace flexgraph {
namespace {

using shell::quad::Mat12;

constexpr double kShear = 5.0 / 6.0;

std::string indexList(const std::vector<int>& nodes) {
    std::string s;
    for (int n : nodes)
        s += std::to_string(n) + " ";
    return s;
}

shell::quad::RestQuad restQuad(const std::array<Vec3, 4>& corners) {
    return shell::quad::makeRestQuad({0, 1, 2, 3}, 0, {corners.begin(), corners.end()}, "/dofs");
}

// ---- the element ---------------------------------------------------------------

// SOFA's rectangle: half-sides l (along x) and h (along y), corner signs
// (m_a, n_a) = (-1, -1), (1, -1), (1, 1), (-1, 1), N_a = (1 + m_a xi)(1 + n_a eta) / 4.
// By hand, int N_a,x N_b,x dA = m_a m_b h / (4 l) (1 + n_a n_b / 3),
// int N_a,y N_b,y dA = n_a n_b l / (4 h) (1 + m_a m_b / 3), int N_a,x N_b,y dA = m_a n_b / 4,
// and the shear term at the centre, 4 l h k G t grad N_a . grad N_b = k G t (m_a m_b h / (4 l) + n_a n_b l / (4 h)).
TEST(QuadPlate, RectangleMatchesSofasClosedForm) {
    const double l = 0.4, h = 0.25, E = 2000, nu = 0.49, t = 0.5;
    const Vec3 c(1.5, -0.7, 0.3);
    const std::array<Vec3, 4> corners{c + Vec3(-l, -h, 0), c + Vec3(l, -h, 0), c + Vec3(l, h, 0), c + Vec3(-l, h, 0)};
    const Mat12 k = shell::quad::plateStiffness(restQuad(corners), E, nu, t);
    const double m[4] = {-1, 1, 1, -1}, n[4] = {-1, -1, 1, 1};
    const double c11 = E / (1 - nu * nu), c12 = nu * c11, c33 = E / (2 * (1 + nu)), G = c33;
    Mat12 expected = Mat12::Zero();
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
            const double xx = m[a] * m[b] * h / (4 * l) * (1 + n[a] * n[b] / 3);
            const double yy = n[a] * n[b] * l / (4 * h) * (1 + m[a] * m[b] / 3);
            expected(3 * a, 3 * b) = t * (c11 * xx + c33 * yy);
            expected(3 * a + 1, 3 * b + 1) = t * (c11 * yy + c33 * xx);
            expected(3 * a, 3 * b + 1) = t * (c12 * m[a] * n[b] / 4 + c33 * n[a] * m[b] / 4);
            expected(3 * a + 1, 3 * b) = t * (c12 * n[a] * m[b] / 4 + c33 * m[a] * n[b] / 4);
            expected(3 * a + 2, 3 * b + 2) = kShear * G * t * (m[a] * m[b] * h / (4 * l) + n[a] * n[b] * l / (4 * h));
        }
    const double error = (k - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
    std::printf("rectangle 0.8 x 0.5 m: largest stiffness entry %.10e N/m, worst relative error %.1e\n",
                expected.cwiseAbs().maxCoeff(), error);
    EXPECT_LT(error, 1e-13);
}

TEST(QuadPlate, StiffnessFollowsTheQuadUnderRigidMotions) {
    const std::array<Vec3, 4> corners{Vec3(0, 0, 0), Vec3(0.5, 0.05, 0), Vec3(0.6, 0.45, 0), Vec3(-0.05, 0.35, 0)};
    const Mat12 k = shell::quad::plateStiffness(restQuad(corners), 1000, 0.3, 0.01);
    const Mat3 q = Eigen::AngleAxisd(1.1, Vec3(0.4, -1, 0.7).normalized()).toRotationMatrix();
    const Vec3 shift(2, -1, 0.5);
    std::array<Vec3, 4> moved;
    for (int a = 0; a < 4; ++a)
        moved[a] = q * corners[a] + shift;
    // and from another corner: the same quad, its vertices still in cyclic order
    const std::array<Vec3, 4> cycled{moved[1], moved[2], moved[3], moved[0]};
    Mat12 rotation = Mat12::Zero();
    for (int a = 0; a < 4; ++a)
        rotation.block<3, 3>(3 * a, 3 * a) = q;
    const Mat12 expected = rotation * k * rotation.transpose();
    const Mat12 kMoved = shell::quad::plateStiffness(restQuad(moved), 1000, 0.3, 0.01);
    Mat12 kCycled = shell::quad::plateStiffness(restQuad(cycled), 1000, 0.3, 0.01);
    Mat12 uncycled; // back to the first corner order
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
            uncycled.block<3, 3>(3 * ((a + 1) % 4), 3 * ((b + 1) % 4)) = kCycled.block<3, 3>(3 * a, 3 * b);
    const double scale = k.cwiseAbs().maxCoeff();
    EXPECT_LT((kMoved - expected).cwiseAbs().maxCoeff(), 1e-13 * scale);
    EXPECT_LT((uncycled - expected).cwiseAbs().maxCoeff(), 1e-13 * scale);
    // Translations carry no force: K t = 0 for t repeated at each corner.
    for (int i = 0; i < 3; ++i) {
        Eigen::Matrix<double, 12, 1> translation = Eigen::Matrix<double, 12, 1>::Zero();
        for (int a = 0; a < 4; ++a)
            translation[3 * a + i] = 1;
        EXPECT_LT((k * translation).norm(), 1e-13 * scale);
    }
}

TEST(QuadPlate, FoldedOrDegenerateQuadsAreRefused) {
    const std::vector<Vec3> p{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(0.2, 0.2, 0)};
    EXPECT_NO_THROW(shell::quad::makeRestQuad({0, 1, 2, 3}, 0, p, "/dofs"));
    EXPECT_THROW(shell::quad::makeRestQuad({0, 2, 1, 3}, 0, p, "/dofs"), ComponentError); // a bow tie
    EXPECT_THROW(shell::quad::makeRestQuad({0, 1, 4, 3}, 0, p, "/dofs"), ComponentError); // not convex
    EXPECT_THROW(shell::quad::makeRestQuad({0, 1, 2, 7}, 0, p, "/dofs"), ComponentError); // no point 7
}

// ---- patch test ----------------------------------------------------------------

TEST(QuadPlate, LinearFieldOnADistortedMeshIsExact) {
    const test::TriangleSheet sheet = test::triangleSheet(5, 4, 0.6, 0.5, 0.3);
    const Mat3 tilt = Eigen::AngleAxisd(0.9, Vec3(2, -1, 0.5).normalized()).toRotationMatrix();
    const Vec3 origin(0.2, -0.1, 0.3);
    Eigen::Matrix2d G; // in-plane displacement gradient and the normal displacement's gradient
    G << 0.012, 0.004, -0.003, -0.007;
    const Eigen::Vector2d slope(0.02, -0.015);
    const auto place = [&](const Vec3& X) -> Vec3 {
        const Eigen::Vector2d u = G * X.head<2>();
        return tilt * Vec3(X.x() + u.x(), X.y() + u.y(), slope.dot(X.head<2>())) + origin;
    };
    const std::vector<Vec3> rest = sheet.mapped([&](const Vec3& X) -> Vec3 { return tilt * X + origin; });
    const std::vector<Vec3> moved = sheet.mapped(place);
    const double E = 2000, nu = 0.3, t = 0.05;
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" quads=")" +
                                    sheet.quadsText() +
                                    R"("/>
  <MechanicalObject name="dofs" rest_position=")" +
                                    test::TriangleSheet::text(rest) + "\" position=\"" +
                                    test::TriangleSheet::text(moved) + R"("/>
  <QuadBendingFEMForceField name="plate" youngModulus="2000" poissonRatio="0.3" thickness="0.05"/>
</Node>)");
    const double mu = E / (2 * (1 + nu)), lambda = E * nu / (1 - nu * nu);
    const Eigen::Matrix2d strain = 0.5 * (G + G.transpose());
    const double W = mu * strain.squaredNorm() + 0.5 * lambda * strain.trace() * strain.trace();
    const double area = 0.6 * 0.5;
    const double expected = area * (t * W + 0.5 * kShear * mu * t * slope.squaredNorm());

    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    const ForceField& plate = *system.forceFields.front();
    DofVector f = DofVector::Zero(system.dofCount());
    plate.addForce(q, f);
    double worstInterior = 0, largest = 0;
    for (std::size_t n = 0; n < sheet.points.size(); ++n) {
        const double size = f.segment<3>(3 * n).norm();
        largest = std::max(largest, size);
        if (!sheet.onBoundary(static_cast<int>(n)))
            worstInterior = std::max(worstInterior, size);
    }
    std::printf("patch test: energy %.12e J (closed form %.12e), worst interior force %.1e of the largest "
                "boundary force\n",
                plate.energy(q), expected, worstInterior / largest);
    EXPECT_NEAR(plate.energy(q), expected, 1e-12 * expected);
    EXPECT_LT(worstInterior, 1e-12 * largest);
}

// ---- strips ----------------------------------------------------------------------

struct Strip {
    test::TriangleSheet mesh;
    std::vector<int> left, right, all;
};

Strip strip(double length, double width) {
    Strip s{test::triangleSheet(10, 4, length, width, 0.3), {}, {}, {}};
    for (int j = 0; j <= s.mesh.ny; ++j) {
        s.left.push_back(s.mesh.node(0, j));
        s.right.push_back(s.mesh.node(s.mesh.nx, j));
    }
    for (std::size_t n = 0; n < s.mesh.points.size(); ++n)
        s.all.push_back(static_cast<int>(n));
    return s;
}

/// The consistent nodal loads of a uniform traction on the strip's end,
/// `force` in total along `direction`: the end nodes get half.
std::string endLoads(const Strip& s, double force, const Vec3& direction) {
    std::ostringstream loads;
    loads.precision(17);
    for (int j = 0; j <= s.mesh.ny; ++j) {
        const Vec3 f = direction * (force / s.mesh.ny * ((j == 0 || j == s.mesh.ny) ? 0.5 : 1.0));
        loads << f.x() << " " << f.y() << " " << f.z() << "  ";
    }
    return loads.str();
}

std::string stripScene(const Strip& s, const std::string& constraints, const std::string& loads) {
    return R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")" +
           s.mesh.positionText() + "\" quads=\"" + s.mesh.quadsText() + R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <QuadBendingFEMForceField name="plate" youngModulus="1000" poissonRatio="0.3" thickness="0.01"/>
  )" + constraints +
           R"(
  <ConstantForceField indices=")" +
           indexList(s.right) + "\" forces=\"" + loads + R"("/>
</Node>)";
}

TEST(QuadPlate, StripUnderTension) {
    const double length = 1.0, width = 0.2, E = 1000, nu = 0.3, t = 0.01, force = 0.02;
    const Strip s = strip(length, width);
    auto sim = test::makeSimulation(stripScene(s,
                                               R"(
  <PartialFixedProjectiveConstraint name="leftEnd" fixedDirections="1 0 0" indices=")" +
                                                   indexList(s.left) + R"("/>
  <PartialFixedProjectiveConstraint name="noSlide" fixedDirections="0 1 0" indices="0"/>
  <PartialFixedProjectiveConstraint name="flat" fixedDirections="0 0 1" indices=")" +
                                                   indexList(s.all) + R"("/>)",
                                               endLoads(s, force, Vec3::UnitX())));
    sim->step();
    const double strain = force / (E * t * width);
    const std::vector<Vec3> x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    double worst = 0;
    for (std::size_t n = 0; n < x.size(); ++n) {
        const Vec3& X = s.mesh.points[n];
        const Vec3 expected(X.x() * (1 + strain), X.y() * (1 - nu * strain), 0);
        worst = std::max(worst, (x[n] - expected).norm() / (strain * length));
    }
    std::printf("tension: end displacement %.10e m (closed form %.10e), worst node %.1e of it, %ld Newton "
                "iterations\n",
                x[s.mesh.node(s.mesh.nx, 0)].x() - length, strain * length, worst, sim->statistics().newtonIterations);
    EXPECT_LT(worst, 1e-8);
}

TEST(QuadPlate, StripAsAShearLayer) {
    const double length = 1.0, width = 0.2, E = 1000, nu = 0.3, t = 0.01, force = 0.005;
    const Strip s = strip(length, width);
    auto sim = test::makeSimulation(stripScene(s,
                                               R"(
  <FixedProjectiveConstraint name="clamp" indices=")" +
                                                   indexList(s.left) +
                                                   R"("/>
  <PartialFixedProjectiveConstraint name="inPlane" fixedDirections="1 1 0" indices=")" +
                                                   indexList(s.all) + R"("/>)",
                                               endLoads(s, force, Vec3::UnitZ())));
    sim->step();
    const double G = E / (2 * (1 + nu));
    const double slope = force / (kShear * G * t * width); // w = slope x
    const std::vector<Vec3> x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    double worst = 0;
    for (std::size_t n = 0; n < x.size(); ++n) {
        const Vec3& X = s.mesh.points[n];
        worst = std::max(worst, (x[n] - Vec3(X.x(), X.y(), slope * X.x())).norm() / (slope * length));
    }
    std::printf("shear layer: tip deflection %.10e m (closed form F L / (k G t b) = %.10e), worst node %.1e of "
                "it, %ld Newton iterations\n",
                x[s.mesh.node(s.mesh.nx, 0)].z(), slope * length, worst, sim->statistics().newtonIterations);
    EXPECT_LT(worst, 1e-8);
}

// ---- mass ------------------------------------------------------------------------

TEST(QuadPlate, MassOfQuads) {
    const test::TriangleSheet sheet = test::triangleSheet(4, 3, 0.6, 0.5, 0.3);
    const Mat3 tilt = Eigen::AngleAxisd(0.6, Vec3(1, 1, 0).normalized()).toRotationMatrix();
    const std::vector<Vec3> rest = sheet.mapped([&](const Vec3& X) -> Vec3 { return tilt * X; });
    const double density = 0.5, area = 0.6 * 0.5;
    for (const std::string mass :
         {R"(<DiagonalMass name="mass" massDensity="0.5"/>)", R"(<MeshMatrixMass name="mass" massDensity="0.5"/>)"}) {
        SCOPED_TRACE(mass);
        auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 -9.81">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" quads=")" + sheet.quadsText() +
                                        R"("/>
  <MechanicalObject name="dofs" position=")" +
                                        test::TriangleSheet::text(rest) + R"("/>
  )" + mass + R"(
</Node>)");
        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration q;
        DofVector v;
        system.gather(q, v);
        const Vec3 velocity(0.3, -0.2, 0.5);
        for (std::size_t n = 0; n < sheet.points.size(); ++n)
            v.segment<3>(3 * n) = velocity;
        const double kinetic = system.masses.front()->kineticEnergy(q, v);
        const double expected = 0.5 * density * area * velocity.squaredNorm();
        EXPECT_NEAR(kinetic, expected, 1e-13 * expected);
        // gravity on the whole sheet: rho A g
        DofVector f = DofVector::Zero(system.dofCount());
        system.masses.front()->addForce(q, f);
        double weight = 0;
        for (std::size_t n = 0; n < sheet.points.size(); ++n)
            weight += f[3 * n + 2];
        EXPECT_NEAR(weight, -9.81 * density * area, 1e-13 * 9.81 * density * area);
    }
}

TEST(QuadPlate, DiagonalMassGivesEachCornerAQuarter) {
    // two unit-area quads of different shapes sharing the edge 1-2
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0  2.5 0 0  1.5 1 0" quads="0 1 2 3  1 4 5 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <DiagonalMass name="mass" massDensity="2"/>
</Node>)");
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    // corner masses: 2 kg/m^2 x 1 m^2 / 4 = 0.5 kg per quad and corner; nodes 1 and 2 are in both
    const double expected[6] = {0.5, 1.0, 1.0, 0.5, 0.5, 0.5};
    for (int n = 0; n < 6; ++n) {
        DofVector single = DofVector::Zero(system.dofCount());
        single[3 * n] = 1;
        EXPECT_NEAR(2 * system.masses.front()->kineticEnergy(q, single), expected[n], 1e-14) << "node " << n;
    }
}

} // namespace
} // namespace flexgraph
