// Files a scene names, found along the data search path (beside the scene,
// FLEXGRAPH_DATA_PATH, share/ and examples/ of its folder and ancestors), and
// SOFA's includes: Group roots inserted, other roots as child nodes,
// attribute overrides (attr, Name__attr) and XML macros (examples/Objects/).

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/core/DataSearchPath.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

/// One tetrahedron shifted by `x` along x (so that files can be told apart).
std::string tetrahedronVtk(int x) {
    const std::string a = std::to_string(x), b = std::to_string(x + 1);
    return "# vtk DataFile Version 2.0\none tetrahedron\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n" + a +
           " 0 0  " + b + " 0 0  " + a + " 1 0  " + a + " 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n";
}

/// A folder laid out as SOFA's data folder: examples/Component/X/scene.xml and share/.
class DataFolder : public ::testing::Test {
protected:
    void SetUp() override {
        top_ = test::temporaryFolder("data-path");
        fs::create_directories(top_ + "/share/mesh");
        fs::create_directories(top_ + "/examples/Component/X");
        fs::create_directories(top_ + "/examples/Objects");
        scene_ = top_ + "/examples/Component/X/scene.xml";
        unsetenv(datapath::environmentVariable);
    }
    void TearDown() override {
        unsetenv(datapath::environmentVariable);
        fs::remove_all(top_);
    }

    /// The first point of the mesh a loader of `filename` reads, in a scene at scene_.
    double firstX(const std::string& filename) {
        test::writeFile(scene_,
                        "<Node name=\"root\"><MeshVTKLoader name=\"loader\" filename=\"" + filename + "\"/></Node>");
        Diagnostics notices;
        Simulation sim(loadScene(scene_, notices));
        sim.init();
        return std::stod(test::componentAt<Component>(sim, "loader").findField("position")->text());
    }

    std::string loadError(const std::string& xml) {
        test::writeFile(scene_, xml);
        try {
            Diagnostics notices;
            Simulation sim(loadScene(scene_, notices));
            sim.init();
        } catch (const SceneError& e) {
            return e.what();
        }
        return "";
    }

    std::string top_, scene_;
};

TEST_F(DataFolder, RelativeFilesAreFoundBesideTheSceneThenOnTheSearchPath) {
    test::writeFile(top_ + "/share/mesh/tet.vtk", tetrahedronVtk(3));
    EXPECT_EQ(firstX("mesh/tet.vtk"), 3); // share/ of an ancestor of the scene's folder
    fs::create_directories(top_ + "/env/mesh");
    test::writeFile(top_ + "/env/mesh/tet.vtk", tetrahedronVtk(2));
    setenv(datapath::environmentVariable, ("/nonexistent::" + top_ + "/env").c_str(), 1);
    EXPECT_EQ(firstX("mesh/tet.vtk"), 2); // the environment's folders come before share/
    fs::create_directories(top_ + "/examples/Component/X/mesh");
    test::writeFile(top_ + "/examples/Component/X/mesh/tet.vtk", tetrahedronVtk(1));
    EXPECT_EQ(firstX("mesh/tet.vtk"), 1); // beside the scene comes first
}

TEST_F(DataFolder, TheSearchPathIsListedInOrder) {
    setenv(datapath::environmentVariable, "/env/a:/env/b", 1);
    const auto folders = datapath::searchFolders(scene_);
    ASSERT_GE(folders.size(), 5u);
    EXPECT_EQ(folders[0], top_ + "/examples/Component/X");
    EXPECT_EQ(folders[1], "/env/a");
    EXPECT_EQ(folders[2], "/env/b");
    EXPECT_EQ(folders[3], fs::path(top_).lexically_normal().string() + "/share");
    EXPECT_EQ(folders[4], fs::path(top_).lexically_normal().string() + "/examples");
}

TEST_F(DataFolder, AMissingFileSaysWhereItWasLookedFor) {
    const std::string e = loadError("<Node name=\"root\">\n<MeshVTKLoader filename=\"mesh/none.vtk\"/>\n</Node>");
    EXPECT_NE(e.find("scene.xml:2: error: /root/MeshVTKLoader: MeshVTKLoader: cannot find 'mesh/none.vtk': no such "
                     "file in " +
                     top_ + "/examples/Component/X, " + top_ + "/share, " + top_ + "/examples"),
              std::string::npos)
        << e;
}

TEST_F(DataFolder, IncludesAreFoundOnTheSearchPathAndTheirOverridesApply) {
    test::writeFile(top_ + "/examples/Objects/Body.xml", R"(<Node name="Group">
  <MechanicalObject name="dofs" position="0 0 0" velocity="0 0 0"/>
  <UniformMass name="mass" totalMass="1"/>
  <Node name="sub"><UniformMass name="mass" totalMass="1"/></Node>
</Node>)");
    test::writeFile(scene_, R"(<Node name="root">
  <include href="Objects/Body.xml" totalMass="2" dofs__position="1 2 3" showObject="1"/>
</Node>)");
    Diagnostics notices;
    Simulation sim(loadScene(scene_, notices));
    sim.init();
    EXPECT_EQ(test::componentAt<MechanicalObject3>(sim, "dofs").d_position.value()[0], Vec3(1, 2, 3));
    EXPECT_EQ(test::componentAt<Component>(sim, "mass").findField("totalMass")->text(), "2");
    EXPECT_EQ(test::componentAt<Component>(sim, "sub/mass").findField("totalMass")->text(), "2");
    std::string all;
    for (const Diagnostic& d : notices.all())
        all += d.format() + "\n";
    EXPECT_NE(all.find("the override 'showObject' of <include href='Objects/Body.xml'> replaces nothing"),
              std::string::npos)
        << all;
}

TEST_F(DataFolder, AnOverrideThatReplacesNothingIsAnError) {
    test::writeFile(top_ + "/examples/Objects/Body.xml",
                    "<Node name=\"Group\"><MechanicalObject name=\"dofs\" position=\"0 0 0\"/></Node>");
    const std::string e = loadError("<Node name=\"root\">\n<include href=\"Objects/Body.xml\" totalMas=\"2\" "
                                    "other__position=\"1 1 1\"/>\n</Node>");
    EXPECT_NE(e.find("scene.xml:2: error: /root: the override 'totalMas' of <include href='Objects/Body.xml'> "
                     "replaces nothing: no component of the included file writes 'totalMas'"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("the override 'other__position' of <include href='Objects/Body.xml'> replaces nothing: no "
                     "component named 'other' of the included file writes 'position'"),
              std::string::npos)
        << e;
}

TEST_F(DataFolder, ARootNotNamedGroupBecomesAChildNode) {
    test::writeFile(top_ + "/examples/Objects/Ball.xml", R"(<Node name="Ball" dt="0.5">
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>)");
    test::writeFile(scene_, R"(<Node name="root">
  <include href="Objects/Ball.xml"/>
  <include name="Ball 2" href="Objects/Ball.xml" position="4 5 6"/>
</Node>)");
    Diagnostics notices;
    Simulation sim(loadScene(scene_, notices));
    sim.init();
    EXPECT_EQ(test::componentAt<MechanicalObject3>(sim, "Ball/dofs").d_position.value()[0], Vec3(0, 0, 0));
    EXPECT_EQ(test::componentAt<MechanicalObject3>(sim, "Ball 2/dofs").d_position.value()[0], Vec3(4, 5, 6));
    EXPECT_EQ(dynamic_cast<Node*>(test::findByPath(sim.root(), "Ball 2"))->dt(), 0.5);
}

TEST_F(DataFolder, NestedIncludesTakeTheOuterOverride) {
    test::writeFile(top_ + "/examples/Objects/Inner.xml",
                    "<Node name=\"Group\"><MechanicalObject name=\"dofs\" position=\"0 0 0\"/></Node>");
    test::writeFile(top_ + "/examples/Objects/Outer.xml",
                    "<Node name=\"Group\"><include href=\"Inner.xml\" position=\"1 1 1\"/></Node>");
    test::writeFile(scene_, "<Node name=\"root\"><include href=\"Objects/Outer.xml\" position=\"2 2 2\"/></Node>");
    Diagnostics notices;
    Simulation sim(loadScene(scene_, notices));
    sim.init();
    EXPECT_EQ(test::componentAt<MechanicalObject3>(sim, "dofs").d_position.value()[0], Vec3(2, 2, 2));
}

TEST_F(DataFolder, TagsNamingAnObjectsFileAreSofasXmlMacros) {
    test::writeFile(top_ + "/examples/Objects/Pebble.xml", R"(<Node name="Pebble">
  <MechanicalObject name="dofs" position="0 0 0"/>
  <UniformMass name="mass" totalMass="1"/>
</Node>)");
    test::writeFile(scene_, R"(<Node name="root">
  <Pebble totalMass="3"/>
  <Pebble name="second" dofs__position="7 8 9"/>
</Node>)");
    Diagnostics notices;
    Simulation sim(loadScene(scene_, notices));
    sim.init();
    EXPECT_EQ(test::componentAt<Component>(sim, "Pebble/mass").findField("totalMass")->text(), "3");
    EXPECT_EQ(test::componentAt<MechanicalObject3>(sim, "second/dofs").d_position.value()[0], Vec3(7, 8, 9));
    EXPECT_NE(loadError("<Node name=\"root\">\n<Pebble totalMass=\"3\" scale=\"2\"/>\n</Node>")
                  .find("scene.xml:2: error: /root: the override 'scale' of <Pebble> (SOFA's XML macro " + top_ +
                        "/examples/Objects/Pebble.xml) replaces nothing"),
              std::string::npos);
}

} // namespace
} // namespace flexgraph
