// MeshGmshLoader and MeshVTKLoader on the same two-tetrahedron mesh written
// in Gmsh's ASCII formats 1, 2.2 and 4.1, as legacy VTK files (ASCII and
// binary) and as VTK XML (ascii, zlib-compressed base64, appended raw)
// (tests/data/meshes): the same points (Gmsh's tags 10..50 renumbered in file
// order), the same elements, SOFA's scale3d and translation, and a topology
// copying everything with src="@loader". The errors are in
// tests/data/bad/gmsh_*.xml and vtk_*.xml.

#include <gtest/gtest.h>

#include "components/topology/MeshTopology.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

/// The mesh loaded by the loader for its extension, and copied by a topology.
std::unique_ptr<Simulation> load(const std::string& mesh, const std::string& extra = "") {
    const std::string loader = mesh.ends_with(".msh") ? "MeshGmshLoader" : "MeshVTKLoader";
    const std::string file = std::string(FLEXGRAPH_SOURCE_DIR) + "/tests/data/meshes/" + mesh;
    return test::makeSimulation("<Node name=\"root\">\n  <" + loader + " name=\"loader\" filename=\"" + file + "\" " +
                                extra + "/>\n  <MeshTopology name=\"mesh\" src=\"@loader\"/>\n</Node>");
}

TEST(MeshLoaders, EveryFormatGivesTheSameMesh) {
    for (const std::string file :
         {"two_tets_v1.msh", "two_tets_v2.msh", "two_tets_v4.msh", "two_tets.vtk", "two_tets_binary.vtk",
          "two_tets.vtu", "two_tets_zlib.vtu", "two_tets_appended.vtu"}) {
        SCOPED_TRACE(file);
        auto sim = load(file, R"(createSubelements="false")"); // Gmsh's default is true, as SOFA's
        const auto& mesh = test::componentAt<MeshTopology>(*sim, "/mesh");
        const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
        EXPECT_EQ(mesh.points(), points);
        EXPECT_EQ(mesh.tetrahedra(), (std::vector<Tetrahedron>{{0, 1, 2, 3}, {1, 2, 3, 4}}));
        EXPECT_EQ(mesh.triangles(), (std::vector<Triangle>{{0, 1, 2}}));
        EXPECT_EQ(mesh.edges(), (std::vector<Edge>{{0, 1}}));
    }
}

TEST(MeshLoaders, ScalesThenTranslates) {
    auto sim = load("two_tets.vtk", R"(scale3d="2 3 4" translation="1 0 -1")");
    const auto& points = test::componentAt<MeshTopology>(*sim, "/mesh").points();
    EXPECT_EQ(points[4], Vec3(3, 3, 3));
    EXPECT_EQ(points[0], Vec3(1, 0, -1));
}

TEST(MeshLoaders, MeshTopologyReadsAFileItself) {
    // SOFA's MeshTopology filename="mesh/cube.obj": the OBJ reader's points and elements, quads kept.
    const std::string file = std::string(FLEXGRAPH_SOURCE_DIR) + "/tests/data/meshes/square.obj";
    auto sim = test::makeSimulation("<Node name=\"root\">\n  <MeshTopology name=\"mesh\" filename=\"" + file +
                                    "\"/>\n</Node>");
    const auto& mesh = test::componentAt<MeshTopology>(*sim, "/mesh");
    EXPECT_EQ(mesh.points().size(), 5u);
    EXPECT_EQ(mesh.quads(), (std::vector<Quad>{{0, 1, 2, 3}}));
    EXPECT_EQ(mesh.triangles(), (std::vector<Triangle>{{1, 4, 2}}));
    EXPECT_EQ(mesh.edges(), (std::vector<Edge>{{0, 2}, {2, 4}}));
    for (const std::string& extra : {std::string(R"(triangles="0 1 2")"), std::string(R"(src="@loader")")}) {
        try {
            test::makeSimulation("<Node name=\"root\">\n  <MeshOBJLoader name=\"loader\" filename=\"" + file +
                                 "\"/>\n  <MeshTopology name=\"mesh\" filename=\"" + file + "\" " + extra +
                                 "/>\n</Node>");
            ADD_FAILURE() << extra << " was accepted with filename";
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find("/root/mesh"), std::string::npos) << e.what();
        }
    }
}

} // namespace
} // namespace flexgraph
