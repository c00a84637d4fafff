// SOFA's StiffSpringForceField-based bending springs, TriangleBendingSprings and
// QuadBendingSprings, beside TriangularBendingSprings and QuadularBendingSprings
// (test_bending_springs.cpp runs the finite-difference harness and rigid
// motions on all of them): the pairs each builds on a 2 x 2 mesh, listed by
// hand; SOFA's defaults and rest lengths; and two static scenes against
// closed forms.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "components/shell/BendingSprings.h"
#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

using Pairs = std::vector<std::pair<Index, Index>>;

// The 3 x 3 nodes of a 2 x 2 grid of unit cells, numbered row by row:
//   6 7 8
//   3 4 5
//   0 1 2
// its quads counter-clockwise and each quad split as SOFA splits it, (q0 q1 q2) and (q0 q2 q3).
const char* const gridPoints = "0 0 0  1 0 0  2 0 0  0 1 0  1 1 0  2 1 0  0 2 0  1 2 0  2 2 0";
const char* const gridQuads = "0 1 4 3  1 2 5 4  3 4 7 6  4 5 8 7";
const char* const gridTriangles = "0 1 4  0 4 3  1 2 5  1 5 4  3 4 7  3 7 6  4 5 8  4 8 7";

/// The springs of the scene's one force field, each pair sorted, the list sorted.
Pairs springPairs(const std::string& topology, const std::string& forceField) {
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  )" + topology + R"(
  <MechanicalObject name="dofs" position="@mesh.position"/>
  )" + forceField + R"(
</Node>)");
    MechanicalSystem& system = test::firstSystem(*sim);
    const auto* springs = dynamic_cast<const shell::BendingSpringsForceField*>(system.forceFields.front());
    EXPECT_NE(springs, nullptr);
    Pairs out;
    for (const SpringNetwork::Spring& s : springs->springs())
        out.push_back({std::min(s.a, s.b), std::max(s.a, s.b)});
    std::sort(out.begin(), out.end());
    return out;
}

std::string meshWith(const std::string& elements) {
    return std::string(R"(<MeshTopology name="mesh" position=")") + gridPoints + "\" " + elements + "/>";
}

// Two cells along each line, across each inner edge: QuadBendingSprings makes
// each once; QuadularBendingSprings makes the middle row's and column's twice
// (through 4, once for each of the two inner edges along it).
TEST(SofaBendingSprings, QuadPairsOnATwoByTwoGrid) {
    const std::string quads = meshWith(std::string("quads=\"") + gridQuads + "\"");
    const Pairs quadBending = springPairs(quads, "<QuadBendingSprings/>");
    EXPECT_EQ(quadBending, (Pairs{{0, 2}, {0, 6}, {1, 7}, {2, 8}, {3, 5}, {6, 8}}));
    const Pairs quadular = springPairs(quads, "<QuadularBendingSprings/>");
    EXPECT_EQ(quadular, (Pairs{{0, 2}, {0, 6}, {1, 7}, {1, 7}, {2, 8}, {3, 5}, {3, 5}, {6, 8}}));
}

// One spring per inner edge of the triangles, between the corners opposite it:
// the four diagonals' (the quads' other diagonals) and the four edges at 4.
TEST(SofaBendingSprings, TrianglePairsOnATwoByTwoGrid) {
    const Pairs expected = {{0, 5}, {0, 7}, {1, 3}, {1, 8}, {2, 4}, {3, 8}, {4, 6}, {5, 7}};
    const std::string triangles = meshWith(std::string("triangles=\"") + gridTriangles + "\"");
    EXPECT_EQ(springPairs(triangles, "<TriangleBendingSprings/>"), expected);
    EXPECT_EQ(springPairs(triangles, "<TriangularBendingSprings/>"), expected);
    // The quads alone, split as SOFA splits them: the same triangles, the same springs.
    EXPECT_EQ(springPairs(meshWith(std::string("quads=\"") + gridQuads + "\""), "<TriangleBendingSprings/>"), expected);
    // SOFA's grid lists each quad as two triangles and as a quad: every spring twice, as in SOFA.
    Pairs twice;
    for (const auto& p : expected)
        twice.insert(twice.end(), 2, p);
    EXPECT_EQ(springPairs(R"(<RegularGridTopology name="mesh" nx="3" ny="3" nz="1" xmin="0" xmax="2" ymin="0" ymax="2"
                                zmin="0" zmax="0"/>)",
                          "<TriangleBendingSprings/>"),
              twice);
}

// An edge with three triangles: TriangleBendingSprings joins the first one's
// opposite corner to each later one's (SOFA's edge map keeps the first);
// TriangularBendingSprings makes none there.
TEST(SofaBendingSprings, AnEdgeWithThreeTrianglesJoinsTheFirstToEachLater) {
    const std::string fin = R"(<MeshTopology name="mesh" position="0 0 0  1 0 0  0.5 1 0  0.5 -1 0  0.5 0 1"
                                 triangles="0 1 2  1 0 3  0 1 4"/>)";
    EXPECT_EQ(springPairs(fin, "<TriangleBendingSprings/>"), (Pairs{{2, 3}, {2, 4}}));
}

// SOFA's defaults (those of SpringForceField: 100 N/m, 5 N s/m), and rest
// lengths from the positions at init.
TEST(SofaBendingSprings, DefaultsAndRestLengthsAreSofas) {
    for (const char* tag : {"TriangleBendingSprings", "QuadBendingSprings"}) {
        SCOPED_TRACE(tag);
        auto sim = test::makeSimulation(std::string(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" quads=")") + gridQuads +
                                        R"("/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  2 0 0.3  0 1 0  1 1 0  2 1 0  0 2 0  1 2 0  2 2 0.5"/>
  <)" + tag + R"(/>
</Node>)");
        const auto& springs =
            dynamic_cast<const shell::BendingSpringsForceField&>(*test::firstSystem(*sim).forceFields.front());
        const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
        ASSERT_FALSE(springs.springs().empty());
        for (const SpringNetwork::Spring& s : springs.springs()) {
            EXPECT_EQ(s.stiffness, 100.0);
            EXPECT_EQ(s.damping, 5.0);
            EXPECT_EQ(s.restLength, (x[s.b] - x[s.a]).norm());
            EXPECT_FALSE(s.elongationOnly);
        }
    }
}

// A strip of 1 x 6 unit quads along x, QuadBendingSprings only: its springs
// join nodes two columns apart along each row, two chains per row (even and
// odd columns). Columns 0 and 1 held, every node held in y and z, a force F
// along x on each node of columns 5 and 6: each spring of a chain carries F,
// so column c moves by (number of springs from the chain's held end) F / k,
// exactly (springs along a line are linear in the displacement).
TEST(SofaBendingSprings, QuadStripPulledAlongItsLength) {
    const int cells = 6;
    const double k = 250, force = 7;
    std::ostringstream points, quads, pulled, forces;
    for (int c = 0; c <= cells; ++c)
        points << c << " 0 0  " << c << " 1 0  ";
    for (int c = 0; c < cells; ++c)
        quads << 2 * c << ' ' << 2 * c + 2 << ' ' << 2 * c + 3 << ' ' << 2 * c + 1 << "  ";
    for (const int node : {2 * cells - 2, 2 * cells - 1, 2 * cells, 2 * cells + 1}) {
        pulled << node << ' ';
        forces << force << " 0 0  ";
    }
    auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")" +
                                    points.str() + "\" quads=\"" + quads.str() + R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <QuadBendingSprings stiffness=")" +
                                    std::to_string(k) +
                                    R"(" damping="0"/>
  <FixedProjectiveConstraint indices="0 1 2 3"/>
  <PartialFixedProjectiveConstraint fixAll="true" fixedDirections="0 1 1"/>
  <ConstantForceField indices=")" + pulled.str() +
                                    "\" forces=\"" + forces.str() + R"("/>
</Node>)");
    sim->step();
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    std::printf("QuadBendingSprings strip, F / k = %.6f m: displacement of columns 2..6 / (F / k):", force / k);
    for (int c = 2; c <= cells; ++c) {
        const double expected = (c / 2) * force / k; // c / 2 springs from column 0 (even c) or 1 (odd c)
        for (const int row : {0, 1}) {
            const Vec3& p = x[2 * c + row];
            EXPECT_NEAR(p.x() - c, expected, 1e-12) << "column " << c << " row " << row;
            EXPECT_NEAR(p.y(), row, 1e-15);
            EXPECT_EQ(p.z(), 0.0);
        }
        std::printf(" %.12f", (x[2 * c].x() - c) / (force / k));
    }
    std::printf(", %ld Newton iterations\n", sim->statistics().newtonIterations);
    EXPECT_LE(sim->statistics().newtonIterations, 2); // linear along the chains: one step and one to confirm
}

// One unit square, nodes 0 (0, 0), 1 (1, 0), 2 (0, 1), 3 (1, 1) as SOFA's grid
// numbers them, its quad (0 1 3 2): TriangleBendingSprings splits it along
// 0-3 and joins 1 to 2 across that diagonal. Points 0, 1 and 3 held, point 2
// on a weak rest-shape spring ks, pushed by F away from 1 along the diagonal:
// it moves by F / (n k + ks) along it and not across, n = 1 on a MeshTopology
// listing the quad, n = 2 on SOFA's grid, which lists it also as two
// triangles (the spring twice).
TEST(SofaBendingSprings, SquarePushedAlongItsDiagonal) {
    const double k = 40, ks = 3, force = 0.9;
    const Vec3 away = Vec3(-1, 1, 0).normalized(); // from 1 towards 2
    for (const bool grid : {false, true}) {
        SCOPED_TRACE(grid ? "RegularGridTopology" : "MeshTopology");
        const std::string topology =
            grid ? R"(<RegularGridTopology name="mesh" nx="2" ny="2" nz="1" xmin="0" xmax="1" ymin="0" ymax="1"
                       zmin="0" zmax="0"/>)"
                 : R"(<MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0  1 1 0" quads="0 1 3 2"/>)";
        std::ostringstream push;
        push.precision(17);
        push << force * away.x() << ' ' << force * away.y() << " 0";
        auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  )" + topology + R"(
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangleBendingSprings stiffness=")" +
                                        std::to_string(k) +
                                        R"(" damping="0"/>
  <RestShapeSpringsForceField points="2" stiffness=")" +
                                        std::to_string(ks) + R"("/>
  <FixedProjectiveConstraint indices="0 1 3"/>
  <ConstantForceField indices="2" forces=")" +
                                        push.str() + R"("/>
</Node>)");
        sim->step();
        const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
        const Vec3 moved = x[2] - Vec3(0, 1, 0);
        const double expected = force / ((grid ? 2 : 1) * k + ks);
        std::printf("square pushed along its diagonal (%s): moved %.12f m, closed form %.12f m, %ld Newton "
                    "iterations\n",
                    grid ? "grid, the spring twice" : "mesh", moved.dot(away), expected,
                    sim->statistics().newtonIterations);
        EXPECT_NEAR(moved.dot(away), expected, 1e-12);
        EXPECT_LT((moved - moved.dot(away) * away).norm(), 1e-12);
    }
}

} // namespace
} // namespace flexgraph
