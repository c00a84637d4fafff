// The paper's Section IV plan, scenes/paper/oring_tetra_plan.xml (the world of oring_tetra_world.xml): the 1088-node,
// 3072-tet Mooney-Rivlin ring (mixed u/p), T = 10, the straight start through
// the cylinder. After the plan: every sample's largest penetration <= 0.1 mm,
// the ring seated at t = T. The planning time is recorded (the aim is < 10 s
// on the 2-core machine; it is measured, not asserted, as the machine is shared).

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "TrajoptPlan.h"

namespace {

TEST(TrajectoryOptimizerPaperScene, PlansTheTetrahedralRingAroundTheCylinder) {
    const std::string file = std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/paper/oring_tetra_plan.xml";
    std::ifstream in(file);
    std::stringstream xml;
    xml << in.rdbuf();
    const trajopt_test::RingPlan r = trajopt_test::planScene(xml.str(), file); // it includes oring_tetra_world.xml
    ASSERT_TRUE(r.converged) << r.failure;
    ASSERT_EQ(r.penetration.size(), 10u);
    for (std::size_t k = 0; k < r.penetration.size(); ++k)
        EXPECT_LE(r.penetration[k], 1e-4) << "sample " << k + 1;
    EXPECT_TRUE(r.seated);
    RecordProperty("planSeconds", std::to_string(r.seconds));
    RecordProperty("newtonIterations", std::to_string(r.iterations));
    std::printf("plan: %d Newton iterations, %.2f s\n", r.iterations, r.seconds);
}

} // namespace
