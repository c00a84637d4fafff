// OglModel as SOFA's visual model: its own vertices from a loader (quads
// drawn as two triangles), SOFA's colour names, hexadecimal colours and
// material strings, the legacy transforms and their old spellings checked
// numerically against an independent composition, the MappingOutput
// interface a mapping uses, normals recomputed from the vertices a mapping
// gives, and a textured surface whose frame shows the texture's bytes where
// its texture coordinates put them (without texture coordinates: drawn in
// its colour, with a notice).

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "framework/mechanics/MappingOutput.h"
#include "framework/render/Renderer.h"
#include "framework/render/SnapshotRecorder.h"
#include "framework/render/VisualModel.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

RenderScene gather(Simulation& sim) {
    return SnapshotRecorder(sim, test::temporaryFolder("oglmodel"), {}).gatherScene();
}

MappingOutput& outputAt(Simulation& sim, const std::string& path) {
    auto* out = dynamic_cast<MappingOutput*>(test::findByPath(sim.root(), path));
    if (out == nullptr)
        throw std::runtime_error(path + " is not a MappingOutput");
    return *out;
}

std::vector<Vec3> restOf(Simulation& sim, const std::string& path) {
    MappingOutput& out = outputAt(sim, path);
    std::vector<double> q(3 * static_cast<std::size_t>(out.mappedSize()));
    out.writeMappedRest(q.data());
    std::vector<Vec3> points;
    for (std::size_t i = 0; i < q.size(); i += 3)
        points.emplace_back(q[i], q[i + 1], q[i + 2]);
    return points;
}

void expectColor(const RenderColor& c, float r, float g, float b) {
    EXPECT_NEAR(c.r, r, 1e-6);
    EXPECT_NEAR(c.g, g, 1e-6);
    EXPECT_NEAR(c.b, b, 1e-6);
}

/// A Gmsh 2.2 file with one unit quad in z = 0 and, apart, two triangles above it (z = 1).
std::string writeQuadAndTriangles(const std::string& dir) {
    const std::string file = dir + "/surface.msh";
    test::writeFile(file, R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
8
1 0 0 0
2 1 0 0
3 1 1 0
4 0 1 0
5 0 0 1
6 1 0 1
7 0 1 1
8 1 1 1
$EndNodes
$Elements
3
1 3 2 0 1 1 2 3 4
2 2 2 0 1 5 6 7
3 2 2 0 1 6 8 7
$EndElements
)");
    return file;
}

TEST(OglModelSofa, TakesALoadersPointsTrianglesAndQuadsThroughSrc) {
    const std::string dir = test::temporaryFolder("oglmodel-loader");
    writeQuadAndTriangles(dir);
    const std::string scene = dir + "/scene.xml";
    test::writeFile(scene, R"(<Node name="root">
  <MeshGmshLoader name="loader" filename="surface.msh" translation="0 0 5"/>
  <OglModel name="visual" src="@loader" color="lightgray"/>
</Node>)");
    auto sim = test::makeSimulation(test::readFile(scene), scene);
    sim->init();
    const RenderScene frame = gather(*sim);
    ASSERT_EQ(frame.meshes.size(), 1u);
    const SurfaceMesh& m = frame.meshes[0];
    ASSERT_EQ(m.positions.size(), 8u);
    // Two triangles plus the quad split 0 1 2, 0 2 3.
    ASSERT_EQ(m.triangleCount(), 4u);
    EXPECT_EQ(std::vector<std::uint32_t>(m.indices.begin() + 6, m.indices.end()),
              (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    // The loader's translation is applied once, by the loader: src does not make the model apply it again.
    EXPECT_NEAR(m.positions[2].z(), 5.0, 1e-12);
    EXPECT_NEAR(m.positions[4].z(), 6.0, 1e-12);
    EXPECT_EQ(restOf(*sim, "/root/visual")[2], Vec3(1, 1, 5));
    // The quad's normals: +z (counter-clockwise seen from above), area-weighted and unit.
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(m.normals[i].z(), 1.0, 1e-6);
    expectColor(m.colors[0], 211.0f / 255, 211.0f / 255, 211.0f / 255);
    EXPECT_FALSE(m.material.has_value());
    std::filesystem::remove_all(dir);
}

std::string triangleScene(const std::string& attributes) {
    return R"(<Node name="root">
  <OglModel name="visual" position="1 0 0  0 1 0  0 0 1" triangles="0 1 2" )" +
           attributes + "/>\n</Node>";
}

RenderColor colorOfTriangle(const std::string& attributes) {
    auto sim = test::makeSimulation(triangleScene(attributes));
    sim->init();
    return gather(*sim).meshes.at(0).colors.at(0);
}

TEST(OglModelSofa, ColoursAreSofasNamesNumbersAndHexadecimal) {
    expectColor(colorOfTriangle(R"(color="red")"), 1, 0, 0); // SOFA's RGBAColor values
    expectColor(colorOfTriangle(R"(color="yellow")"), 1, 1, 0);
    expectColor(colorOfTriangle(R"(color="gray")"), 0.5f, 0.5f, 0.5f);
    expectColor(colorOfTriangle(R"(color="darkgray")"), 169.0f / 255, 169.0f / 255, 169.0f / 255);
    expectColor(colorOfTriangle(R"(color="0 0 .6 1")"), 0, 0, 0.6f);
    expectColor(colorOfTriangle(R"(color="5E-1 5E-1 5E-1 5E-1")"), 0.5f, 0.5f, 0.5f);
    expectColor(colorOfTriangle(R"(color="#ff8000")"), 1, 128.0f / 255, 0);
    expectColor(colorOfTriangle(R"(color="#0f08")"), 0, 1, 0);
}

TEST(OglModelSofa, MaterialGivesTheShadingAndColourOverridesItsColours) {
    auto sim = test::makeSimulation(triangleScene(
        R"(material="Default Diffuse 1 0 1 0 1 Ambient 1 0 0.2 0 1 Specular 1 0.5 0.5 0.5 1 Emissive 0 0 0 1 1 Shininess 1 20")"));
    sim->init();
    const SurfaceMesh m = gather(*sim).meshes.at(0);
    expectColor(m.colors[0], 0, 1, 0);
    ASSERT_TRUE(m.material.has_value());
    expectColor(m.material->ambient, 0, 0.2f, 0);
    expectColor(m.material->specular, 0.5f, 0.5f, 0.5f);
    expectColor(m.material->emissive, 0, 0, 0); // written, but its flag is 0
    EXPECT_EQ(m.material->shininess, 20);
    // SOFA's setColor: color replaces the four colours (ambient 0.2 c), the flags stay.
    auto both = test::makeSimulation(triangleScene(
        R"(color="blue" material="Default Diffuse 1 0 1 0 1 Ambient 1 0 0.2 0 1 Specular 0 1 0 0 1 Emissive 1 0 0 0 1 Shininess 0 45 No texture linked to the material No bump texture linked to the material ")"));
    both->init();
    const SurfaceMesh b = gather(*both).meshes.at(0);
    expectColor(b.colors[0], 0, 0, 1);
    expectColor(b.material->ambient, 0, 0, 0.2f);
    expectColor(b.material->specular, 0, 0, 0); // its flag is 0
    expectColor(b.material->emissive, 0, 0, 1);
    EXPECT_EQ(b.material->shininess, 45);
    // A shininess of 0 (used) turns the highlight off, as SOFA's OglModel does.
    auto dull = test::makeSimulation(triangleScene(R"(material="m Specular 1 1 1 1 1 Shininess 1 0")"));
    dull->init();
    const SurfaceMesh d = gather(*dull).meshes.at(0);
    expectColor(d.material->specular, 0, 0, 0);
    expectColor(d.colors[0], 0.75f, 0.75f, 0.75f); // SOFA's default diffuse
}

/// R = Rz Ry Rx (degrees), composed independently of the component.
Vec3 placed(const Vec3& p, const Vec3& scale, const Vec3& degrees, const Vec3& shift) {
    const double k = std::numbers::pi / 180;
    const Mat3 rx = Eigen::AngleAxisd(k * degrees.x(), Vec3::UnitX()).toRotationMatrix();
    const Mat3 ry = Eigen::AngleAxisd(k * degrees.y(), Vec3::UnitY()).toRotationMatrix();
    const Mat3 rz = Eigen::AngleAxisd(k * degrees.z(), Vec3::UnitZ()).toRotationMatrix();
    return rz * (ry * (rx * p.cwiseProduct(scale))) + shift;
}

void expectPoints(const std::vector<Vec3>& got, const std::vector<Vec3>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i)
        EXPECT_LT((got[i] - want[i]).norm(), 1e-12)
            << "vertex " << i << ": " << got[i].transpose() << " vs " << want[i].transpose();
}

TEST(OglModelSofa, LegacyTransformsScaleThenRotateThenTranslate) {
    const std::vector<Vec3> points = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    auto sim = test::makeSimulation(triangleScene(R"(scale3d="2 3 4" rotation="90 0 0" translation="1 2 3")"));
    sim->init();
    // By hand: Rx(90) takes y to z and z to -y.
    expectPoints(restOf(*sim, "/root/visual"), {{3, 2, 3}, {1, 2, 6}, {1, -2, 3}});
    // Two angles tell the order apart: about x first, then y (fixed axes), so (0 1 0) goes to (1 0 0).
    auto order = test::makeSimulation(triangleScene(R"(rotation="90 90 0")"));
    order->init();
    expectPoints(restOf(*order, "/root/visual"), {placed(points[0], Vec3::Ones(), {90, 90, 0}, Vec3::Zero()),
                                                  {1, 0, 0},
                                                  placed(points[2], Vec3::Ones(), {90, 90, 0}, Vec3::Zero())});
    auto general =
        test::makeSimulation(triangleScene(R"(scale3d="0.5 2 -1" rotation="10 -35 120" translation="0.1 0 -2")"));
    general->init();
    std::vector<Vec3> want;
    for (const Vec3& p : points)
        want.push_back(placed(p, {0.5, 2, -1}, {10, -35, 120}, {0.1, 0, -2}));
    expectPoints(restOf(*general, "/root/visual"), want);
    // What is drawn is the placed vertices.
    const SurfaceMesh m = gather(*general).meshes.at(0);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_LT((m.positions[i].cast<double>() - want[i]).norm(), 1e-6);
}

TEST(OglModelSofa, OldSpellingsOfTheTransformsMeanTheSame) {
    auto modern = test::makeSimulation(triangleScene(R"(scale3d="2 2 2" rotation="30 0 45" translation="1 2 3")"));
    auto old = test::makeSimulation(triangleScene(R"(scale="2" rx="30" rz="45" dx="1" dy="2" dz="3")"));
    auto perAxis =
        test::makeSimulation(triangleScene(R"(sx="2" sy="2" sz="2" rx="30" ry="0" rz="45" dx="1" dy="2" dz="3")"));
    modern->init();
    old->init();
    perAxis->init();
    const std::vector<Vec3> want = restOf(*modern, "/root/visual");
    expectPoints(restOf(*old, "/root/visual"), want);
    expectPoints(restOf(*perAxis, "/root/visual"), want);
    // A component not written is the neutral value: dx alone moves along x only.
    auto dx = test::makeSimulation(triangleScene(R"(dx="0.25")"));
    dx->init();
    expectPoints(restOf(*dx, "/root/visual"), {{1.25, 0, 0}, {0.25, 1, 0}, {0.25, 0, 1}});
}

TEST(OglModelSofa, AMappingsVerticesAreDrawnWithNormalsRecomputedFromThem) {
    auto sim = test::makeSimulation(triangleScene(R"(translation="0 0 1")"));
    sim->init();
    MappingOutput& out = outputAt(*sim, "/root/visual");
    EXPECT_EQ(out.mappedKind(), StateKind::Vec3);
    EXPECT_EQ(out.mappedSize(), 3);
    EXPECT_EQ(&out.mappedComponent(), test::findByPath(sim->root(), "/root/visual"));
    // A mapping gives the current vertices: the triangle turned over, in the plane z = 0.
    const double current[] = {0, 0, 0, 0, 1, 0, 1, 0, 0};
    out.readMapped(current);
    const SurfaceMesh m = gather(*sim).meshes.at(0);
    EXPECT_EQ(m.positions[1], Eigen::Vector3f(0, 1, 0));
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(m.normals[i].z(), -1.0, 1e-6); // (0 1 0) x (1 0 0) = -z: recomputed, not the rest normal
    // The rest vertices stay the placed ones.
    expectPoints(restOf(*sim, "/root/visual"), {{1, 0, 1}, {0, 1, 1}, {0, 0, 2}});
}

TEST(OglModelSofa, WithoutVerticesOfItsOwnItCannotBeAMappingsOutput) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0"/>
  <MeshTopology name="mesh" triangles="0 1 2"/>
  <OglModel name="visual"/>
</Node>)");
    sim->init();
    try {
        (void)outputAt(*sim, "/root/visual").mappedSize();
        FAIL() << "expected an error";
    } catch (const ComponentError& e) {
        EXPECT_NE(std::string(e.what()).find("has no vertices of its own"), std::string::npos) << e.what();
    }
}

// A loader with handleSeams splits each position into one vertex per
// (position, normal) its faces use; SOFA's vertPosIdx says which position each
// shows, so that an IdentityMapping from the unsplit points drives them all.
TEST(OglModelSofa, SplitVerticesFollowTheirPositionThroughVertPosIdx) {
    const std::string dir = test::temporaryFolder("oglmodel-seams");
    test::writeFile(dir + "/cube.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                       "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0\n"
                                       "f 1//1 4//1 3//1 2//1\nf 5//2 6//2 7//2 8//2\nf 1//3 2//3 6//3 5//3\n"
                                       "f 4//4 8//4 7//4 3//4\nf 1//5 5//5 8//5 4//5\nf 2//6 3//6 7//6 6//6\n");
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MeshOBJLoader name="points" filename=")" +
                                    dir + R"(/cube.obj"/>
  <MechanicalObject name="dofs" src="@points"/>
  <Node name="visual">
    <MeshOBJLoader name="split" filename=")" +
                                    dir + R"(/cube.obj" handleSeams="1"/>
    <OglModel name="model" src="@split"/>
    <IdentityMapping input="@../dofs" output="@model"/>
  </Node>
</Node>)");
    sim->init();
    MappingOutput& out = outputAt(*sim, "/root/visual/model");
    EXPECT_EQ(out.mappedSize(), 8); // the positions, not the 24 split vertices
    const std::vector<Vec3> rest = restOf(*sim, "/root/visual/model");
    for (int p = 0; p < 8; ++p) // the mapped rest positions are the file's
        EXPECT_EQ(rest[std::size_t(p)],
                  Vec3(p == 1 || p == 2 || p == 5 || p == 6, p == 2 || p == 3 || p == 6 || p == 7, p >= 4));
    std::vector<double> moved(24);
    for (int i = 0; i < 24; ++i)
        moved[std::size_t(i)] = 10 * i;
    out.readMapped(moved.data());
    const SurfaceMesh m = gather(*sim).meshes.at(0);
    ASSERT_EQ(m.positions.size(), 24u);
    const auto* split = test::componentAt<Component>(*sim, "/root/visual/split").findField("vertPosIdx");
    ASSERT_NE(split, nullptr);
    std::istringstream indices(split->text());
    for (std::size_t v = 0; v < 24; ++v) {
        int p = -1;
        indices >> p;
        EXPECT_EQ(m.positions[v], Eigen::Vector3f(30 * p, 30 * p + 10, 30 * p + 20)) << "vertex " << v;
    }
}

TEST(OglModelSofa, SofasOtherSpellingsAreRead) {
    // template="Vec3", vertices alone, normals="0" (SOFA's useNormals flag), scale written three times.
    auto sim = test::makeSimulation(R"(<Node name="root">
  <OglModel name="visual" template="Vec3" vertices="0 0 0  1 0 0  0 1 0" triangles="0 1 2" normals="0"
            scale="2 2 2" alphaBlend="false" sfactor="GL_SRC_ALPHA"/>
</Node>)");
    sim->init();
    expectPoints(restOf(*sim, "/root/visual"), {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}});
    // normals="LIST" (as a SOFA scene writes it) are the normals, drawn as given with updateNormals="false".
    auto given = test::makeSimulation(R"(<Node name="root">
  <OglModel name="visual" position="0 0 0  1 0 0  0 1 0" triangles="0 1 2" normals="0 0 1  0 0.6 0.8  1 0 0"
            updateNormals="false" rotation="0 0 90"/>
</Node>)");
    given->init();
    const SurfaceMesh m = gather(*given).meshes.at(0);
    // Carried by the rotation about z: (0 0.6 0.8) turns to (-0.6 0 0.8), (1 0 0) to (0 1 0).
    EXPECT_LT((m.normals[1] - Eigen::Vector3f(-0.6f, 0, 0.8f)).norm(), 1e-6);
    EXPECT_LT((m.normals[2] - Eigen::Vector3f(0, 1, 0)).norm(), 1e-6);
}

TEST(OglModelSofa, EdgesWrittenAreDrawnAsThinTubes) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  2 0 0"/>
  <OglModel name="visual" edges="0 1  1 2" color="white"/>
</Node>)");
    sim->init();
    const RenderScene frame = gather(*sim);
    ASSERT_EQ(frame.meshes.size(), 2u); // one tube per edge, no surface
    for (const SurfaceMesh& tube : frame.meshes) {
        Eigen::AlignedBox3d box;
        for (const Eigen::Vector3f& p : tube.positions)
            box.extend(p.cast<double>());
        EXPECT_NEAR(box.sizes().x(), 1.0, 1e-6);
        EXPECT_NEAR(box.sizes().y(), 2 * 0.002 * 2.0, 1e-6); // radius 0.2 % of the 2 m diagonal
        expectColor(tube.colors[0], 1, 1, 1);
    }
}

/// A 64 x 64 texture in four 32 x 32 quadrants: red at the top left, green at the top right,
/// blue at the bottom left, white-ish at the bottom right (rows from the top).
Image quadrantTexture() {
    Image image{64, 64, std::vector<std::uint8_t>(64 * 64 * 3)};
    const std::array<std::array<std::uint8_t, 3>, 4> colors = {
        {{220, 30, 20}, {40, 200, 60}, {30, 50, 210}, {240, 230, 120}}};
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const auto& c = colors[(y < 32 ? 0 : 2) + (x < 32 ? 0 : 1)];
            std::copy(c.begin(), c.end(), image.rgb.begin() + 3 * (64 * y + x));
        }
    return image;
}

std::string texturedSquare(const std::string& dir, const std::string& extra) {
    writePng(dir + "/quadrants.png", quadrantTexture());
    return R"(<Node name="root">
  <OffscreenCamera name="camera" position="0.5 0.5 2" lookAt="0.5 0.5 0" up="0 1 0" fieldOfView="40" width="200" height="200"/>
  <OglModel name="visual" position="0 0 0  1 0 0  1 1 0  0 1 0" quads="0 1 2 3" texcoords="0 0  1 0  1 1  0 1"
            texturename="quadrants.png" )" +
           extra + "/>\n</Node>";
}

/// The pixel (column, row from the top) where the camera sees world point p.
std::array<int, 2> project(const CameraView& view, const Vec3& p) {
    const Eigen::Vector4d clip = projectionMatrix(view, 0.1, 10) * viewMatrix(view) * p.homogeneous();
    const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
    return {static_cast<int>(std::floor((x + 1) / 2 * view.width)),
            static_cast<int>(std::floor((1 - y) / 2 * view.height))};
}

TEST(OglModelSofa, ATexturedSurfaceShowsTheImageWhereItsTexcoordsPutIt) {
    const std::string dir = test::temporaryFolder("oglmodel-texture");
    const std::string scene = dir + "/scene.xml";
    test::writeFile(scene, texturedSquare(dir, R"(lighting="false")"));
    auto sim = test::makeSimulation(test::readFile(scene), scene);
    sim->init();
    const CameraView view = test::componentAt<RenderCamera>(*sim, "/root/camera").view();
    Renderer renderer;
    const Image image = renderer.render(gather(*sim), view);
    // v = 0 is the image's bottom row: the square's top left (0, 1) shows the image's top left.
    const struct {
        Vec3 where;
        std::array<std::uint8_t, 3> texel;
    } quadrants[] = {{{0.25, 0.75, 0}, {220, 30, 20}},
                     {{0.75, 0.75, 0}, {40, 200, 60}},
                     {{0.25, 0.25, 0}, {30, 50, 210}},
                     {{0.75, 0.25, 0}, {240, 230, 120}}};
    for (const auto& q : quadrants) {
        const auto [x, y] = project(view, q.where);
        for (int k = 0; k < 3; ++k) // unshaded: the texel's bytes (linear light to the power 2.2 and back)
            EXPECT_NEAR(image.pixel(x, y)[k], q.texel[k], 1) << "at " << q.where.transpose() << " channel " << k;
    }
    // Lit, the same colours, shaded: each quadrant keeps its dominant channel.
    test::writeFile(scene, texturedSquare(dir, ""));
    auto lit = test::makeSimulation(test::readFile(scene), scene);
    lit->init();
    const Image shaded = renderer.render(gather(*lit), view);
    const auto [rx, ry] = project(view, {0.25, 0.75, 0});
    const auto [gx, gy] = project(view, {0.75, 0.75, 0});
    const auto [bx, by] = project(view, {0.25, 0.25, 0});
    EXPECT_GT(shaded.pixel(rx, ry)[0], shaded.pixel(rx, ry)[1] + 80);
    EXPECT_GT(shaded.pixel(gx, gy)[1], shaded.pixel(gx, gy)[0] + 80);
    EXPECT_GT(shaded.pixel(bx, by)[2], shaded.pixel(bx, by)[1] + 80);
    // Equal scenes, equal bytes.
    EXPECT_EQ(encodePng(renderer.render(gather(*lit), view)), encodePng(shaded));
    std::filesystem::remove_all(dir);
}

TEST(OglModelSofa, ATextureWithoutTexcoordsIsDrawnInItsColourWithANotice) {
    const std::string dir = test::temporaryFolder("oglmodel-texture-no-uv");
    const std::string scene = dir + "/scene.xml";
    std::string xml = texturedSquare(dir, R"(lighting="false" color="0.5 1 1")");
    xml.replace(xml.find(R"(texcoords="0 0  1 0  1 1  0 1")"), 30, "");
    test::writeFile(scene, xml);
    auto sim = test::makeSimulation(test::readFile(scene), scene);
    sim->init();
    bool noticed = false;
    for (const Diagnostic& d : sim->notices())
        noticed =
            noticed || (d.componentPath == "/root/visual" && d.message.find("drawn untextured") != std::string::npos);
    EXPECT_TRUE(noticed);
    const CameraView view = test::componentAt<RenderCamera>(*sim, "/root/camera").view();
    const Image image = Renderer().render(gather(*sim), view);
    // Every quadrant in the colour (0.5, 1, 1): 0.5 in linear light is byte 186 (sRGB-like power 2.2).
    for (const Vec3& where : {Vec3(0.25, 0.75, 0), Vec3(0.75, 0.75, 0), Vec3(0.25, 0.25, 0), Vec3(0.75, 0.25, 0)}) {
        const auto [x, y] = project(view, where);
        EXPECT_NEAR(image.pixel(x, y)[0], 186, 1) << where.transpose();
        EXPECT_EQ(image.pixel(x, y)[1], 255);
        EXPECT_EQ(image.pixel(x, y)[2], 255);
    }
    std::filesystem::remove_all(dir);
}

TEST(OglModelSofa, ColourAndMaterialMultiplyTheTexture) {
    const std::string dir = test::temporaryFolder("oglmodel-texture-colour");
    const std::string scene = dir + "/scene.xml";
    test::writeFile(scene, texturedSquare(dir, R"(lighting="false" color="0.5 1 1")"));
    auto sim = test::makeSimulation(test::readFile(scene), scene);
    sim->init();
    const CameraView view = test::componentAt<RenderCamera>(*sim, "/root/camera").view();
    Renderer renderer;
    const Image image = renderer.render(gather(*sim), view);
    const auto [x, y] = project(view, {0.75, 0.25, 0});
    // Red 240 in linear light times 0.5, back to sRGB; green and blue unchanged.
    const double red = 255 * std::pow(0.5 * std::pow(240 / 255.0, 2.2), 1 / 2.2);
    EXPECT_NEAR(image.pixel(x, y)[0], red, 1);
    EXPECT_NEAR(image.pixel(x, y)[1], 230, 1);
    EXPECT_NEAR(image.pixel(x, y)[2], 120, 1);
    std::filesystem::remove_all(dir);
}

// The example scene: the surface a BarycentricMapping moves with the block's tetrahedra.
TEST(OglModelSofa, TheExampleSurfaceFollowsTheBlockThroughItsMapping) {
    const std::string file = std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/examples/soft_block_visual.xml";
    auto sim = test::makeSimulation(test::readFile(file), file);
    sim->init();
    const std::vector<Vec3> rest = restOf(*sim, "/root/block/Visu/Visual");
    ASSERT_EQ(rest.size(), 1802u);
    const auto lowest = [](const SurfaceMesh& m) {
        float y = INFINITY;
        for (const Eigen::Vector3f& p : m.positions)
            y = std::min(y, p.y());
        return y;
    };
    const float before = lowest(gather(*sim).meshes.at(0));
    EXPECT_NEAR(before, 0.0015, 1e-5); // 3 % of the half height inside the block's bottom, y = 0
    for (int step = 0; step < 20; ++step)
        sim->step();
    const SurfaceMesh after = gather(*sim).meshes.at(0);
    EXPECT_LT(lowest(after), before - 0.05); // the free end has sagged by centimetres
    // The clamped end (x ~ 0) has not moved: its vertices sit where they were loaded.
    for (std::size_t i = 0; i < rest.size(); ++i) {
        if (rest[i].x() < 1e-3) {
            EXPECT_LT((after.positions[i].cast<double>() - rest[i]).norm(), 1e-4) << "vertex " << i;
        }
    }
}

} // namespace
} // namespace flexgraph
