// Boundary-surface extraction (framework/topology/BoundarySurface.h) and the
// Tetra2TriangleTopologicalMapping that puts it in a scene. On the paper's
// torus (1088 nodes, 3072 tetrahedra) the surface is closed, manifold and
// consistently oriented (every edge used once in each direction), has the
// Euler characteristic of a torus (0), and its outward orientation is checked
// by the divergence theorem: the surface integral of x . n / 3 equals the sum
// of the tetrahedra's volumes. A box grid split by Hexa2TetraTopologicalMapping
// has the expected triangle count. Bad input is refused.

#include <algorithm>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "components/contact/Obstacle.h"
#include "framework/topology/BoundarySurface.h"
#include "framework/topology/Topology.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

double tetVolume(const Tetrahedron& t, const std::vector<Vec3>& x) {
    return (x[t[1]] - x[t[0]]).dot((x[t[2]] - x[t[0]]).cross(x[t[3]] - x[t[0]])) / 6;
}

/// Volume enclosed by a closed triangle surface: sum of x0 . (x1 x x2) / 6 (divergence theorem).
double enclosedVolume(const std::vector<Triangle>& tris, const std::vector<Vec3>& x) {
    double v = 0;
    for (const Triangle& t : tris)
        v += x[t[0]].dot(x[t[1]].cross(x[t[2]])) / 6;
    return v;
}

struct SurfaceFacts {
    bool everyEdgeOnceEachWay = true;
    long edges = 0;
};

SurfaceFacts directedEdges(const std::vector<Triangle>& tris) {
    std::map<std::pair<Index, Index>, int> count;
    for (const Triangle& t : tris)
        for (int k = 0; k < 3; ++k)
            ++count[{t[k], t[(k + 1) % 3]}];
    SurfaceFacts f;
    for (const auto& [e, c] : count) {
        const auto back = count.find({e.second, e.first});
        if (c != 1 || back == count.end() || back->second != 1)
            f.everyEdgeOnceEachWay = false;
    }
    f.edges = static_cast<long>(count.size() / 2);
    return f;
}

const char* torusScene = R"(<Node name="root">
  <TorusMeshGenerator name="torus" radius="0.02605" crossSectionRadius="0.00155"/>
  <MeshTopology name="mesh" position="@torus.position" tetrahedra="@torus.tetrahedra"/>
  <Node name="surface">
    <TriangleSetTopologyContainer name="triangles"/>
    <Tetra2TriangleTopologicalMapping input="@../mesh" output="@triangles"/>
  </Node>
</Node>)";

TEST(BoundarySurface, ThePapersTorusIsAClosedOutwardTorus) {
    auto sim = test::makeSimulation(torusScene);
    const Topology& mesh = test::componentAt<Topology>(*sim, "/mesh");
    const std::vector<Vec3>& x = mesh.points();
    ASSERT_EQ(x.size(), 1088u);
    ASSERT_EQ(mesh.tetrahedra().size(), 3072u);
    const BoundarySurface s = extractBoundarySurface(mesh.tetrahedra());
    EXPECT_EQ(s.triangles.size(), 2048u); // 64 slices x 16 circle segments x 2
    EXPECT_EQ(s.vertices.size(), 1024u);  // every circle node; no centre node
    const SurfaceFacts f = directedEdges(s.triangles);
    EXPECT_TRUE(f.everyEdgeOnceEachWay);
    const long euler = long(s.vertices.size()) - f.edges + long(s.triangles.size());
    EXPECT_EQ(euler, 0);
    double volume = 0;
    for (const Tetrahedron& t : mesh.tetrahedra())
        volume += tetVolume(t, x);
    // Translation-invariant form: relative to the torus' own position too.
    EXPECT_NEAR(enclosedVolume(s.triangles, x), volume, 1e-12 * volume);
    std::printf("torus surface: %zu triangles, %zu vertices, %ld edges, chi = %ld, volume %.12g vs %.12g m^3\n",
                s.triangles.size(), s.vertices.size(), f.edges, euler, enclosedVolume(s.triangles, x), volume);

    // The mapping gives the same triangles, with the mesh's points.
    const Topology& mapped = test::componentAt<Topology>(*sim, "/surface/triangles");
    EXPECT_EQ(mapped.triangles(), s.triangles);
    EXPECT_EQ(mapped.points().size(), x.size());
    EXPECT_EQ(mapped.edges().size(), std::size_t(f.edges));
    // Deterministic: ordered by tetrahedron, and the same on a second call.
    EXPECT_TRUE(std::is_sorted(s.tetrahedron.begin(), s.tetrahedron.end()));
    EXPECT_EQ(extractBoundarySurface(mesh.tetrahedra()).triangles, s.triangles);
}

TEST(BoundarySurface, ABoxGridHasTwoTrianglesPerBoundaryQuad) {
    for (const char* swapping : {"false", "true"}) {
        SCOPED_TRACE(std::string("swapping ") + swapping);
        auto sim = test::makeSimulation(std::string(R"(<Node name="root">
  <RegularGridTopology name="grid" n="5 4 6" min="-1 0 2" max="1 3 4.5"/>
  <Node name="tetras">
    <TetrahedronSetTopologyContainer name="Container"/>
    <Hexa2TetraTopologicalMapping input="@../" output="@Container" swapping=")") +
                                        swapping + R"("/>
    <Node name="surface">
      <TriangleSetTopologyContainer name="Container"/>
      <Tetra2TriangleTopologicalMapping input="@../Container" output="@Container" flipNormals="true"/>
    </Node>
  </Node>
</Node>)");
        const Topology& tets = test::componentAt<Topology>(*sim, "/tetras/Container");
        const std::vector<Vec3>& x = tets.points();
        const BoundarySurface s = extractBoundarySurface(tets.tetrahedra());
        // cells 4 x 3 x 5: 2 triangles per boundary quad, 2 faces per axis pair
        EXPECT_EQ(s.triangles.size(), std::size_t(2 * 2 * (4 * 3 + 3 * 5 + 4 * 5)));
        EXPECT_EQ(s.vertices.size(), std::size_t(5 * 4 * 6 - 3 * 2 * 4));
        EXPECT_TRUE(directedEdges(s.triangles).everyEdgeOnceEachWay);
        EXPECT_NEAR(enclosedVolume(s.triangles, x), 2 * 3 * 2.5, 1e-12);
        // Every boundary triangle lies on a face of the box, its normal outward.
        const Vec3 centre(0, 1.5, 3.25);
        for (const Triangle& t : s.triangles) {
            const Vec3 n = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
            EXPECT_GT(n.dot((x[t[0]] + x[t[1]] + x[t[2]]) / 3 - centre), 0);
        }
        // flipNormals reverses every triangle: the enclosed volume turns negative.
        const Topology& inward = test::componentAt<Topology>(*sim, "/tetras/surface/Container");
        EXPECT_NEAR(enclosedVolume(inward.triangles(), inward.points()), -15, 1e-12);
    }
}

TEST(BoundarySurface, NonManifoldAndInconsistentMeshesAreRefused) {
    // Three tetrahedra on the face (0, 1, 2).
    const std::vector<Tetrahedron> fan = {{0, 1, 2, 3}, {0, 2, 1, 4}, {0, 1, 2, 5}};
    try {
        (void)extractBoundarySurface(fan);
        ADD_FAILURE() << "no error";
    } catch (const ComponentError& e) {
        EXPECT_NE(std::string(e.what()).find("belongs to 3 tetrahedra"), std::string::npos) << e.what();
    }
    // The same tetrahedron twice traverses its faces the same way.
    try {
        (void)extractBoundarySurface({{0, 1, 2, 3}, {1, 0, 3, 2}});
        ADD_FAILURE() << "no error";
    } catch (const ComponentError& e) {
        EXPECT_NE(std::string(e.what()).find("the same way"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)extractBoundarySurface({{0, 1, 1, 3}}), ComponentError);
    // One tetrahedron: its 4 faces, outward.
    const std::vector<Vec3> x = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
    const BoundarySurface one = extractBoundarySurface({{0, 1, 2, 3}});
    ASSERT_EQ(one.triangles.size(), 4u);
    EXPECT_NEAR(enclosedVolume(one.triangles, x), 1.0 / 6, 1e-15);
    EXPECT_TRUE(extractBoundarySurface({}).triangles.empty());
}

TEST(BoundarySurface, TheSurfaceFeedsAnExporterAndAnObstacle) {
    const std::string dir = test::temporaryFolder("surface-vtk");
    auto sim = test::makeSimulation(R"(<Node name="root">
  <RegularGridTopology name="grid" n="3 3 3" min="0 0 0" max="2 2 1"/>
  <MechanicalObject name="dofs"/>
  <Node name="tetras">
    <TetrahedronSetTopologyContainer name="Container"/>
    <Hexa2TetraTopologicalMapping input="@../" output="@Container"/>
    <Node name="surface">
      <TriangleSetTopologyContainer name="Container"/>
      <Tetra2TriangleTopologicalMapping input="@../Container" output="@Container"/>
      <VTKExporter filename="surface" edges="false" triangles="true" exportAtBegin="true"/>
    </Node>
  </Node>
  <MeshObstacle name="obstacle" topology="@tetras/surface/Container"/>
</Node>)");
    sim->setOutputDirectory(dir);
    sim->step();
    sim->finish();
    // 2 x 2 x 2 cells: 6 faces of 4 boundary quads, 2 triangles each = 48 cells in the file.
    const std::string vtu = test::readFile(dir + "/surface0.vtu");
    EXPECT_NE(vtu.find("NumberOfCells=\"48\""), std::string::npos) << vtu.substr(0, 400);
    // The obstacle sees the box from outside: positive above, negative inside, normal outward.
    const auto& obstacle = test::componentAt<Obstacle>(*sim, "/obstacle");
    SurfacePoint above, inside;
    ASSERT_TRUE(obstacle.closest(Vec3(1.2, 0.7, 1.25), 1.0, ShapePath::Bullet, above));
    EXPECT_NEAR(above.distance, 0.25, 1e-12);
    EXPECT_LT((above.normal - Vec3::UnitZ()).norm(), 1e-12);
    ASSERT_TRUE(obstacle.closest(Vec3(1.2, 0.7, 0.9), 1.0, ShapePath::Bullet, inside));
    EXPECT_NEAR(inside.distance, -0.1, 1e-12);
    std::filesystem::remove_all(dir);
}

TEST(BoundarySurface, TheMappingNeedsTetrahedra) {
    try {
        (void)test::makeSimulation(R"(<Node name="root">
  <MeshTopology name="mesh" position="0 0 0 1 0 0 0 1 0" triangles="0 1 2"/>
  <TriangleSetTopologyContainer name="surface"/>
  <Tetra2TriangleTopologicalMapping input="@mesh" output="@surface"/>
</Node>)");
        ADD_FAILURE() << "no error";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("has no tetrahedra"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace flexgraph
