// SOFA's scene syntax that flexgraph accepts: unnamed nodes, index paths and
// links to nodes, src="@" placeholders, template spellings, SOFA's node
// attributes, the vectors SOFA's exporter writes on a MechanicalObject,
// near-unit quaternions, renamed display-only tags, and the messages for
// what flexgraph does not provide.

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "components/topology/MeshTopology.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

std::string errorOf(const std::string& xml) {
    try {
        test::makeSimulation(xml, "scene.xml");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

/// The notices of loading `xml` (which must load), one a line.
std::string noticesOf(const std::string& xml) {
    Diagnostics notices;
    auto root = loadSceneFromText(xml, "scene.xml", notices);
    std::string out;
    for (const Diagnostic& d : notices.all())
        out += d.format() + "\n";
    return out;
}

TEST(SofaSyntax, UnnamedNodesGetSofasDefaultNameAndKeepTheirSubtree) {
    const std::string xml = R"(<Node name="root">
  <Node>
    <MechanicalObject name="dofs" position="1 2 3"/>
  </Node>
  <Node><Node name="inner"><MechanicalObject name="dofs" position="4 5 6"/></Node></Node>
</Node>)";
    auto sim = test::makeSimulation(xml);
    EXPECT_EQ(test::componentAt<MechanicalObject3>(*sim, "unnamed/dofs").d_position.value()[0], Vec3(1, 2, 3));
    EXPECT_EQ(test::componentAt<MechanicalObject3>(*sim, "unnamed2/inner/dofs").d_position.value()[0], Vec3(4, 5, 6));
    EXPECT_NE(noticesOf(xml).find("scene.xml:2: notice: /root/unnamed: a <Node> without a name is named 'unnamed', "
                                  "as SOFA names it"),
              std::string::npos);
    // What is inside an unnamed node is read, so its errors are reported.
    EXPECT_NE(errorOf("<Node name=\"root\">\n<Node>\n<MechanicalObjct/>\n</Node>\n</Node>")
                  .find("scene.xml:3: error: /root/unnamed/MechanicalObjct: unknown component"),
              std::string::npos);
}

TEST(SofaSyntax, NodeAttributeErrorsNameTheWholePath) {
    EXPECT_NE(errorOf("<Node name=\"root\">\n<Node name=\"Liver\">\n<Node name=\"Visu\" dt=\"x\"/>\n</Node>\n</Node>")
                  .find("scene.xml:3: error: /root/Liver/Visu: bad value for 'dt'"),
              std::string::npos);
}

TEST(SofaSyntax, SofasNodeAttributesAreAcceptedWithNotices) {
    const std::string xml = R"(<Node name="root" time="0" multiThreadSimulation="1">
  <Node name="Liver" depend="topo dofs" tags="Visual"/>
  <Node name="quiet" multiThreadSimulation="0" tags=" "/>
</Node>)";
    test::makeSimulation(xml);
    const std::string notices = noticesOf(xml);
    EXPECT_NE(notices.find("/root: 'multiThreadSimulation' (SOFA's threaded scheduler) is ignored"), std::string::npos)
        << notices;
    EXPECT_NE(notices.find("/root/Liver: 'depend' (SOFA's initialisation-order hint) is not needed"),
              std::string::npos);
    EXPECT_NE(notices.find("/root/Liver: 'tags' on a <Node>"), std::string::npos);
    EXPECT_EQ(notices.find("/root/quiet"), std::string::npos) << notices;
    EXPECT_NE(errorOf("<Node name=\"root\" time=\"1.5\"/>").find("must be 0: flexgraph runs start at t = 0"),
              std::string::npos);
}

TEST(SofaSyntax, IndexPathsNameThePreviousObjects) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject name="a" position="1 0 0  2 0 0"/>
  <MechanicalObject name="b" position="0 0 0"/>
  <MechanicalObject name="c" position="@[-2].position"/>
  <BoxROI name="box" box="1.5 -1 -1 3 1 1" position="@[-1].position"/>
</Node>)");
    EXPECT_EQ(test::componentAt<MechanicalObject3>(*sim, "c").d_position.value().size(), 2u);
    EXPECT_EQ(test::componentAt<Component>(*sim, "box").findField("indices")->text(), "1");
    EXPECT_NE(errorOf("<Node name=\"root\">\n<MechanicalObject name=\"a\" position=\"@[-1].position\"/>\n</Node>")
                  .find("'[-1]' goes before the first object of node /root (0 objects precede this one)"),
              std::string::npos);
    EXPECT_NE(errorOf("<Node name=\"root\">\n<MechanicalObject name=\"a\" position=\"0 0 0\"/>\n"
                      "<MechanicalObject name=\"b\" position=\"@[1].position\"/>\n</Node>")
                  .find("SOFA's index paths count back from the link's owner"),
              std::string::npos);
}

TEST(SofaSyntax, ALinkToANodeNamesItsState) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <Node name="FirstObject"><MechanicalObject name="dofs1" position="0 0 0"/></Node>
  <Node name="SecondObject"><MechanicalObject name="dofs2" position="1 0 0"/></Node>
  <StiffSpringForceField name="springs" object1="@FirstObject" object2="@SecondObject"
                         springsIndices1="0" springsIndices2="0"/>
</Node>)");
    auto& springs = test::componentAt<Component>(*sim, "springs");
    EXPECT_EQ(springs.findField("object1")->asLink()->boundObject(),
              &test::componentAt<Component>(*sim, "FirstObject/dofs1"));
    EXPECT_EQ(springs.findField("object2")->asLink()->boundObject(),
              &test::componentAt<Component>(*sim, "SecondObject/dofs2"));
    EXPECT_NE(errorOf(R"(<Node name="root">
  <Node name="empty"/>
  <MechanicalObject position="0 0 0"/>
  <StiffSpringForceField object1="@empty" springsIndices1="0" springsIndices2="0"/>
</Node>)")
                  .find("link object1=\"@empty\" names node /root/empty, which holds no MechanicalState"),
              std::string::npos);
    EXPECT_NE(errorOf(R"(<Node name="root">
  <Node name="two"><MechanicalObject name="a" position="0 0 0"/><MechanicalObject name="b" position="0 0 0"/></Node>
  <StiffSpringForceField object1="@two" springsIndices1="0" springsIndices2="0"/>
</Node>)")
                  .find("which holds several MechanicalState (a, b); name one"),
              std::string::npos);
}

TEST(SofaSyntax, SourcePlaceholderIsIgnoredWithANotice) {
    const std::string xml = R"(<Node name="root">
  <TetrahedronSetTopologyContainer name="Container" src="@" tetrahedra="0 1 2 3"
                                   position="0 0 0 1 0 0 0 1 0 0 0 1"/>
</Node>)";
    auto sim = test::makeSimulation(xml);
    EXPECT_EQ(test::componentAt<Component>(*sim, "Container").findField("tetrahedra")->text(), "0 1 2 3");
    EXPECT_NE(noticesOf(xml).find("/root/Container: 'src=\"@\"' names no object"), std::string::npos);
}

TEST(SofaSyntax, TemplateSpellings) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject name="a" template="Vec3" position="0 0 0"/>
  <Node name="r"><MechanicalObject name="frames" template="Rigid3" position="0 0 0 0 0 0 1"/></Node>
  <Node name="p"><MechanicalObject name="planar" template="Rigid2" position="0 0 0"/></Node>
  <TetrahedronSetTopologyContainer name="t" template="Vec3,Vec3"/>
</Node>)");
    EXPECT_EQ(test::componentAt<Component>(*sim, "a").templateName(), "Vec3d");
    EXPECT_EQ(test::componentAt<Component>(*sim, "r/frames").templateName(), "Rigid3d");
    EXPECT_EQ(test::componentAt<Component>(*sim, "p/planar").templateName(), "Rigid2d");
    EXPECT_NE(noticesOf("<Node name=\"root\"><TetrahedronSetTopologyContainer template=\"Vec3\"/></Node>")
                  .find("template 'Vec3' ignored: flexgraph's <TetrahedronSetTopologyContainer> is not templated"),
              std::string::npos);
    for (const char* t : {"Vec6d", "Vec1f", "Rigid2f", "Vec3,Vec6"}) {
        const std::string e = errorOf("<Node name=\"root\">\n<MechanicalObject template=\"" + std::string(t) +
                                      "\" position=\"0\"/>\n</Node>");
        EXPECT_NE(e.find("scene.xml:2: error: /root/MechanicalObject: template '" + std::string(t) + "' names SOFA's"),
                  std::string::npos)
            << e;
        EXPECT_NE(e.find("a state kind flexgraph does not have: flexgraph's states are Vec1d, Vec2d and Vec3d "
                         "(1-, 2- and 3-D points), Rigid2d and Rigid3d (2-D and 3-D rigid frames)"),
                  std::string::npos)
            << e;
    }
    EXPECT_NE(errorOf("<Node name=\"root\"><MechanicalObject template=\"Vec4d\"/></Node>")
                  .find("template 'Vec4d' is not available for <MechanicalObject>; available: Vec3d, Rigid3d, Vec1d, "
                        "Vec2d, Rigid2d"),
              std::string::npos);
}

TEST(SofaSyntax, ExporterVectorsOfAMechanicalObject) {
    const std::string xml = R"(<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0" force="0 0 0  5 0 0" derivX="0 0 0 0 0 0"
                    externalForce="0 0 0 0 0 0" free_position="0 0 0 1 0 0" free_velocity="0 0 0 0 0 0"
                    restScale="1"/>
</Node>)";
    Diagnostics notices;
    Simulation sim(loadSceneFromText(xml, "scene.xml", notices));
    sim.init();
    std::string all;
    for (const Diagnostic& d : sim.notices())
        all += d.format() + "\n";
    EXPECT_NE(all.find("/root/dofs: 'force', 'derivX', 'free_position', 'free_velocity', 'externalForce': SOFA's "
                       "per-step vectors (recomputed at every step); the values written are ignored"),
              std::string::npos)
        << all;
    // One value stands for every point (SOFA's scenes write force="0 0 0"); other counts are refused.
    EXPECT_EQ(errorOf("<Node name=\"root\"><MechanicalObject position=\"0 0 0  1 0 0\" force=\"0 0 0\"/></Node>"), "");
    EXPECT_NE(errorOf("<Node name=\"root\"><MechanicalObject position=\"0 0 0  1 0 0  2 0 0\" force=\"0 0 0  0 0 "
                      "0\"/></Node>")
                  .find("force has 2 values but position has 3 (give none, one for every point, or one per point)"),
              std::string::npos);
    EXPECT_NE(errorOf("<Node name=\"root\"><MechanicalObject position=\"0 0 0\" externalForce=\"0 1 0\"/></Node>")
                  .find("externalForce 0 is not zero: flexgraph's states take no external force"),
              std::string::npos);
    EXPECT_NE(errorOf("<Node name=\"root\"><MechanicalObject position=\"0 0 0\" restScale=\"0.97\"/></Node>")
                  .find("must be 1: flexgraph does not scale rest positions"),
              std::string::npos);
}

TEST(SofaSyntax, NearUnitQuaternionsAreNormalisedWithANotice) {
    const std::string xml = R"(<Node name="root">
  <MechanicalObject name="frames" template="Rigid3d" position="0 0 0 0 0 0 1.005  1 0 0 0.707914 0 0 0.707914"/>
</Node>)";
    auto sim = test::makeSimulation(xml);
    for (const Rigid3& r : test::componentAt<MechanicalObjectRigid3>(*sim, "frames").d_position.value())
        EXPECT_NEAR(r.orientation.norm(), 1.0, 1e-15);
    EXPECT_NE(noticesOf(xml).find("scene.xml:2: notice: /root/frames: 'position': 2 quaternions, norm up to 1.005, "
                                  "normalised to unit norm"),
              std::string::npos)
        << noticesOf(xml);
    EXPECT_EQ(noticesOf(R"(<Node name="root"><MechanicalObject template="Rigid3d" position="0 0 0 0 0 0 1"/></Node>)")
                  .find("quaternion"),
              std::string::npos);
    // Printed to 12 digits (off by ~1e-12, as the paper's trajectories are): normalised without a word.
    EXPECT_EQ(noticesOf(R"(<Node name="root"><MechanicalObject template="Rigid3d"
        position="0 0 0 0 0 0.707106781187 0.707106781187"/></Node>)")
                  .find("quaternion"),
              std::string::npos);
    EXPECT_NE(errorOf(R"(<Node name="root"><MechanicalObject template="Rigid3d" position="0 0 0 0 0 0 1.02"/></Node>)")
                  .find("quaternion (qx qy qz qw) has norm 1.02; a Rigid3 orientation must be a unit quaternion"),
              std::string::npos);
}

TEST(SofaSyntax, AttributeElementsAreSofasLongFormOfAttributes) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject>
    <Attribute type="name"><Data value="dofs"/></Attribute>
    <Attribute type="position">
      <Data value="1 2 3" />
    </Attribute>
  </MechanicalObject>
</Node>)");
    EXPECT_EQ(test::componentAt<MechanicalObject3>(*sim, "dofs").d_position.value()[0], Vec3(1, 2, 3));
    EXPECT_NE(errorOf("<Node name=\"root\">\n<MechanicalObject position=\"0 0 0\">\n<Attribute type=\"position\">"
                      "<Data value=\"1 1 1\"/></Attribute>\n</MechanicalObject>\n</Node>")
                  .find("scene.xml:3: error: attribute 'position' of <MechanicalObject> is written twice"),
              std::string::npos);
    EXPECT_NE(
        errorOf("<Node name=\"root\">\n<MechanicalObject>\n<Attribute type=\"position\"/>\n"
                "</MechanicalObject>\n</Node>")
            .find("scene.xml:3: error: SOFA's <Attribute type=\"NAME\"> holds exactly one <Data value=\"VALUE\"/>"),
        std::string::npos);
}

TEST(SofaSyntax, LineAxisIsDisplayOnly) {
    EXPECT_NE(noticesOf("<Node name=\"root\"><LineAxis size=\"10\"/></Node>")
                  .find("/root/LineAxis: <LineAxis> is display-only in SOFA; ignored"),
              std::string::npos);
}

TEST(SofaSyntax, UnknownSofaComponentsAndOldAttributeNames) {
    const std::string e = errorOf("<Node name=\"root\">\n<MultiStepAnimationLoop/>\n<CGImplicit/>\n</Node>");
    EXPECT_NE(e.find("scene.xml:2: error: /root/MultiStepAnimationLoop: unknown component "
                     "<MultiStepAnimationLoop>: a SOFA "
                     "component flexgraph does not provide"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("scene.xml:3: error: /root/CGImplicit: unknown component <CGImplicit>: one of SOFA's XML "
                     "macros (examples/Objects/CGImplicit.xml"),
              std::string::npos)
        << e;
    EXPECT_NE(errorOf("<Node name=\"root\"><MechanicalObjct/></Node>").find("did you mean 'MechanicalObject'?"),
              std::string::npos);
    // SOFA's old placement names point to the new ones where a component has them.
    EXPECT_NE(errorOf("<Node name=\"root\"><MeshGmshLoader filename=\"x.msh\" dy=\"1\"/></Node>")
                  .find("unknown attribute 'dy' of <MeshGmshLoader>; SOFA's old name for the translation's y part (m): "
                        "write 'translation'"),
              std::string::npos);
}

TEST(SofaSyntax, MechanicalObjectTakesSofasOldPlacementNames) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject name="old" position="1 0 0" scale="2" rz="90" dx="1"/>
  <MechanicalObject name="new" position="1 0 0" scale3d="2 2 2" rotation="0 0 90" translation="1 0 0"/>
</Node>)");
    const Vec3 old = test::componentAt<MechanicalObject3>(*sim, "old").d_position.value()[0];
    EXPECT_EQ(old, test::componentAt<MechanicalObject3>(*sim, "new").d_position.value()[0]);
    EXPECT_NEAR((old - Vec3(1, 2, 0)).norm(), 0, 1e-15);
    // translation2 and rotation2 move the positions after the rest positions are taken.
    auto moved = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject name="dofs" position="1 0 0" rotation2="0 0 90" translation2="0 0 5"/>
</Node>)");
    const auto& dofs = test::componentAt<MechanicalObject3>(*moved, "dofs");
    EXPECT_EQ(dofs.d_restPosition.value()[0], Vec3(1, 0, 0));
    EXPECT_NEAR((dofs.d_position.value()[0] - Vec3(0, 1, 5)).norm(), 0, 1e-15);
    EXPECT_NE(errorOf("<Node name=\"root\"><MechanicalObject position=\"0 0 0\" translation=\"1 0 0\" dz=\"1\"/>"
                      "</Node>")
                  .find("write either 'translation' or SOFA's old names of its parts (dx...), not both"),
              std::string::npos);
}

TEST(SofaSyntax, TopologicalMappingsWriteIntoAMeshTopology) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <RegularGridTopology name="grid" n="2 2 3" min="0 0 0" max="1 1 2"/>
  <Node name="tetra">
    <MeshTopology name="Container"/>
    <Hexa2TetraTopologicalMapping input="@../grid" output="@Container"/>
  </Node>
</Node>)");
    const auto& mesh = test::componentAt<MeshTopology>(*sim, "tetra/Container");
    EXPECT_EQ(mesh.tetrahedra().size(), 12u);
    EXPECT_EQ(mesh.points().size(), 12u);
    // The boundary of one tetrahedron into a MeshTopology; SOFA's noNewTriangles changes nothing here.
    auto surface = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <TetrahedronSetTopologyContainer name="tetras" tetrahedra="0 1 2 3"/>
  <Node name="surface">
    <MeshTopology name="mesh"/>
    <Tetra2TriangleTopologicalMapping input="@../tetras" output="@mesh" noNewTriangles="1"/>
  </Node>
</Node>)");
    EXPECT_EQ(test::componentAt<MeshTopology>(*surface, "surface/mesh").triangles().size(), 4u);
    std::string notices;
    for (const Diagnostic& d : surface->notices())
        notices += d.format() + "\n";
    EXPECT_NE(notices.find("noNewTriangles changes nothing"), std::string::npos) << notices;
    EXPECT_NE(errorOf(R"(<Node name="root">
  <RegularGridTopology name="grid" n="2 2 2"/>
  <Node name="tetra">
    <MeshTopology name="Container" tetrahedra="0 1 2 3"/>
    <Hexa2TetraTopologicalMapping input="@../grid" output="@Container"/>
  </Node>
</Node>)")
                  .find("/root/tetra/Container sets 'tetrahedra', but as the mapping's output its elements come from "
                        "the mapping"),
              std::string::npos);
    // SOFA's scenes link the output's points to the grid's: the same points are accepted, others are not.
    auto linked = test::makeSimulation(R"(<Node name="root">
  <RegularGridTopology name="grid" n="2 2 2" min="0 0 0" max="1 2 3"/>
  <MechanicalObject/>
  <TetrahedronSetTopologyContainer name="tetras" position="@grid.position"/>
  <Hexa2TetraTopologicalMapping input="@grid" output="@tetras"/>
</Node>)");
    EXPECT_EQ(test::componentAt<Topology>(*linked, "tetras").tetrahedra().size(), 6u);
    EXPECT_NE(errorOf(R"(<Node name="root">
  <RegularGridTopology name="grid" n="2 2 2"/>
  <MechanicalObject/>
  <TetrahedronSetTopologyContainer name="tetras" position="0 0 0  1 0 0  0 1 0  1 1 0  0 0 1  1 0 1  0 1 1  1 1 2"/>
  <Hexa2TetraTopologicalMapping input="@grid" output="@tetras"/>
</Node>)")
                  .find("/root/tetras sets 'position' to other points than the mapping's input, but as the mapping's "
                        "output its elements come from the mapping"),
              std::string::npos);
}

} // namespace
} // namespace flexgraph
