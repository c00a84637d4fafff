// RegularGridTopology (SOFA's numbering, p0, cellWidth, flat grids, element
// lists) and Hexa2TetraTopologicalMapping (6 positive tetrahedra per
// hexahedron, a conforming split with and without swapping, SOFA's order).

#include <map>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "components/topology/HexahedronSplit.h"
#include "framework/topology/Topology.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

std::unique_ptr<Simulation> grid(const std::string& attributes, const std::string& more = "") {
    return test::makeSimulation(R"(<Node name="root">
  <RegularGridTopology name="grid" )" +
                                attributes +
                                R"(/>
  <MechanicalObject name="dofs"/>)" +
                                more + "\n</Node>");
}

double volume(const Tetrahedron& t, const std::vector<Vec3>& x) {
    return (x[t[1]] - x[t[0]]).dot((x[t[2]] - x[t[0]]).cross(x[t[3]] - x[t[0]])) / 6;
}

std::string errorOf(const std::string& attributes) {
    try {
        (void)grid(attributes);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "no error";
}

TEST(RegularGrid, NodesCellsAndElementsFollowSofa) {
    auto sim = grid(R"(n="3 4 2" min="0 0 0" max="1 1.5 2")");
    const Topology& g = test::componentAt<Topology>(*sim, "/grid");
    ASSERT_EQ(g.points().size(), 24u);
    // node i + 3 (j + 4 k) at (i/2, j/2, 2k)
    EXPECT_EQ(g.points()[1 + 3 * (2 + 4 * 1)], Vec3(0.5, 1.0, 2.0));
    ASSERT_EQ(g.hexahedra().size(), 2u * 3u * 1u);
    const Hexahedron first = {0, 1, 4, 3, 12, 13, 16, 15};
    EXPECT_EQ(g.hexahedra()[0], first);
    // quads: normal to z (2 x 3 x 2) + normal to y (2 x 4 x 1) + normal to x (3 x 3 x 1)
    EXPECT_EQ(g.quads().size(), 12u + 8u + 9u);
    EXPECT_EQ(g.triangles().size(), 2 * g.quads().size());
    // edges of those triangles: the grid lines plus one diagonal per quad
    const std::size_t lines = 2 * 4 * 2 + 3 * 3 * 2 + 3 * 4 * 1;
    EXPECT_EQ(g.edges().size(), lines + g.quads().size());
    // The state takes the grid's nodes.
    EXPECT_EQ(test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value(), g.points());

    auto plain = grid(R"(n="3 4 2" max="1 1.5 2" computeTriangleList="false" computeQuadList="false")");
    const Topology& p = test::componentAt<Topology>(*plain, "/grid");
    EXPECT_TRUE(p.quads().empty());
    EXPECT_TRUE(p.triangles().empty());
    EXPECT_EQ(p.edges().size(), lines); // without triangles: the grid lines
}

TEST(RegularGrid, TheStateMayComeFirst) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject name="dofs"/>
  <RegularGridTopology name="grid" n="2 3 2"/>
</Node>)");
    EXPECT_EQ(test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value().size(), 12u);
}

TEST(RegularGrid, OffsetCellWidthAndFlatGrids) {
    auto shifted = grid(R"(n="2 2 2" min="0 0 0" max="1 1 2.7" p0="4 0 0")");
    const Topology& s = test::componentAt<Topology>(*shifted, "/grid");
    EXPECT_EQ(s.points().front(), Vec3(4, 0, 0));
    EXPECT_EQ(s.points().back(), Vec3(5, 1, 2.7));

    auto widths = grid(R"(min="0 0 0" max="1 0.5 0.25" cellWidth="0.25")");
    EXPECT_EQ(test::componentAt<Topology>(*widths, "/grid").points().size(), 5u * 3u * 2u);

    // n = 1 on y: SOFA puts the layer in the middle of min and max; no hexahedra.
    auto flat = grid(R"(n="3 1 2" min="0 0 0" max="2 1 1")");
    const Topology& f = test::componentAt<Topology>(*flat, "/grid");
    EXPECT_EQ(f.points()[0], Vec3(0, 0.5, 0));
    EXPECT_TRUE(f.hexahedra().empty());
    EXPECT_EQ(f.quads().size(), 2u);
}

TEST(RegularGrid, SofasOlderAttributesMeanTheSame) {
    auto older = grid(R"(nx="4" ny="4" nz="5" xmin="-9" xmax="-6" ymin="0" ymax="3" zmin="0" zmax="19")");
    auto newer = grid(R"(n="4 4 5" min="-9 0 0" max="-6 3 19")");
    EXPECT_EQ(test::componentAt<Topology>(*older, "/grid").points(),
              test::componentAt<Topology>(*newer, "/grid").points());
    auto scaled = grid(R"(nx="2" ny="2" nz="2" xmin="0" xmax="1" ymin="0" ymax="1" zmin="0" zmax="1" scale="2")");
    EXPECT_EQ(test::componentAt<Topology>(*scaled, "/grid").points().back(), Vec3(2, 2, 2));
    EXPECT_NE(errorOf(R"(nx="4" ny="4")").find("give all of nx, ny and nz"), std::string::npos);
    EXPECT_NE(errorOf(R"(nx="4" ny="4" nz="4" n="4 4 4")").find("either n or nx ny nz"), std::string::npos);
    EXPECT_NE(errorOf(R"(xmin="0" xmax="1")").find("give all six"), std::string::npos);
    EXPECT_NE(errorOf(R"(scale="2")").find("scale applies to xmin"), std::string::npos);
    // SOFA allows a reversed box (xmin 20, xmax -20): here min must be below max.
    EXPECT_NE(errorOf(R"(nx="2" ny="1" nz="2" xmin="20" xmax="-20" ymin="-3" ymax="-3" zmin="-20" zmax="20")")
                  .find("min 20 must be below max -20 along x"),
              std::string::npos);
}

TEST(RegularGrid, BadResolutionsAndBoxesAreErrors) {
    EXPECT_NE(errorOf(R"(n="3 0 2")").find("every axis needs at least 1 node (y has 0)"), std::string::npos);
    EXPECT_NE(errorOf(R"(min="0 0 0" max="1 0 1")").find("must be below max 0 along y"), std::string::npos);
    EXPECT_NE(errorOf(R"(n="2 2 2" cellWidth="0.1")").find("either n or cellWidth"), std::string::npos);
    EXPECT_NE(errorOf(R"(createTexCoords="true")").find("not supported"), std::string::npos);
    EXPECT_NE(errorOf(R"(n="3 -1 2")").find("bad value for 'n'"), std::string::npos);
}

/// Tetrahedral faces: each sorted face with the number of tetrahedra using it.
std::map<std::array<Index, 3>, int> faceUse(const std::vector<Tetrahedron>& tets) {
    std::map<std::array<Index, 3>, int> use;
    for (const Tetrahedron& t : tets)
        for (int skip = 0; skip < 4; ++skip) {
            std::array<Index, 3> f{};
            for (int k = 0, m = 0; k < 4; ++k)
                if (k != skip)
                    f[m++] = t[k];
            std::sort(f.begin(), f.end());
            ++use[f];
        }
    return use;
}

TEST(Hexa2Tetra, SixPositiveConformingTetrahedraPerCell) {
    for (const char* swapping : {"false", "true"}) {
        SCOPED_TRACE(std::string("swapping ") + swapping);
        auto sim = grid(R"(n="4 3 5" min="0 0 0" max="3 1 2")", std::string(R"(
  <Node name="tetras">
    <TetrahedronSetTopologyContainer name="Container"/>
    <TetrahedronSetTopologyModifier/>
    <TetrahedronSetGeometryAlgorithms template="Vec3"/>
    <Hexa2TetraTopologicalMapping input="@../" output="@Container" swapping=")") +
                                                                    swapping + R"("/>
  </Node>)");
        const Topology& t = test::componentAt<Topology>(*sim, "/tetras/Container");
        const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
        ASSERT_EQ(t.tetrahedra().size(), 6u * 3 * 2 * 4);
        double total = 0, smallest = 1;
        for (const Tetrahedron& e : t.tetrahedra()) {
            total += volume(e, x);
            smallest = std::min(smallest, volume(e, x));
        }
        EXPECT_NEAR(total, 6.0, 1e-12);
        EXPECT_NEAR(smallest, 1.0 * 0.5 * 0.5 / 6, 1e-15); // every tetrahedron is 1/6 of its cell
        // Conforming: every face is used by one tetrahedron (boundary) or two (inside).
        int boundary = 0;
        for (const auto& [face, n] : faceUse(t.tetrahedra())) {
            EXPECT_LE(n, 2);
            boundary += n == 1;
        }
        EXPECT_EQ(boundary, 2 * 2 * (3 * 2 + 2 * 4 + 3 * 4));
        // The container lists the tetrahedra's faces and edges, as SOFA's does.
        EXPECT_EQ(t.triangles().size(), faceUse(t.tetrahedra()).size());
        EXPECT_FALSE(t.edges().empty());
    }
}

TEST(Hexa2Tetra, SofasOrderAndMirrors) {
    const Hexahedron c = {0, 1, 2, 3, 4, 5, 6, 7};
    const auto plain = hexsplit::split(c, {false, false, false});
    EXPECT_EQ(plain[0], (Tetrahedron{0, 5, 1, 6}));
    EXPECT_EQ(plain[5], (Tetrahedron{7, 5, 4, 0}));
    // One mirror: the vertex order of SOFA's "swapped" branch.
    const auto mirrored = hexsplit::split(c, {true, false, false});
    EXPECT_EQ(mirrored[0], (Tetrahedron{1, 4, 7, 0}));
    // Unit-cube corners: all 6 tetrahedra positive for any combination of mirrors.
    const std::vector<Vec3> x = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    for (int m = 0; m < 8; ++m)
        for (const Tetrahedron& t : hexsplit::split(c, {bool(m & 1), bool(m & 2), bool(m & 4)}))
            EXPECT_NEAR(volume(t, x), 1.0 / 6, 1e-15) << "mirrors " << m;
}

TEST(Hexa2Tetra, BadMappingsAreErrors) {
    const auto errorOfScene = [](const std::string& xml) {
        try {
            (void)test::makeSimulation(xml);
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(errorOfScene(R"(<Node name="root"><RegularGridTopology n="3 1 3"/>
      <Node name="t"><TetrahedronSetTopologyContainer name="c"/>
      <Hexa2TetraTopologicalMapping input="@../" output="@c"/></Node></Node>)")
                  .find("has no hexahedra"),
              std::string::npos);
    EXPECT_NE(errorOfScene(R"(<Node name="root"><RegularGridTopology/>
      <Node name="t"><TriangleSetTopologyContainer name="c"/>
      <Hexa2TetraTopologicalMapping input="@../" output="@c"/></Node></Node>)")
                  .find("cannot hold tetrahedra"),
              std::string::npos);
    EXPECT_NE(errorOfScene(R"(<Node name="root"><RegularGridTopology/><TetrahedronSetTopologyContainer name="c"/>
      <Node name="t"><Hexa2TetraTopologicalMapping input="@../" output="@../c"/></Node></Node>)")
                  .find("several topologies"),
              std::string::npos);
    EXPECT_NE(errorOfScene(R"(<Node name="root"><RegularGridTopology name="g"/>
      <TetrahedronSetTopologyContainer name="c" tetrahedra="0 1 2 3"/>
      <Hexa2TetraTopologicalMapping input="@g" output="@c"/></Node>)")
                  .find("its elements come from the mapping"),
              std::string::npos);
    EXPECT_NE(errorOfScene(R"(<Node name="root"><RegularGridTopology name="g"/>
      <Node name="t"><TetrahedronSetTopologyContainer name="c"/></Node>
      <Hexa2TetraTopologicalMapping input="@g" output="@t/c"/></Node>)")
                  .find("must be in this mapping's node"),
              std::string::npos);
    EXPECT_NE(errorOfScene(R"(<Node name="root"><TetrahedronSetTopologyModifier/></Node>)")
                  .find("needs a topology container"),
              std::string::npos);
    // Below a container of a lower level, refused; beside a MeshTopology (any level), accepted, as in SOFA.
    EXPECT_NE(errorOfScene(R"(<Node name="root"><TriangleSetTopologyContainer triangles="0 1 2"/>
      <TetrahedronSetGeometryAlgorithms/></Node>)")
                  .find("needs a topology container of its kind"),
              std::string::npos);
    EXPECT_EQ(errorOfScene(R"(<Node name="root"><MeshTopology position="0 0 0  1 0 0  0 1 0" triangles="0 1 2"/>
      <EdgeSetGeometryAlgorithms/></Node>)"),
              "no error");
}

} // namespace
} // namespace flexgraph
