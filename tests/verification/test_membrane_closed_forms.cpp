// The triangle membranes against closed forms (docs/verification.md,
// "Membranes and bending springs"):
//   patch test    a homogeneous in-plane deformation of a distorted mesh in a
//                 tilted plane: the energy is A W(G), interior nodes carry no
//                 force and boundary nodes the traction of the uniform stress;
//   uniaxial      a strip pulled at one end: stretch 1 + F/(E W), lateral
//                 stretch 1 - nu (lambda - 1) (plane strain: nu / (1 - nu) and
//                 E / (1 - nu^2)), exact for this corotated law at any strain;
//   simple shear  a square with x = F X on its boundary: every node at F X and
//                 the shear reaction of the polar decomposition of F;
//   pressure      a pre-tensioned square membrane under a small uniform
//                 transverse load: T lap(w) = -p, w_centre = alpha p a^2 / T.
// Each closed form is written here from the theory, not from the code.

#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"
#include "support/TriangleSheet.h"

namespace flexgraph {
namespace {

using Mat2 = Eigen::Matrix2d;
using Mat32 = Eigen::Matrix<double, 3, 2>;

struct Lame {
    double mu, lambda; // lambda* (plane stress) or lambda (plane strain)
};
Lame planeStress(double E, double nu) {
    return {E / (2 * (1 + nu)), E * nu / (1 - nu * nu)};
}

/// sigma(S - I) = 2 mu (S - I) + lambda tr(S - I) I.
Mat2 sigma(const Lame& m, const Mat2& strain) {
    return 2 * m.mu * strain + m.lambda * strain.trace() * Mat2::Identity();
}

std::string indexList(const std::vector<int>& nodes) {
    std::string s;
    for (int n : nodes)
        s += std::to_string(n) + " ";
    return s;
}

std::vector<Vec3> solvedPositions(Simulation& sim) {
    return test::componentAt<MechanicalObject3>(sim, "/dofs").d_position.value();
}

/// f = -dE/dx of the scene's first force field at its current positions.
DofVector elasticForce(Simulation& sim) {
    MechanicalSystem& system = test::firstSystem(sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    DofVector f = DofVector::Zero(system.dofCount());
    system.forceFields.front()->addForce(q, f);
    return f;
}

// ---- patch test --------------------------------------------------------------

const Mat3 tilt = Eigen::AngleAxisd(0.9, Vec3(2, -1, 0.5).normalized()).toRotationMatrix();

void patchTest(const std::string& method) {
    const test::TriangleSheet sheet = test::triangleSheet(6, 5, 0.6, 0.5, 0.3);
    const Mat32 plane = tilt.leftCols<2>(); // the sheet's axes in the world
    const Vec3 origin(0.2, -0.1, 0.3);
    const std::vector<Vec3> rest = sheet.mapped([&](const Vec3& X) -> Vec3 { return plane * X.head<2>() + origin; });
    Mat2 G; // the in-plane deformation: stretch, shear, 20 % area change
    G << 1.15, 0.2, -0.05, 0.95;
    const bool large = method == "large";
    // large: followed by a rigid motion, which must change nothing
    const Mat3 Q = large ? Mat3(Eigen::AngleAxisd(1.7, Vec3(0.3, 1, -0.2).normalized())) : Mat3::Identity();
    const Vec3 shift = large ? Vec3(1, -2, 0.5) : Vec3::Zero();
    const std::vector<Vec3> moved =
        sheet.mapped([&](const Vec3& X) -> Vec3 { return Q * (plane * (G * X.head<2>()) + origin) + shift; });
    const double E = 60, nu = 0.3;
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" triangles=")" +
                                    sheet.trianglesText() +
                                    R"("/>
  <MechanicalObject name="dofs" rest_position=")" +
                                    test::TriangleSheet::text(rest) + "\" position=\"" +
                                    test::TriangleSheet::text(moved) + R"("/>
  <TriangularFEMForceField name="fem" method=")" +
                                    method +
                                    R"(" youngModulus="60" poissonRatio="0.3"/>
</Node>)");
    // The closed form: W and P (per area, w.r.t. the sheet's coordinates) of G.
    const Lame m = planeStress(E, nu);
    Mat2 strain, P2;
    if (large) {
        const Eigen::JacobiSVD<Mat2> svd(G, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const Mat2 R = svd.matrixU() * svd.matrixV().transpose();
        strain = svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose() - Mat2::Identity();
        P2 = R * sigma(m, strain);
    } else {
        strain = 0.5 * (G + G.transpose()) - Mat2::Identity();
        P2 = sigma(m, strain);
    }
    const double W = m.mu * strain.squaredNorm() + 0.5 * m.lambda * strain.trace() * strain.trace();
    const Mat32 P = Q * plane * P2; // dW/dF in the world, F = Q plane G
    const double area = 0.6 * 0.5;

    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    const ForceField& fem = *system.forceFields.front();
    EXPECT_NEAR(fem.energy(q), W * area, 1e-12 * W * area);
    DofVector f = DofVector::Zero(system.dofCount());
    fem.addForce(q, f);
    // Boundary node n: -sum over its boundary edges of P N L / 2 (N the outward normal in the sheet).
    const double hx = 0.6 / sheet.nx, hy = 0.5 / sheet.ny;
    double worstInterior = 0, worstBoundary = 0;
    const double scale = P.norm() * hx;
    for (int j = 0; j <= sheet.ny; ++j)
        for (int i = 0; i <= sheet.nx; ++i) {
            const int n = sheet.node(i, j);
            Vec3 expected = Vec3::Zero();
            const auto edge = [&](double nx, double ny, double length) {
                expected -= P * Eigen::Vector2d(nx, ny) * (length / 2);
            };
            if (i == 0 || i == sheet.nx) // the sides x = 0, x = a: edges up and down of length hy
                edge(i == 0 ? -1 : 1, 0, hy * ((j > 0) + (j < sheet.ny)));
            if (j == 0 || j == sheet.ny)
                edge(0, j == 0 ? -1 : 1, hx * ((i > 0) + (i < sheet.nx)));
            const double error = (f.segment<3>(3 * n) - expected).norm() / scale;
            (sheet.onBoundary(n) ? worstBoundary : worstInterior) =
                std::max(sheet.onBoundary(n) ? worstBoundary : worstInterior, error);
        }
    std::printf("patch test (%s): energy %.12e J (closed form %.12e), worst interior force %.1e, worst boundary "
                "force error %.1e (of |P| h)\n",
                method.c_str(), fem.energy(q), W * area, worstInterior, worstBoundary);
    EXPECT_LT(worstInterior, 1e-12);
    EXPECT_LT(worstBoundary, 1e-12);
}

TEST(MembraneClosedForms, PatchTestLarge) {
    patchTest("large");
}
TEST(MembraneClosedForms, PatchTestSmall) {
    patchTest("small");
}

// ---- uniaxial tension ------------------------------------------------------------

struct StripCase {
    const char* name;
    std::string forceField; // E h and nu as the closed form reads them below
    double stiffness;       // E h (N/m), or E h / (1 - nu^2) in plane strain
    double contraction;     // nu, or nu / (1 - nu) in plane strain
    double force;           // total pull (N)
};

TEST(MembraneClosedForms, StripUnderUniaxialTension) {
    const double length = 1.0, width = 0.2;
    const test::TriangleSheet strip = test::triangleSheet(10, 4, length, width, 0.3);
    const double nu = 0.3;
    const std::vector<StripCase> cases = {
        {"TriangularFEM large, 1 %", R"(<TriangularFEMForceField name="fem" youngModulus="1000" poissonRatio="0.3"/>)",
         1000, nu, 2.0},
        {"TriangularFEM large, 25 %", R"(<TriangularFEMForceField name="fem" youngModulus="1000" poissonRatio="0.3"/>)",
         1000, nu, 50.0},
        {"TriangularFEM small, 1 %",
         R"(<TriangularFEMForceField name="fem" method="small" youngModulus="1000" poissonRatio="0.3"/>)", 1000, nu,
         2.0},
        {"TriangleFEM large, h = 2 mm, 10 %",
         R"(<TriangleFEMForceField name="fem" youngModulus="5e5" poissonRatio="0.3" thickness="0.002"/>)", 5e5 * 0.002,
         nu, 20.0},
        {"TriangleFEM large, plane strain, 10 %",
         R"(<TriangleFEMForceField name="fem" youngModulus="1000" poissonRatio="0.3" planeStrain="1"/>)",
         1000 / (1 - nu * nu), nu / (1 - nu), 20.0 / (1 - nu * nu)},
    };
    std::vector<int> left, right, all;
    for (int j = 0; j <= strip.ny; ++j) {
        left.push_back(strip.node(0, j));
        right.push_back(strip.node(strip.nx, j));
    }
    for (std::size_t n = 0; n < strip.points.size(); ++n)
        all.push_back(static_cast<int>(n));
    for (const StripCase& c : cases) {
        SCOPED_TRACE(c.name);
        std::ostringstream loads; // consistent nodal loads of a uniform traction: the end nodes get half
        loads.precision(17);
        for (int j = 0; j <= strip.ny; ++j)
            loads << c.force / strip.ny * ((j == 0 || j == strip.ny) ? 0.5 : 1.0) << " 0 0  ";
        auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")" +
                                        strip.positionText() + "\" triangles=\"" + strip.trianglesText() + R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  )" + c.forceField + R"(
  <PartialFixedProjectiveConstraint name="leftEnd" fixedDirections="1 0 0" indices=")" +
                                        indexList(left) + R"("/>
  <PartialFixedProjectiveConstraint name="noSlide" fixedDirections="0 1 0" indices="0"/>
  <PartialFixedProjectiveConstraint name="inPlane" fixedDirections="0 0 1" indices=")" +
                                        indexList(all) + R"("/>
  <ConstantForceField indices=")" + indexList(right) +
                                        "\" forces=\"" + loads.str() + R"("/>
</Node>)");
        sim->step();
        const double stretch = 1 + c.force / (c.stiffness * width);
        const double lateral = 1 - c.contraction * (stretch - 1);
        const std::vector<Vec3> x = solvedPositions(*sim);
        double worst = 0;
        for (std::size_t n = 0; n < x.size(); ++n) {
            const Vec3 expected(stretch * strip.points[n].x(), lateral * strip.points[n].y(), 0);
            worst = std::max(worst, (x[n] - expected).norm() / (stretch - 1));
        }
        const double measuredStretch = x[strip.node(strip.nx, 0)].x() / length;
        const double measuredLateral = x[strip.node(0, strip.ny)].y() / width;
        std::printf("%-40s stretch %.10f (closed form %.10f), lateral %.10f (closed form %.10f), worst node "
                    "%.1e of the elongation, %ld Newton iterations\n",
                    c.name, measuredStretch, stretch, measuredLateral, lateral, worst,
                    sim->statistics().newtonIterations);
        EXPECT_LT(worst, 1e-8);
    }
}

// ---- simple shear ------------------------------------------------------------

// x = F X on the boundary, F = [[1, g], [0, 1]]. By hand: C = F^T F has
// det C = 1, so J = 1, t = tr S = sqrt(4 + g^2), S = (C + I) / t =
// [[2, g], [g, 2 + g^2]] / t and R = F S^-1 = [[2, g], [-g, 2]] / t. The
// reaction on the top edge (length a) is a P (0, 1), P = R sigma(S - I).
TEST(MembraneClosedForms, SquareUnderSimpleShear) {
    const double a = 0.5, E = 60, nu = 0.3;
    const test::TriangleSheet square = test::triangleSheet(6, 6, a, a, 0.3);
    const Lame m = planeStress(E, nu);
    for (const double g : {0.01, 0.3, 1.0}) {
        SCOPED_TRACE("shear " + std::to_string(g));
        Mat2 F;
        F << 1, g, 0, 1;
        const double t = std::sqrt(4 + g * g);
        Mat2 S, R;
        S << 2, g, g, 2 + g * g;
        S /= t;
        R << 2, g, -g, 2;
        R /= t;
        const Mat2 P = R * sigma(m, S - Mat2::Identity());
        const Eigen::Vector2d reaction = a * P.col(1);

        // The boundary at F X, the interior nodes a fifth of a cell away from it. (Starting them where
        // they were at rest would turn triangles near the boundary inside out at g = 0.3: a membrane in
        // 3-D cannot tell such a triangle from one turned over, and Newton finds a folded equilibrium.)
        std::vector<Vec3> start = square.points;
        std::vector<int> boundary, top, all;
        for (std::size_t n = 0; n < start.size(); ++n) {
            all.push_back(static_cast<int>(n));
            start[n].head<2>() = F * square.points[n].head<2>();
            if (square.onBoundary(static_cast<int>(n))) {
                boundary.push_back(static_cast<int>(n));
                if (square.points[n].y() == a)
                    top.push_back(static_cast<int>(n));
            } else {
                start[n].x() += 0.2 * a / square.nx * std::sin(3.7 * static_cast<double>(n));
                start[n].y() += 0.2 * a / square.ny * std::cos(5.3 * static_cast<double>(n));
            }
        }
        auto sim =
            test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" triangles=")" +
                                 square.trianglesText() +
                                 R"("/>
  <MechanicalObject name="dofs" rest_position=")" +
                                 square.positionText() + "\" position=\"" + test::TriangleSheet::text(start) + R"("/>
  <TriangularFEMForceField name="fem" youngModulus="60" poissonRatio="0.3"/>
  <FixedProjectiveConstraint indices=")" +
                                 indexList(boundary) +
                                 R"("/>
  <PartialFixedProjectiveConstraint fixedDirections="0 0 1" indices=")" +
                                 indexList(all) + R"("/>
</Node>)");
        sim->step();
        const std::vector<Vec3> x = solvedPositions(*sim);
        double worst = 0;
        for (std::size_t n = 0; n < x.size(); ++n)
            worst = std::max(worst, (x[n].head<2>() - F * square.points[n].head<2>()).norm() / (g * a));
        const DofVector f = elasticForce(*sim);
        Eigen::Vector2d measured = Eigen::Vector2d::Zero(); // the support's reaction: minus the elastic force
        for (int n : top)
            measured -= f.segment<2>(3 * n);
        std::printf("simple shear %.2f: interior nodes at F X within %.1e of g a; top reaction (%.9e, %.9e) N, "
                    "closed form (%.9e, %.9e); %ld Newton iterations\n",
                    g, worst, measured.x(), measured.y(), reaction.x(), reaction.y(),
                    sim->statistics().newtonIterations);
        // The top corners also carry half a side edge each, P (-1, 0) hy / 2 and P (1, 0) hy / 2: they cancel.
        EXPECT_LT(worst, 1e-9);
        EXPECT_LT((measured - reaction).norm(), 1e-9 * reaction.norm() + 1e-9 * P.norm() * a);
    }
}

// ---- pre-tensioned membrane under a transverse load ------------------------------

// alpha = 16 / pi^4 sum_{m, n odd} (-1)^((m + n)/2 - 1) / (m n (m^2 + n^2)): the
// centre deflection of the square membrane T lap(w) = -p, w = 0 on the edges
// (Fourier series; 0.0736713...). The double series is summed to m, n < 4001,
// where its terms are below 1e-11.
double squareMembraneCentreFactor() {
    double sum = 0;
    for (int m = 1; m < 4001; m += 2)
        for (int n = 1; n < 4001; n += 2)
            sum += (((m + n) / 2 - 1) % 2 == 0 ? 1.0 : -1.0) / (double(m) * n * (double(m) * m + double(n) * n));
    return 16 / std::pow(M_PI, 4) * sum;
}

// The square [0, a]^2 stretched by l0 in both directions (its edges held there)
// carries the uniform tension T = P / l0 per current length, P = 2 (mu +
// lambda*) (l0 - 1) = E (l0 - 1) / (1 - nu) the nominal stress. A uniform load
// p per current area (nodal forces p A / 3 from each current triangle) then
// deflects it by w_c = alpha p (l0 a)^2 / T at the centre, while w_c << a
// keeps the extra tension from the deflection negligible (relative (w/a)^2 E / T).
TEST(MembraneClosedForms, PretensionedSquareUnderTransverseLoad) {
    const double a = 1, l0 = 1.02, E = 1000, nu = 0.3;
    const double T = E * (l0 - 1) / (1 - nu) / l0;
    const double side = l0 * a;
    const double alpha = squareMembraneCentreFactor();
    const double p = 1e-4 * side * T / (alpha * side * side); // w_c = side / 10^4
    const double closedForm = alpha * p * side * side / T;
    double previousError = 0;
    for (const int n : {8, 16, 32}) {
        const test::TriangleSheet sheet = test::triangleSheet(n, n, a, a);
        const std::vector<Vec3> start = sheet.mapped([&](const Vec3& X) -> Vec3 { return l0 * X; });
        std::vector<double> nodeArea(start.size(), 0.0);
        for (const auto& t : sheet.triangles) {
            const double area = 0.5 * (start[t[1]] - start[t[0]]).cross(start[t[2]] - start[t[0]]).norm();
            for (int v : t)
                nodeArea[v] += area / 3;
        }
        std::ostringstream loads;
        loads.precision(17);
        std::vector<int> all, boundary;
        for (std::size_t v = 0; v < start.size(); ++v) {
            all.push_back(static_cast<int>(v));
            loads << "0 0 " << -p * nodeArea[v] << "  ";
            if (sheet.onBoundary(static_cast<int>(v)))
                boundary.push_back(static_cast<int>(v));
        }
        auto sim =
            test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" triangles=")" +
                                 sheet.trianglesText() +
                                 R"("/>
  <MechanicalObject name="dofs" rest_position=")" +
                                 sheet.positionText() + "\" position=\"" + test::TriangleSheet::text(start) + R"("/>
  <TriangularFEMForceField name="fem" youngModulus="1000" poissonRatio="0.3"/>
  <FixedProjectiveConstraint indices=")" +
                                 indexList(boundary) +
                                 R"("/>
  <ConstantForceField indices=")" +
                                 indexList(all) + "\" forces=\"" + loads.str() + R"("/>
</Node>)");
        sim->step();
        const double w = -solvedPositions(*sim)[sheet.node(n / 2, n / 2)].z();
        const double error = std::abs(w - closedForm) / closedForm;
        std::printf("pre-tensioned square, %2d x %2d cells: w_c = %.9e m (closed form %.9e), error %.2e, %ld "
                    "Newton iterations\n",
                    n, n, w, closedForm, error, sim->statistics().newtonIterations);
        if (n == 32) {
            EXPECT_LT(error, 5e-4);
        }
        if (previousError > 0) { // second order: each halving of the cells divides the error by about 4
            EXPECT_LT(error, previousError / 3.5);
        }
        previousError = error;
    }
}

} // namespace
} // namespace flexgraph
