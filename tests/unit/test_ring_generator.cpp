// RingGenerator: frames on the circle with the documented axes, the lines of
// a closed ring and of an open arc, and its outputs read through value links
// by a Rigid3d MechanicalObject and a MeshTopology.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "components/topology/MeshTopology.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

std::unique_ptr<Simulation> ringScene(const std::string& ringAttributes) {
    return test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <RingGenerator name="ring" )" +
                                ringAttributes +
                                R"(/>
  <MechanicalObject template="Rigid3d" name="frames" position="@ring.position"/>
  <MeshTopology name="topology" lines="@ring.lines"/>
</Node>)");
}

TEST(RingGenerator, ClosedRingFramesAndLines) {
    const Vec3 center(0.1, -0.2, 0.3), axis = Vec3(1, 2, 2) / 3;
    auto sim = ringScene(R"(center="0.1 -0.2 0.3" axis="1 2 2" radius="0.02605" nbNodes="40")");
    const auto& frames = test::componentAt<MechanicalObjectRigid3>(*sim, "/frames").d_position.value();
    const auto& lines = test::componentAt<MeshTopology>(*sim, "/topology").edges();
    ASSERT_EQ(frames.size(), 40u);
    ASSERT_EQ(lines.size(), 40u);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const Vec3 radial = frames[i].center - center;
        EXPECT_NEAR(radial.norm(), 0.02605, 1e-15);
        EXPECT_NEAR(radial.dot(axis), 0.0, 1e-15);
        const Mat3 r = frames[i].orientation.toRotationMatrix();
        const Vec3 next = frames[(i + 1) % 40].center - frames[i].center;
        const Vec3 previous = frames[i].center - frames[(i + 39) % 40].center;
        EXPECT_NEAR(r.col(0).dot((next + previous).normalized()), 1.0, 1e-12) << "x is the tangent";
        EXPECT_NEAR(r.col(1).dot(-radial.normalized()), 1.0, 1e-12) << "y points to the centre";
        EXPECT_NEAR(r.col(2).dot(axis), 1.0, 1e-12) << "z is the axis";
        EXPECT_EQ(lines[i][0], i);
        EXPECT_EQ(lines[i][1], (i + 1) % 40);
    }
    // Consecutive frames are evenly spaced: chord 2 R sin(pi / N).
    EXPECT_NEAR((frames[1].center - frames[0].center).norm(), 2 * 0.02605 * std::sin(std::numbers::pi / 40), 1e-15);
}

TEST(RingGenerator, OpenArcIncludesBothEnds) {
    auto sim = ringScene(R"(radius="2" nbNodes="5" arcAngle="90" startDirection="1 0 0")");
    const auto& frames = test::componentAt<MechanicalObjectRigid3>(*sim, "/frames").d_position.value();
    const auto& lines = test::componentAt<MeshTopology>(*sim, "/topology").edges();
    ASSERT_EQ(frames.size(), 5u);
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_NEAR((frames[0].center - Vec3(2, 0, 0)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((frames[4].center - Vec3(0, 2, 0)).norm(), 0.0, 1e-15);
    EXPECT_EQ(lines.back()[0], 3u);
    EXPECT_EQ(lines.back()[1], 4u);
}

TEST(RingGenerator, FullOpenRingHasNoClosingLine) {
    auto sim = ringScene(R"(radius="1" nbNodes="6" closed="false")");
    EXPECT_EQ(test::componentAt<MeshTopology>(*sim, "/topology").edges().size(), 5u);
}

} // namespace
} // namespace flexgraph
