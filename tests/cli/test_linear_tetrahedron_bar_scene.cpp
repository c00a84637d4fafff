// scenes/examples/sofa/TetrahedronFEMForceField_bar.xml, SOFA's way of making
// a deformable bar (RegularGridTopology + Hexa2TetraTopologicalMapping, the
// state, mass, ROI and TetrahedronFEMForceField in one node with both
// topologies): it runs with the program, and in process the clamped end stays
// while the free end sags, with a von Mises stress highest at the clamp.

#include <algorithm>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

const std::string scene = std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/examples/sofa/TetrahedronFEMForceField_bar.xml";

TEST(LinearTetrahedronBarScene, RunsWithTheProgram) {
    const std::string out = test::temporaryFolder("linear-fem-bar");
    const test::CommandResult r = test::runFlexgraph("run '" + scene + "' --steps 5 --output '" + out + "'");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("error"), std::string::npos) << r.output;
}

TEST(LinearTetrahedronBarScene, TheFreeEndSagsTheClampHolds) {
    auto sim = test::makeSimulation(test::readFile(scene), scene);
    const std::vector<Vec3> x0 = test::componentAt<MechanicalObject3>(*sim, "/bar/dofs").d_position.value();
    ASSERT_EQ(x0.size(), 20u * 6 * 6);
    for (int step = 0; step < 50; ++step)
        sim->step();
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/bar/dofs").d_position.value();
    double tipDrop = 0, clampedMove = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        ASSERT_TRUE(x[i].allFinite());
        if (x0[i].x() < 1e-9)
            clampedMove = std::max(clampedMove, (x[i] - x0[i]).norm());
        if (x0[i].x() > 0.2 - 1e-9)
            tipDrop += (x0[i].y() - x[i].y()) / 36;
    }
    std::printf("tip drop after 0.5 s: %.4g m\n", tipDrop);
    EXPECT_EQ(clampedMove, 0.0);
    EXPECT_GT(tipDrop, 0.005);
    EXPECT_LT(tipDrop, 0.1);
    std::istringstream values(test::findByPath(sim->root(), "/bar/fem")->findField("vonMisesPerElement")->text());
    std::vector<double> vm;
    for (double v; values >> v;)
        vm.push_back(v);
    ASSERT_EQ(vm.size(), 19u * 5 * 5 * 6);
    // The elements of the first cell layer (the clamp) carry more stress than those of the last: the grid's
    // cells are numbered x fastest (19 per row), six tetrahedra each.
    double first = 0, last = 0;
    for (std::size_t e = 0; e < vm.size(); ++e) {
        const std::size_t i = (e / 6) % 19;
        if (i == 0)
            first = std::max(first, vm[e]);
        if (i == 18)
            last = std::max(last, vm[e]);
    }
    std::printf("largest von Mises stress: %.4g Pa at the clamp, %.4g Pa at the free end\n", first, last);
    EXPECT_GT(first, 5 * last);
}

} // namespace
} // namespace flexgraph
