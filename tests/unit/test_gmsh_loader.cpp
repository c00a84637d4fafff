// MeshGmshLoader on the same two-tetrahedron mesh written in Gmsh's ASCII
// formats 2.2 and 4.1 (tests/data/meshes): the same points, renumbered from
// the tags 10..50 in file order, the same elements, SOFA's scale3d and
// translation, and a topology copying everything with src="@loader". The
// errors are in tests/data/bad/gmsh_*.xml.

#include <gtest/gtest.h>

#include "components/topology/MeshTopology.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

std::unique_ptr<Simulation> load(const std::string& mesh, const std::string& extra = "") {
    return test::makeSimulation(R"(<Node name="root">
  <MeshGmshLoader name="loader" filename=")" +
                                std::string(FLEXGRAPH_SOURCE_DIR) + "/tests/data/meshes/" + mesh + "\" " + extra + R"(/>
  <MeshTopology name="mesh" src="@loader"/>
</Node>)");
}

TEST(GmshLoader, BothFormatsGiveTheSameMesh) {
    for (const std::string file : {"two_tets_v2.msh", "two_tets_v4.msh"}) {
        SCOPED_TRACE(file);
        auto sim = load(file);
        const auto& mesh = test::componentAt<MeshTopology>(*sim, "/mesh");
        const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
        EXPECT_EQ(mesh.points(), points);
        EXPECT_EQ(mesh.tetrahedra(), (std::vector<Tetrahedron>{{0, 1, 2, 3}, {1, 2, 3, 4}}));
        EXPECT_EQ(mesh.triangles(), (std::vector<Triangle>{{0, 1, 2}}));
        EXPECT_EQ(mesh.edges(), (std::vector<Edge>{{0, 1}}));
    }
}

TEST(GmshLoader, ScalesThenTranslates) {
    auto sim = load("two_tets_v4.msh", R"(scale3d="2 3 4" translation="1 0 -1")");
    const auto& points = test::componentAt<MeshTopology>(*sim, "/mesh").points();
    EXPECT_EQ(points[4], Vec3(3, 3, 3));
    EXPECT_EQ(points[0], Vec3(1, 0, -1));
}

} // namespace
} // namespace flexgraph
