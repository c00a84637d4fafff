// The XML loader and the graph: nodes, context inheritance, links in every
// form, includes, template deduction, and the errors users see.

#include <filesystem>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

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

TEST(SceneLoader, ContextIsInheritedDownTheTree) {
    auto sim = test::makeSimulation(R"(<Node name="root" dt="0.02" gravity="0 0 -1">
  <Node name="a"><Node name="b" gravity="1 0 0"><Node name="c"/></Node></Node>
</Node>)");
    const auto* c = dynamic_cast<Node*>(test::findByPath(sim->root(), "a/b/c"));
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->dt(), 0.02);
    EXPECT_EQ(c->gravity(), Vec3(1, 0, 0));
    EXPECT_EQ(c->parent()->parent()->gravity(), Vec3(0, 0, -1));
    EXPECT_EQ(c->path(), "/root/a/b/c");
}

TEST(SceneLoader, LinksInEveryForm) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <MechanicalObject name="shared" position="0 0 0  1 0 0  2 0 0"/>
  <Node name="a">
    <BoxROI name="box" box="0.5 -1 -1 3 1 1" position="@/shared.position"/>
    <Node name="b">
      <BoxROI name="absolute" box="0 0 0 1 1 1" position="@/root/shared.position"/>
      <BoxROI name="relative" box="0 0 0 1 1 1" position="@../../shared.position"/>
      <BoxROI name="upward" box="0 0 0 1 1 1" position="@shared.position"/>
      <MechanicalObject name="dofs" position="0 0 0  1 1 1  2 2 2"/>
      <FixedProjectiveConstraint name="fixed" indices="@../box.indices" mstate="@dofs"/>
    </Node>
  </Node>
</Node>)");
    auto& box = test::componentAt<Component>(*sim, "a/box");
    EXPECT_EQ(box.findField("indices")->text(), "1 2");
    for (const char* name : {"absolute", "relative", "upward"})
        EXPECT_EQ(test::componentAt<Component>(*sim, std::string("a/b/") + name).findField("indices")->text(), "0 1")
            << name;
    EXPECT_EQ(test::componentAt<Component>(*sim, "a/b/fixed").findField("indices")->text(), "1 2");
}

TEST(SceneLoader, ComponentsMayBeDeclaredBeforeWhatTheyNeed) {
    // The BoxROI reads its points from a state declared after it.
    auto sim = test::makeSimulation(R"(<Node name="root">
  <FixedProjectiveConstraint indices="@box.indices"/>
  <BoxROI name="box" box="-1 -1 -1 0.5 1 1"/>
  <MechanicalObject position="0 0 0  1 0 0"/>
</Node>)");
    EXPECT_EQ(test::componentAt<Component>(*sim, "box").findField("indices")->text(), "0");
}

TEST(SceneLoader, TemplateIsDeducedFromTheStateInContext) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3d" position="0 0 0 0 0 0 1"/>
  <UniformMass name="mass" totalMass="1"/>
</Node>)");
    EXPECT_EQ(test::componentAt<Component>(*sim, "mass").templateName(), "Rigid3d");
}

TEST(SceneLoader, IncludeOfAGroupInsertsItsChildren) {
    const std::string dir = test::temporaryFolder("include");
    test::writeFile(dir + "/part.xml", R"(<Node name="Group">
  <MechanicalObject name="dofs" position="1 2 3"/>
</Node>)");
    test::writeFile(dir + "/main.xml", R"(<Node name="root"><Node name="n"><include href="part.xml"/></Node></Node>)");
    Diagnostics notices;
    auto root = loadScene(dir + "/main.xml", notices);
    Simulation sim(std::move(root));
    sim.init();
    EXPECT_EQ(test::componentAt<MechanicalObject3>(sim, "n/dofs").d_position.value()[0], Vec3(1, 2, 3));
    EXPECT_EQ(test::componentAt<Component>(sim, "n/dofs").location().file, dir + "/part.xml");
    std::filesystem::remove_all(dir);
}

TEST(SceneLoader, ErrorsNameFileLineAndPathWithSuggestions) {
    EXPECT_NE(errorOf("<Node name=\"root\">\n  <MechanicalObjct/>\n</Node>")
                  .find("scene.xml:2: error: /root/MechanicalObjct: unknown component <MechanicalObjct>; did you mean "
                        "'MechanicalObject'?"),
              std::string::npos);
    const std::string e = errorOf("<Node name=\"root\">\n\n  <MechanicalObject name=\"m\" position=\"0 0 0\"/>\n"
                                  "  <UniformMass totalMas=\"1\"/>\n</Node>");
    EXPECT_NE(e.find("scene.xml:4: error: /root/UniformMass: unknown attribute 'totalMas' of <UniformMass>; did you "
                     "mean 'totalMass'?"),
              std::string::npos)
        << e;
    EXPECT_NE(errorOf("<Node name=\"root\">\n<MechanicalObject position=\"0 0 x\"/></Node>")
                  .find("scene.xml:2: error: /root/MechanicalObject: bad value for 'position'"),
              std::string::npos);
}

TEST(SceneLoader, EveryProblemIsReportedAtOnce) {
    try {
        test::makeSimulation("<Node name=\"root\">\n<Foo/>\n<Bar/>\n<MechanicalObject posiion=\"1\"/>\n</Node>");
        FAIL();
    } catch (const SceneError& e) {
        EXPECT_EQ(e.diagnostics().size(), 3u) << e.what();
    }
}

TEST(SceneLoader, DisplayOnlyAttributesAndTagsGiveNotices) {
    Diagnostics notices;
    auto root = loadSceneFromText(R"(<Node name="root">
  <VisualStyle displayFlags="showBehavior"/>
  <MechanicalObject position="0 0 0" showObject="1" showObjectScale="3"/>
</Node>)",
                                  "scene.xml", notices);
    ASSERT_EQ(notices.all().size(), 3u);
    EXPECT_NE(notices.all()[0].format().find("<VisualStyle> is display-only"), std::string::npos);
    EXPECT_NE(notices.all()[1].format().find("'showObject' is a display-only attribute"), std::string::npos);
}

} // namespace
} // namespace flexgraph
