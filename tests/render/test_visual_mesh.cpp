// VisualMesh (SOFA's): each element of the topology drawn on its own, pulled
// toward its centre by elementSpace, faces turned outward; only the highest
// dimension is drawn; vertexValues (a Vec1 state's positions) give the
// vertices the colour map's colour from the values' minimum to maximum; in a
// frame the gaps between elements show the background.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "framework/render/Renderer.h"
#include "framework/render/SnapshotRecorder.h"
#include "framework/render/VisualModel.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

RenderScene gather(Simulation& sim) {
    return SnapshotRecorder(sim, test::temporaryFolder("visualmesh"), {}).gatherScene();
}

const char* const tetrahedron = R"(<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <MeshTopology name="mesh" tetrahedra="0 1 2 3" triangles="0 1 2"/>
  <VisualMesh name="visual" position="@dofs.position" topology="@mesh" elementSpace="0.2" EXTRA/>
</Node>)";

std::string withExtra(const std::string& extra) {
    std::string xml = tetrahedron;
    xml.replace(xml.find("EXTRA"), 5, extra);
    return xml;
}

TEST(VisualMesh, TetrahedronIsShrunkTowardItsCentreWithOutwardFaces) {
    auto sim = test::makeSimulation(withExtra(""));
    const RenderScene scene = gather(*sim);
    ASSERT_EQ(scene.meshes.size(), 1u);
    const SurfaceMesh& m = scene.meshes[0];
    EXPECT_EQ(m.triangleCount(), 4u); // the tetrahedron's faces only, not the topology's triangle
    ASSERT_EQ(m.positions.size(), 12u);
    const Eigen::Vector3f centre(0.25f, 0.25f, 0.25f);
    const Eigen::Vector3f corners[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        // Each drawn vertex is c + 0.8 (p - c) for one corner p.
        double nearest = 1e9;
        for (const Eigen::Vector3f& p : corners)
            nearest = std::min(nearest, double((m.positions[i] - (centre + 0.8f * (p - centre))).norm()));
        EXPECT_LT(nearest, 1e-6) << "vertex " << i;
        EXPECT_GT(m.normals[i].dot(m.positions[i] - centre), 0.0f) << "vertex " << i;
    }
}

TEST(VisualMesh, HexahedraAndQuadsOfAGrid) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <Node name="block">
    <RegularGridTopology name="grid" n="3 2 2" min="0 0 0" max="2 1 1"/>
    <MechanicalObject name="dofs"/>
    <VisualMesh position="@dofs.position" topology="@grid"/>
  </Node>
  <Node name="sheet">
    <RegularGridTopology name="grid" n="3 3 1" min="0 0 2" max="2 2 2"/>
    <MechanicalObject name="dofs"/>
    <VisualMesh position="@dofs.position" topology="@grid"/>
  </Node>
</Node>)");
    const RenderScene scene = gather(*sim);
    ASSERT_EQ(scene.meshes.size(), 2u);
    EXPECT_EQ(scene.meshes[0].triangleCount(), 2u * 6u * 2u); // 2 hexahedra, 6 quads each, 2 triangles a quad
    EXPECT_EQ(scene.meshes[1].triangleCount(), 4u * 2u);      // 4 quads
    // The hexahedra's normals point away from their own centres (x = 0.5 and 1.5).
    const SurfaceMesh& hexes = scene.meshes[0];
    for (std::size_t i = 0; i < hexes.positions.size(); ++i) {
        const float cx = hexes.positions[i].x() < 1 ? 0.5f : 1.5f;
        EXPECT_GT(hexes.normals[i].dot(hexes.positions[i] - Eigen::Vector3f(cx, 0.5f, 0.5f)), 0.0f);
    }
}

// SOFA's element-FEM cells: a prism (5 faces: 2 triangles, 3 quads = 8
// triangles) and a pyramid (a quad and 4 triangles = 6), each shrunk toward
// its own centre with its faces turned outward, whatever the node order
// (the pyramid is listed clockwise from above, as SOFA's example lists some).
TEST(VisualMesh, PrismsAndPyramidsOfTheElementFemApi) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MeshTopology name="cells" prisms="0 1 2 3 4 5" pyramids="6 9 8 7 10"
      position="0 0 0  1 0 0  0 1 0  0 0 1  1 0 1  0 1 1   3 0 0  4 0 0  4 1 0  3 1 0  3.5 0.5 1"/>
  <MechanicalObject name="dofs"/>
  <VisualMesh position="@dofs.position" topology="@cells" elementSpace="0.2"/>
</Node>)");
    const RenderScene scene = gather(*sim);
    ASSERT_EQ(scene.meshes.size(), 1u);
    const SurfaceMesh& m = scene.meshes[0];
    EXPECT_EQ(m.triangleCount(), 8u + 6u);
    const Eigen::Vector3f prismCentre(1.0f / 3, 1.0f / 3, 0.5f), pyramidCentre(3.5f, 0.5f, 0.2f);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const Eigen::Vector3f c = m.positions[i].x() < 2 ? prismCentre : pyramidCentre;
        EXPECT_GT(m.normals[i].dot(m.positions[i] - c), 0.0f) << "vertex " << i;
    }
}

TEST(VisualMesh, VertexValuesGoThroughTheColorMapFromMinimumToMaximum) {
    // Values 0, 1, 2, 3 at the corners, from a Vec1 state; map red to blue.
    auto colored = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <Node name="heat">
    <MechanicalObject name="values" template="Vec1d" position="0 1 2 3"/>
  </Node>
  <MeshTopology name="mesh" tetrahedra="0 1 2 3"/>
  <VisualMesh name="visual" position="@dofs.position" topology="@mesh" elementSpace="0"
              vertexValues="@heat/values.position" colorMap="#FF0000 #0000FF" lighting="false"/>
</Node>)");
    const RenderScene scene = gather(*colored);
    const SurfaceMesh& m = scene.meshes.at(0);
    EXPECT_FALSE(m.lit);
    const Eigen::Vector3f corners[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        for (int c = 0; c < 4; ++c)
            if ((m.positions[i] - corners[c]).norm() < 1e-6) {
                EXPECT_NEAR(m.colors[i].r, 1.0 - c / 3.0, 1e-6) << "corner " << c;
                EXPECT_NEAR(m.colors[i].g, 0.0, 1e-6);
                EXPECT_NEAR(m.colors[i].b, c / 3.0, 1e-6) << "corner " << c;
            }
}

TEST(VisualMesh, DisabledDrawsNothing) {
    auto sim = test::makeSimulation(withExtra("enable=\"false\""));
    EXPECT_TRUE(gather(*sim).meshes.empty());
}

TEST(VisualMesh, FrameShowsTheElementsAndTheGapsBetweenThem) {
    // Two unit hexahedra side by side along x, seen from +z, unlit: their faces
    // show the hexahedron colour; the gap at x = 1 (each pulled 0.15 of the way
    // to its centre) shows the background.
    auto sim = test::makeSimulation(R"(<Node name="root">
  <OffscreenCamera name="camera" position="1 0.5 6" lookAt="1 0.5 0" up="0 1 0" fieldOfView="30"
                   width="400" height="200"/>
  <RegularGridTopology name="grid" n="3 2 2" min="0 0 0" max="2 1 1"/>
  <MechanicalObject name="dofs"/>
  <VisualMesh position="@dofs.position" topology="@grid" elementSpace="0.3" lighting="false"/>
</Node>)");
    const CameraView view = test::componentAt<RenderCamera>(*sim, "/root/camera").view();
    RenderScene scene = gather(*sim);
    scene.ground = false;
    Renderer renderer;
    const Image image = renderer.render(scene, view);
    // The hexahedron colour (linear 0.25 0.65 0.35) in sRGB bytes.
    const auto srgb = [](float c) {
        return static_cast<int>(std::lround(255 * std::pow(c, 1 / 2.2)));
    };
    // The pixel column of x = 0.5 (the first element's middle) on the blocks' top face, z = 0.85.
    const double halfWidth = std::tan(15 * std::numbers::pi / 180) * (6 - 0.85) * view.width / view.height;
    const int column = static_cast<int>((0.5 - 1) / halfWidth * view.width / 2 + view.width / 2);
    const std::uint8_t* element = image.pixel(column, view.height / 2);
    EXPECT_NEAR(element[0], srgb(0.25f), 3);
    EXPECT_NEAR(element[1], srgb(0.65f), 3);
    EXPECT_NEAR(element[2], srgb(0.35f), 3);
    const std::uint8_t* gap = image.pixel(view.width / 2, view.height / 2); // x = 1, between the elements
    EXPECT_EQ(gap[0], 255);
    EXPECT_EQ(gap[1], 255);
    EXPECT_EQ(gap[2], 255);
}

} // namespace
} // namespace flexgraph
