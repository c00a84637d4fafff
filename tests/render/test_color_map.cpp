// Colour maps and colour bars: viridis' published control points; a flat
// strip with a linear scalar x on [0, 1] shows map(x) at its pixels (unlit,
// so the frame holds the map's sRGB bytes); per-tetrahedron and per-edge
// fields are averaged to the vertices by rest volume and length; the colour
// bar lies where ColorBarPainter states, its gradient from map(0) at the
// bottom to map(1) at the top, with its labels; frames are byte-identical.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "framework/render/ColorBar.h"
#include "framework/render/ColorMap.h"
#include "framework/render/Renderer.h"
#include "framework/render/SnapshotRecorder.h"
#include "framework/render/VisualModel.h"
#include "framework/topology/Topology.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

RenderScene gather(Simulation& sim) {
    return SnapshotRecorder(sim, test::temporaryFolder("colour"), {}).gatherScene();
}

/// The pixel (column, row from the top) where the camera sees world point p.
std::array<int, 2> project(const CameraView& view, const Vec3& p) {
    const Eigen::Vector4d clip = projectionMatrix(view, 0.1, 10) * viewMatrix(view) * p.homogeneous();
    const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
    return {static_cast<int>(std::floor((x + 1) / 2 * view.width)),
            static_cast<int>(std::floor((1 - y) / 2 * view.height))};
}

void expectPixel(const Image& image, int x, int y, std::array<std::uint8_t, 3> expected, int tolerance) {
    const std::uint8_t* p = image.pixel(x, y);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(p[k], expected[k], tolerance) << "pixel (" << x << ", " << y << ") channel " << k;
}

/// A strip x in [0, 1], y in [0, 0.2] of 20 x 1 quads, colorField = x at each vertex.
std::string stripScene(const std::string& extra) {
    std::string positions, triangles, field;
    for (int k = 0; k <= 20; ++k) {
        positions += std::to_string(k / 20.0) + " 0 0  " + std::to_string(k / 20.0) + " 0.2 0  ";
        field += std::to_string(k / 20.0) + " " + std::to_string(k / 20.0) + " ";
        if (k < 20) {
            const int a = 2 * k, b = a + 1, c = a + 2, d = a + 3;
            triangles += std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(d) + " " +
                         std::to_string(a) + " " + std::to_string(d) + " " + std::to_string(b) + " ";
        }
    }
    return R"(<Node name="root">
  <OffscreenCamera name="camera" position="0.5 0.1 1.5" lookAt="0.5 0.1 0" up="0 1 0" fieldOfView="30"
                   width="400" height="200"/>
  <MechanicalObject name="dofs" position=")" +
           positions + R"("/>
  <MeshTopology name="mesh" triangles=")" +
           triangles + R"("/>
  <OglModel name="surface" colorField=")" +
           field + "\" colorRange=\"0 1\" " + extra + "/>\n</Node>";
}

TEST(ColorMap, ViridisHasItsPublishedControlPoints) {
    const ColorMap viridis = *ColorMap::named("viridis");
    const auto close = [](std::array<double, 3> a, std::array<double, 3> b) {
        return std::abs(a[0] - b[0]) < 1e-12 && std::abs(a[1] - b[1]) < 1e-12 && std::abs(a[2] - b[2]) < 1e-12;
    };
    EXPECT_TRUE(close(viridis.srgb(0), {0.267004, 0.004874, 0.329415}));
    EXPECT_TRUE(close(viridis.srgb(128.0 / 255), {0.127568, 0.566949, 0.550556}));
    EXPECT_TRUE(close(viridis.srgb(1), {0.993248, 0.906157, 0.143936}));
    EXPECT_TRUE(close(viridis.srgb(-3), viridis.srgb(0))); // clamped
    // The renderer's linear colour: sRGB to the power 2.2.
    EXPECT_NEAR(viridis.at(1).r, std::pow(0.993248, 2.2), 1e-6);
    EXPECT_FALSE(ColorMap::named("jet"));
    EXPECT_EQ(normalizedScalar(5, 0, 10), 0.5);
    EXPECT_EQ(normalizedScalar(50, 0, 10), 1.0);
}

TEST(ColorMap, TicksAreRoundValuesWithAnSIPrefix) {
    const ColorBarTicks a = colorBarTicks(0, 40000, "J/m³");
    EXPECT_EQ(a.labels, (std::vector<std::string>{"0", "10", "20", "30", "40"}));
    EXPECT_EQ(a.unit, "kJ/m³");
    EXPECT_DOUBLE_EQ(a.values.back(), 40000);
    const ColorBarTicks b = colorBarTicks(0, 1, "");
    EXPECT_EQ(b.labels, (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
    EXPECT_EQ(b.unit, "");
    const ColorBarTicks c = colorBarTicks(-0.003, 0.002, "m");
    EXPECT_EQ(c.unit, "mm");
    EXPECT_EQ(c.labels.front(), "-3");
}

TEST(ColorMap, LinearFieldOnAFlatStripShowsTheMapAtEachPixel) {
    auto sim = test::makeSimulation(stripScene("lighting=\"false\""));
    const CameraView view = test::componentAt<RenderCamera>(*sim, "/root/camera").view();
    Renderer renderer;
    const Image image = renderer.render(gather(*sim), view);
    const ColorMap viridis = *ColorMap::named("viridis");
    // The strip faces the camera: a pixel's centre sees x = 0.5 + ndc tan(fov/2) aspect d.
    const double halfWidth = std::tan(15 * std::numbers::pi / 180) * 1.5 * view.width / view.height;
    const auto [x0, y0] = project(view, Vec3(0, 0.1, 0));
    const auto [x1, y1] = project(view, Vec3(1, 0.1, 0));
    for (int px = x0 + 1; px < x1; ++px) {
        const double x = 0.5 + ((px + 0.5) / view.width * 2 - 1) * halfWidth;
        // Colours are interpolated in linear light between the vertices (x = k / 20), then shown in sRGB.
        const double k = std::clamp(std::floor(20 * x), 0.0, 19.0), w = 20 * x - k;
        const RenderColor a = viridis.at(k / 20), b = viridis.at((k + 1) / 20);
        const auto shown = [&](float ca, float cb) {
            return static_cast<std::uint8_t>(std::lround(255 * std::pow((1 - w) * ca + w * cb, 1 / 2.2)));
        };
        SCOPED_TRACE("x = " + std::to_string(x));
        expectPixel(image, px, y0, {shown(a.r, b.r), shown(a.g, b.g), shown(a.b, b.b)}, 2);
        // Within a few levels of map(x) itself: the map is piecewise linear in sRGB, the
        // interpolation linear in light between vertices 0.05 apart.
        expectPixel(image, px, y0, viridis.srgb8(x), 6);
    }
    // The left end is map(0), the right end map(1).
    expectPixel(image, x0 + 1, y0, viridis.srgb8(0), 6);
    expectPixel(image, x1 - 1, y1, viridis.srgb8(1), 3);
    // Lit, the same hue: bright red and green, little blue at the yellow end.
    auto lit = test::makeSimulation(stripScene(""));
    const Image shaded = renderer.render(gather(*lit), view);
    const std::uint8_t* p = shaded.pixel(x1 - 1, y1);
    EXPECT_GT(p[0], 150);
    EXPECT_GT(p[1], 150);
    EXPECT_LT(p[2], 120);
}

TEST(ColorMap, ColorBarIsWhereThePainterPutsItWithTheMapsGradient) {
    auto sim = test::makeSimulation(
        stripScene("showColorBar=\"true\" colorBarTitle=\"strain energy density\" colorBarUnit=\"J/m³\""));
    const RenderScene scene = gather(*sim);
    ASSERT_EQ(scene.colorBars.size(), 1u);
    EXPECT_EQ(scene.colorBars[0].min, 0);
    EXPECT_EQ(scene.colorBars[0].max, 1);
    EXPECT_EQ(scene.colorBars[0].unit, "J/m³");
    const CameraView view = test::componentAt<RenderCamera>(*sim, "/root/camera").view();
    Renderer renderer;
    const Image image = renderer.render(scene, view);

    // Where the bar goes: the painter on a blank frame of the same size.
    ColorBarPainter painter;
    Image blank{view.width, view.height, std::vector<std::uint8_t>(3 * view.width * view.height, 255)};
    painter.paint(blank, scene.colorBars);
    ASSERT_EQ(painter.strips().size(), 1u);
    const ColorBarPainter::Box box = painter.strips()[0];
    EXPECT_GT(box.x0, view.width / 2); // at the right edge
    EXPECT_GT(box.x1, view.width * 3 / 4);
    EXPECT_LT(box.x1, view.width);
    EXPECT_EQ(box.y1 - box.y0 + 1, static_cast<int>(std::lround(0.45 * view.height)));
    EXPECT_NEAR((box.y0 + box.y1) / 2.0, view.height / 2.0, 0.05 * view.height);
    const ColorMap viridis = *ColorMap::named("viridis");
    const int cx = (box.x0 + box.x1) / 2, h = box.y1 - box.y0;
    for (int y = box.y0; y <= box.y1; y += 7)
        expectPixel(image, cx, y, viridis.srgb8(static_cast<double>(box.y1 - y) / h), 0);
    expectPixel(image, cx, box.y1, viridis.srgb8(0), 0);
    expectPixel(image, cx, box.y0, viridis.srgb8(1), 0);
    // Labels to the right of the strip and the caption above it: dark text pixels.
    int labels = 0, caption = 0;
    for (int y = 0; y < view.height; ++y)
        for (int x = box.x1 + 2; x < view.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            if (p[0] < 100 && p[1] < 100 && p[2] < 100)
                ++(y < box.y0 - 2 ? caption : labels);
        }
    EXPECT_GT(labels, 50);
    EXPECT_GT(caption, 10);
    // Deterministic: another renderer, the same bytes.
    Renderer other;
    EXPECT_EQ(encodePng(other.render(scene, view)), encodePng(image));
}

TEST(ColorMap, PerTetrahedronFieldIsAveragedToTheCornersByVolume) {
    // A cube in SOFA's 6 tetrahedra (equal volumes): a corner shows the mean of its tetrahedra's values.
    auto sim = test::makeSimulation(R"(<Node name="root">
  <RegularGridTopology name="grid" n="2 2 2" min="0 0 0" max="1 1 1"/>
  <TetrahedronSetTopologyContainer name="tets"/>
  <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
  <MechanicalObject name="dofs" position="@grid.position"/>
  <OglModel name="surface" topology="@tets" colorField="0 1 2 3 4 5" colorRange="0 5"/>
</Node>)");
    const Topology& tets = test::componentAt<Topology>(*sim, "/root/tets");
    const RenderScene scene = gather(*sim);
    const SurfaceMesh& m = scene.meshes.at(0);
    const ColorMap viridis = *ColorMap::named("viridis");
    for (Index v = 0; v < 8; ++v) {
        double sum = 0;
        int count = 0;
        for (std::size_t e = 0; e < tets.tetrahedra().size(); ++e)
            for (Index i : tets.tetrahedra()[e])
                if (i == v) {
                    sum += static_cast<double>(e);
                    ++count;
                }
        ASSERT_GT(count, 0);
        const RenderColor expected = viridis.at(sum / count / 5);
        EXPECT_NEAR(m.colors[v].r, expected.r, 1e-6);
        EXPECT_NEAR(m.colors[v].g, expected.g, 1e-6);
        EXPECT_NEAR(m.colors[v].b, expected.b, 1e-6);
    }
}

TEST(ColorMap, BeamTubeAveragesAPerEdgeFieldByLength) {
    // Edges of length 1 and 3 with values 0 and 1: the middle frame shows 3/4.
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject name="frames" template="Rigid3d" position="0 0 0 0 0 0 1  1 0 0 0 0 0 1  4 0 0 0 0 0 1"/>
  <MeshTopology name="line" lines="0 1  1 2"/>
  <BeamTubeModel name="tube" radius="0.05" segments="8" stripe="false" colorField="0 1" colorMap="gray"/>
</Node>)");
    const RenderScene scene = gather(*sim);
    const SurfaceMesh& m = scene.meshes.at(0);
    const ColorMap gray = *ColorMap::named("gray");
    for (int node = 0; node < 3; ++node) {
        const double t = node == 0 ? 0.0 : node == 1 ? 0.75 : 1.0;
        for (int k = 0; k < 8; ++k)
            EXPECT_NEAR(m.colors[8 * node + k].r, gray.at(t).r, 1e-6) << "node " << node;
    }
}

TEST(ColorMap, ConstantFieldWithAutomaticRangeDrawsTheLowEnd) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0"/>
  <MeshTopology name="mesh" triangles="0 1 2"/>
  <OglModel name="surface" colorField="7 7 7" showColorBar="true"/>
</Node>)");
    const RenderScene scene = gather(*sim);
    ASSERT_EQ(scene.colorBars.size(), 1u);
    EXPECT_EQ(scene.colorBars[0].min, 7);
    EXPECT_EQ(scene.colorBars[0].max, 14);
    EXPECT_NEAR(scene.meshes[0].colors[0].g, ColorMap::named("viridis")->at(0).g, 1e-7);
}

TEST(ColorMap, RenderFromASummaryColoursTheStatesItSets) {
    // The pulled FEM ring coloured by elementEnergyDensity: `render --state` refreshes the force field's
    // outputs for the states it sets (Simulation::refreshOutputs), so its frame is the run's, byte for byte.
    const std::string dir = test::temporaryFolder("colour-state");
    const std::string scene = "'" + std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/paper/oring_fem_pull.xml'";
    const test::CommandResult run = test::runFlexgraph("run " + scene + " --steps 1 --output '" + dir +
                                                       "/out' --snapshots '" + dir + "/snap' --every 1 --quiet");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const test::CommandResult render = test::runFlexgraph("render " + scene + " --state '" + dir +
                                                          "/out/summary.json' --output '" + dir + "/render' --quiet");
    ASSERT_EQ(render.exitCode, 0) << render.output;
    EXPECT_EQ(test::readFile(dir + "/render/frame_000001.png"), test::readFile(dir + "/snap/frame_000001.png"));
    EXPECT_NE(test::readFile(dir + "/snap/frame_000000.png"), test::readFile(dir + "/snap/frame_000001.png"));
}

} // namespace
} // namespace flexgraph
