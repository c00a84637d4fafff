// SOFA's bending springs: TriangularBendingSprings, QuadularBendingSprings,
// FastTriangularBendingSprings, TriangleBendingSprings and QuadBendingSprings
// (test_sofa_bending_springs.cpp checks the last two further). The finite-difference harness on a folded,
// distorted sheet; rigid motions; the springs each builds on a small mesh; and
// how each resists a fold by theta of two triangles: the springs between the
// opposite corners like theta^4 (no linear bending stiffness), Volino's
// bending vector like k_b l theta^2 / (6 h).

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "support/DerivativeChecks.h"
#include "support/MappedConfiguration.h"
#include "support/TestScene.h"
#include "support/TriangleSheet.h"

namespace flexgraph {
namespace {

const test::TriangleSheet sheet = test::triangleSheet(4, 3, 0.4, 0.3, 0.25);

std::string scene(const test::TriangleSheet& s, const std::string& forceField, bool quads = false) {
    return R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")" +
           s.positionText() + "\" " + (quads ? "quads=\"" + s.quadsText() : "triangles=\"" + s.trianglesText()) +
           R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  )" + forceField +
           R"(
</Node>)";
}

struct Variant {
    const char* name;
    std::string forceField;
    bool quads;
};

const std::vector<Variant>& variants() {
    static const std::vector<Variant> v = {
        {"TriangularBendingSprings", R"(<TriangularBendingSprings name="bend" stiffness="300" damping="1"/>)", false},
        {"QuadularBendingSprings", R"(<QuadularBendingSprings name="bend" stiffness="3000" damping="1"/>)", true},
        {"FastTriangularBendingSprings", R"(<FastTriangularBendingSprings name="bend" bendingStiffness="100"/>)",
         false},
        {"TriangleBendingSprings", R"(<TriangleBendingSprings name="bend" stiffness="300" damping="1"/>)", false},
        {"TriangleBendingSprings on quads", R"(<TriangleBendingSprings name="bend" stiffness="300"/>)", true},
        {"QuadBendingSprings", R"(<QuadBendingSprings name="bend" stiffness="3000" damping="1"/>)", true},
    };
    return v;
}

using test::mapped;

TEST(BendingSprings, DerivativesMatchFiniteDifferences) {
    for (const Variant& v : variants()) {
        SCOPED_TRACE(v.name);
        auto sim = test::makeSimulation(scene(sheet, v.forceField, v.quads));
        MechanicalSystem& system = test::firstSystem(*sim);
        ASSERT_EQ(system.forceFields.size(), 1u);
        const Configuration folded = mapped(system, [](const Vec3& x) -> Vec3 {
            return Vec3(x.x(), 0.9 * x.y(), 0.8 * x.x() * x.x() - 0.5 * x.y() * x.y() + 0.3 * x.x() * x.y());
        });
        test::expectDerivativesMatch(*system.forceFields.front(), system, folded, 0.01, {.step = 1e-7});
    }
}

TEST(BendingSprings, RigidMotionsCarryNoEnergyOrForce) {
    const Mat3 Q = Eigen::AngleAxisd(2.3, Vec3(0.4, -1, 0.7).normalized()).toRotationMatrix();
    for (const Variant& v : variants()) {
        SCOPED_TRACE(v.name);
        auto sim = test::makeSimulation(scene(sheet, v.forceField, v.quads));
        MechanicalSystem& system = test::firstSystem(*sim);
        const ForceField& bend = *system.forceFields.front();
        const Configuration q = mapped(system, [&](const Vec3& x) -> Vec3 { return Q * x + Vec3(1, 2, -3); });
        EXPECT_NEAR(bend.energy(q), 0.0, 1e-20);
        DofVector f = DofVector::Zero(system.dofCount());
        bend.addForce(q, f);
        EXPECT_LT(f.lpNorm<Eigen::Infinity>(), 1e-9);
    }
}

// The springs each builds, counted through the energy of a uniform 1 % stretch:
// a spring of rest length L stores 1/2 k (0.01 L)^2. Triangles: one spring per
// pair of triangles sharing an edge, between their corners off it (found here
// by comparing every pair of triangles). A 3 x 3 quad grid has 12 inner edges,
// each with two springs two cells long.
TEST(BendingSprings, SpringsAsSofaBuildsThem) {
    const double k = 300;
    double expected = 0;
    int count = 0;
    for (std::size_t s = 0; s < sheet.triangles.size(); ++s)
        for (std::size_t t = s + 1; t < sheet.triangles.size(); ++t) {
            int shared = 0, offS = -1, offT = -1;
            for (int a : sheet.triangles[s]) {
                bool inT = false;
                for (int b : sheet.triangles[t])
                    inT = inT || a == b;
                shared += inT;
                if (!inT)
                    offS = a;
            }
            for (int b : sheet.triangles[t]) {
                bool inS = false;
                for (int a : sheet.triangles[s])
                    inS = inS || a == b;
                if (!inS)
                    offT = b;
            }
            if (shared == 2) {
                ++count;
                expected += 0.5 * k * std::pow(0.01 * (sheet.points[offS] - sheet.points[offT]).norm(), 2);
            }
        }
    {
        auto sim = test::makeSimulation(scene(sheet, variants()[0].forceField));
        MechanicalSystem& system = test::firstSystem(*sim);
        const Configuration q = mapped(system, [](const Vec3& x) -> Vec3 { return 1.01 * x; });
        std::printf("TriangularBendingSprings on the 4 x 3 sheet: %d springs\n", count);
        EXPECT_NEAR(system.forceFields.front()->energy(q), expected, 1e-12 * expected);
    }
    const test::TriangleSheet grid = test::triangleSheet(3, 3, 0.3, 0.3);
    auto sim = test::makeSimulation(scene(grid, variants()[1].forceField, true));
    MechanicalSystem& system = test::firstSystem(*sim);
    const Configuration q = mapped(system, [](const Vec3& x) -> Vec3 { return 1.01 * x; });
    const double perSpring = 0.5 * 3000 * std::pow(0.01 * 0.2, 2);
    EXPECT_NEAR(system.forceFields.front()->energy(q) / perSpring, 24.0, 1e-9);
}

// Two triangles (A, C, D) and (B, D, C) around the edge C D of length l, A and B
// at h from it, folded by theta about the edge. The spring A B (rest length 2h)
// shortens to 2 h cos(theta/2): E = 1/2 k (2h (1 - cos(theta/2)))^2, about
// k h^2 theta^4 / 32. Volino's bending vector: E = k_b l theta^2 / (6 h) for
// small theta (exactly lambda/2 |R|^2 with |R| = h sin(theta/2)).
TEST(BendingSprings, HowEachResistsAFold) {
    const double h = 0.1, l = 0.3, k = 300, kb = 2.0;
    const auto folded = [&](double theta) {
        // C, D on the x axis; A at y = -h; B turned by theta about the x axis from y = +h.
        return std::vector<Vec3>{Vec3(0.1, -h, 0), Vec3(0.12, h * std::cos(theta), h * std::sin(theta)), Vec3(0, 0, 0),
                                 Vec3(l, 0, 0)};
    };
    const auto energyAt = [&](const std::string& forceField, double theta) {
        const std::vector<Vec3> rest = folded(0);
        auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" triangles="0 2 3  1 3 2"/>
  <MechanicalObject name="dofs" rest_position=")" +
                                        test::TriangleSheet::text(rest) + "\" position=\"" +
                                        test::TriangleSheet::text(folded(theta)) + R"("/>
  )" + forceField + R"(
</Node>)");
        Configuration q;
        DofVector v;
        test::firstSystem(*sim).gather(q, v);
        return test::firstSystem(*sim).forceFields.front()->energy(q);
    };
    std::printf("fold theta: springs E / (k h^2 theta^4 / 32), Volino E / (k_b l theta^2 / (6 h))\n");
    for (const double theta : {0.01, 0.1, 0.5}) {
        const double springs = energyAt(R"(<TriangularBendingSprings stiffness="300" damping="0"/>)", theta);
        const double volino = energyAt(R"(<FastTriangularBendingSprings bendingStiffness="2"/>)", theta);
        // A and B are not symmetric about the edge's normal plane: the spring A B has rest length
        // |(0.02, 2h)|; with the exact rest length the closed form is 1/2 k (|AB(0)| - |AB(theta)|)^2.
        const Vec3 a = folded(theta)[0], b = folded(theta)[1];
        const double restLength = (folded(0)[1] - folded(0)[0]).norm();
        const double springsExact = 0.5 * k * std::pow(restLength - (b - a).norm(), 2);
        std::printf("  %.2f: %.6f, %.6f\n", theta, springs / (k * h * h * std::pow(theta, 4) / 32),
                    volino / (kb * l * theta * theta / (6 * h)));
        EXPECT_NEAR(springs, springsExact, 1e-12 * springsExact + 1e-30);
        const double lambda = 2.0 / 3.0 * (2 * h) / std::pow(h, 4) * l * kb;
        EXPECT_NEAR(volino, 0.5 * lambda * std::pow(h * std::sin(theta / 2), 2), 1e-12 * volino);
    }
}

} // namespace
} // namespace flexgraph
