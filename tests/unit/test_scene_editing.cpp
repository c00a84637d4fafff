// Editing a graph from code (framework/io/SceneLoader.h: the Python module's
// path): nodes, components and fields get a scene file's rules and messages,
// located at the caller's line, and a failed edit leaves the graph as it was.

#include <gtest/gtest.h>

#include "framework/io/SceneLoader.h"
#include "framework/simulation/Simulation.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

const SourceLocation caller{"script.py", 12};

std::string errorOf(const std::function<void()>& edit) {
    try {
        edit();
    } catch (const SceneError& e) {
        return e.what();
    }
    return "no error";
}

TEST(SceneEditing, AComponentIsBuiltWithTheLoadersRules) {
    Node root("root");
    Diagnostics notices;
    Node& body = addNodeFromAttributes(root, {{"name", "body"}, {"gravity", "0 0 -1"}}, caller, notices);
    EXPECT_EQ(body.path(), "/root/body");
    EXPECT_EQ(body.gravity(), Vec3(0, 0, -1));
    Component* dofs = addComponentFromAttributes(body, "MechanicalObject",
                                                 {{"name", "dofs"}, {"position", "0 0 0 1 0 0"}}, caller, notices);
    ASSERT_NE(dofs, nullptr);
    EXPECT_EQ(dofs->tag(), "MechanicalObject");
    EXPECT_EQ(dofs->templateName(), "Vec3d");
    EXPECT_EQ(dofs->location().line, 12);
    EXPECT_EQ(dofs->findField("position")->text(), "0 0 0 1 0 0");
}

TEST(SceneEditing, AFailedEditAddsNothingAndSaysWhereAndWhat) {
    Node root("root");
    Diagnostics notices;
    Node& body = addNodeFromAttributes(root, {{"name", "body"}}, caller, notices);
    EXPECT_EQ(errorOf([&] { addComponentFromAttributes(body, "UniformMas", {}, caller, notices); }),
              "script.py:12: error: /root/body/UniformMas: unknown component <UniformMas>; did you mean "
              "'UniformMass'?");
    EXPECT_NE(errorOf([&] {
                  addComponentFromAttributes(body, "UniformMass", {{"name", "m"}, {"vertexMas", "1"}}, caller, notices);
              }).find("script.py:12: error: /root/body/m: unknown attribute 'vertexMas' of <UniformMass>"),
              std::string::npos);
    EXPECT_NE(errorOf([&] {
                  addComponentFromAttributes(body, "UniformMass", {{"vertexMass", "heavy"}}, caller, notices);
              }).find("bad value for 'vertexMass'"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { addComponentFromAttributes(body, "Node", {}, caller, notices); }).find("not a component"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { addNodeFromAttributes(root, {{"name", "body"}}, caller, notices); }), "no error");
    EXPECT_TRUE(body.components().empty());
    EXPECT_EQ(root.children().size(), 1u);
    EXPECT_EQ(body.component("m"), nullptr);
}

TEST(SceneEditing, AFieldTakesAValueAsAnAttributeWouldOrStaysAsItWas) {
    Node root("root");
    Diagnostics notices;
    Component* mass = addComponentFromAttributes(root, "UniformMass", {{"vertexMass", "2"}}, caller, notices);
    setFieldFromText(*mass, "vertexMass", "3.5", caller, notices);
    EXPECT_EQ(mass->findField("vertexMass")->text(), "3.5");
    EXPECT_NE(errorOf([&] { setFieldFromText(*mass, "vertexMass", "heavy", caller, notices); }).find("bad value"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { setFieldFromText(*mass, "vertexmass", "1", caller, notices); }).find("'vertexMass'"),
              std::string::npos);
    EXPECT_EQ(mass->findField("vertexMass")->text(), "3.5");
    setFieldFromText(root, "dt", "0.002", caller, notices);
    EXPECT_EQ(root.dt(), 0.002);
}

TEST(SceneEditing, RemovedPartsLeaveTheNodeAndItsNames) {
    Node root("root");
    Diagnostics notices;
    Node& child = addNodeFromAttributes(root, {{"name", "a"}}, caller, notices);
    Component* c =
        addComponentFromAttributes(root, "UniformMass", {{"name", "m"}, {"vertexMass", "1"}}, caller, notices);
    const std::unique_ptr<Component> taken = root.removeComponent(*c);
    ASSERT_EQ(taken.get(), c);
    EXPECT_EQ(taken->node(), nullptr);
    EXPECT_EQ(root.component("m"), nullptr);
    EXPECT_EQ(root.removeComponent(*c), nullptr);
    const std::unique_ptr<Node> gone = root.removeChild(child);
    EXPECT_EQ(gone->parent(), nullptr);
    EXPECT_EQ(root.child("a"), nullptr);
    addNodeFromAttributes(root, {{"name", "a"}}, caller, notices); // the name is free again
}

TEST(SceneEditing, DuringARunOnlyTheFieldsAComponentReReadsChange) {
    auto sim = test::makeSimulation(R"(<Node name="root" dt="0.01" gravity="0 0 0"><Node name="b">
      <EulerImplicitSolver/><SparseLDLSolver/><MechanicalObject name="dofs" position="0 0 0"/>
      <UniformMass name="mass" vertexMass="1"/><ConstantForceField name="push" force="0 0 0"/></Node></Node>)");
    Node& b = *sim->root().child("b");
    Diagnostics notices;
    Component& push = *b.component("push");
    setFieldFromText(push, "force", "2 0 0", caller, notices);
    EXPECT_TRUE(push.applyFieldChange(*push.findField("force")));
    sim->step();
    std::vector<double> v(3);
    dynamic_cast<MechanicalState&>(*b.component("dofs")).writeVelocities(v.data());
    EXPECT_DOUBLE_EQ(v[0], 0.01 * 2.0); // v = h F / m
    Component& mass = *b.component("mass");
    EXPECT_FALSE(mass.applyFieldChange(*mass.findField("vertexMass")));
    Component& dofs = *b.component("dofs");
    setFieldFromText(dofs, "velocity", "0 0 0 1 1 1", caller, notices);
    EXPECT_THROW(dofs.applyFieldChange(*dofs.findField("velocity")), ComponentError);
}

} // namespace
} // namespace flexgraph
