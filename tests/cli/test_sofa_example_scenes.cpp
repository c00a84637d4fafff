// SOFA's hyperelastic example scene, in the structure of
// examples/Component/SolidMechanics/FEM/TetrahedronHyperelasticityFEMForceField.scn
// (scenes/examples/sofa/): it loads and runs with `flexgraph`, and in process
// each beam (a RegularGridTopology split by Hexa2TetraTopologicalMapping)
// bends down under gravity while its clamped end stays. The parts of SOFA's
// scene flexgraph lacks give clear errors.

#include <cmath>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/topology/Topology.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

const std::string scene =
    std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/examples/sofa/TetrahedronHyperelasticityFEMForceField.xml";

TEST(SofaExampleScenes, HyperelasticBeamsRunWithTheProgram) {
    const std::string out = test::temporaryFolder("sofa-hyperelastic");
    const test::CommandResult r = test::runFlexgraph("run '" + scene + "' --steps 20 --output '" + out + "'");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("error"), std::string::npos) << r.output;
    // The inert SOFA companions say so.
    EXPECT_NE(r.output.find("has nothing to do"), std::string::npos) << r.output;
}

TEST(SofaExampleScenes, HyperelasticBeamsBendUnderGravity) {
    auto sim = test::makeSimulation(test::readFile(scene), scene);
    for (const std::string beam : {"StVenantKirchhoff", "NeoHookean", "MooneyRivlin"}) {
        const Topology& tets = test::componentAt<Topology>(*sim, "/" + beam + "/tetras/Container");
        EXPECT_EQ(tets.tetrahedra().size(), 6u * 2 * 2 * 7) << beam;
    }
    std::map<std::string, std::vector<Vec3>> start;
    for (const std::string beam : {"StVenantKirchhoff", "NeoHookean", "MooneyRivlin"})
        start[beam] = test::componentAt<MechanicalObject3>(*sim, "/" + beam + "/mechObj").d_position.value();
    for (int step = 0; step < 40; ++step)
        sim->step();
    for (const auto& [beam, x0] : start) {
        const auto& x = test::componentAt<MechanicalObject3>(*sim, "/" + beam + "/mechObj").d_position.value();
        ASSERT_EQ(x.size(), 72u);
        double tipDrop = 0, clampedMove = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            ASSERT_TRUE(x[i].allFinite()) << beam;
            if (x0[i].z() < 0.05)
                clampedMove = std::max(clampedMove, (x[i] - x0[i]).norm());
            if (x0[i].z() > 2.69)
                tipDrop += (x0[i].y() - x[i].y()) / 9;
        }
        EXPECT_EQ(clampedMove, 0.0) << beam;
        EXPECT_GT(tipDrop, 0.01) << beam;
        std::printf("%s beam: tip dropped %.4g m after 0.2 s\n", beam.c_str(), tipDrop);
    }
}

std::string errorOf(const std::string& xml) {
    try {
        (void)test::makeSimulation(xml);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "no error";
}

TEST(SofaExampleScenes, WhatFlexgraphLacksIsAClearError) {
    // The corotational beam of SOFA's scene without its tetrahedra.
    EXPECT_NE(errorOf(R"(<Node name="root"><MechanicalObject position="0 0 0"/>
      <TetrahedronFEMForceField youngModulus="10000" poissonRatio="0.45" method="large"/></Node>)")
                  .find("no topology found"),
              std::string::npos);
    // SOFA's materials flexgraph lacks are refused, naming the ones it has.
    EXPECT_NE(errorOf(R"(<Node name="root"><MeshTopology position="0 0 0 1 0 0 0 1 0 0 0 1" tetrahedra="0 1 2 3"/>
      <MechanicalObject/><StandardTetrahedralFEMForceField materialName="Costa" ParameterSet="1 2 3 4 5 6 7 8"/></Node>)")
                  .find("not one of: ArrudaBoyce NeoHookean MooneyRivlin StVenantKirchhoff"),
              std::string::npos);
}

} // namespace
} // namespace flexgraph
