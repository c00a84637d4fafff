// SOFA's rigid mass files (components/mass/RigidMassFile.h) and
// UniformMass<Rigid3d>'s filename: the values read, and each malformed file
// refused with its line.

#include <gtest/gtest.h>

#include "components/mass/RigidMassFile.h"
#include "framework/core/Error.h"
#include "framework/mechanics/MechanicalState.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

const std::string torus = "Xsp 3.0\nvertexMass 5\nvolm 8.7452405401\n"
                          "inrt 1.39 0 0.1 0 3.22 0 0.1 0 1.95\ncenter 0.0184738064 0 0\n";

TEST(RigidMassFile, ReadsSofasKeywords) {
    const std::string folder = test::temporaryFolder("rigid-mass");
    test::writeFile(folder + "/torus.rigid", torus);
    const RigidMassFile f = readRigidMassFile(folder + "/torus.rigid");
    EXPECT_EQ(f.mass.mass, 5);
    EXPECT_EQ(f.volume, 8.7452405401);
    EXPECT_EQ(f.mass.inertia(0, 0), 1.39);
    EXPECT_EQ(f.mass.inertia(0, 2), 0.1);
    EXPECT_EQ(f.mass.inertia(2, 0), 0.1);
    EXPECT_EQ(f.mass.inertia(1, 1), 3.22);
    EXPECT_EQ(f.center.x(), 0.0184738064);
}

TEST(RigidMassFile, RefusesWhatItCannotReadWithTheLine) {
    const std::string folder = test::temporaryFolder("rigid-mass-bad");
    const auto errorOf = [&](const std::string& text) {
        test::writeFile(folder + "/bad.rigid", text);
        try {
            (void)readRigidMassFile(folder + "/bad.rigid");
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(errorOf("mass 5\n").find("bad.rigid:1: not a rigid mass file"), std::string::npos);
    EXPECT_NE(errorOf("Xsp 3.0\nmass 5\ngrav 0 0 0\n").find("bad.rigid:3: unknown keyword 'grav'"), std::string::npos);
    EXPECT_NE(errorOf("Xsp 3.0\nmass 5\ninrt 1 0 0\n").find("bad.rigid:3: 'inrt' needs 9 numbers"), std::string::npos);
    EXPECT_NE(errorOf("Xsp 3.0\nmass -1\n").find("the mass must be > 0"), std::string::npos);
    EXPECT_NE(errorOf("Xsp 3.0\nmass 5\n").find("no inrt line"), std::string::npos);
}

TEST(RigidMassFile, GivesUniformMassItsMassAndInertia) {
    const std::string folder = test::temporaryFolder("rigid-mass-scene");
    test::writeFile(folder + "/torus.rigid", torus);
    const std::string scene = folder + "/scene.xml";
    auto sim = test::makeSimulation(R"(<Node name="root" dt="0.01" gravity="0 0 -10">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3" position="0 0 0 0 0 0 1" velocity="0 0 0 0 0 2"/>
  <UniformMass filename="torus.rigid"/>
</Node>)",
                                    scene);
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    // 1/2 w^T (m I) w with w = (0, 0, 2) rad/s: 1/2 4 (5 1.95) = 19.5 J.
    EXPECT_NEAR(system.kineticEnergy(q, v), 19.5, 1e-12);
    // totalMass replaces the file's mass, its inertia per unit mass stays (SOFA's rule): 1/2 4 (2 1.95).
    auto heavier = test::makeSimulation(R"(<Node name="root"><EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject template="Rigid3" position="0 0 0 0 0 0 1" velocity="0 0 0 0 0 2"/>
  <UniformMass filename="torus.rigid" totalMass="2"/></Node>)",
                                        scene);
    test::firstSystem(*heavier).gather(q, v);
    EXPECT_NEAR(test::firstSystem(*heavier).kineticEnergy(q, v), 7.8, 1e-12);
    try {
        (void)test::makeSimulation(R"(<Node name="root"><MechanicalObject template="Rigid3" position="0 0 0 0 0 0 1"/>
  <UniformMass filename="torus.rigid" vertexMass="1 1 1 0 0 0 1 0 0 0 1"/></Node>)",
                                   scene);
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("give filename or vertexMass"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace flexgraph
