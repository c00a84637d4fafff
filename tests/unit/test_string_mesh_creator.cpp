// StringMeshCreator: SOFA's procedural 1-D mesh, its points and edges, and
// its transform.

#include <gtest/gtest.h>

#include "framework/core/Data.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

TEST(StringMeshCreator, EvenlySpacedPointsOnTheUnitXSegmentJoinedInTurn) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <StringMeshCreator name="loader" resolution="5" scale3d="2 1 1" translation="0 1 0"/>
  <EdgeSetTopologyContainer name="topology" position="@loader.position" edges="@loader.edges"/>
</Node>)");
    auto& loader = test::componentAt<Component>(*sim, "/root/loader");
    const auto* position = dynamic_cast<const Data<std::vector<Vec3>>*>(loader.findField("position"));
    const auto* edges = dynamic_cast<const Data<std::vector<Edge>>*>(loader.findField("edges"));
    ASSERT_NE(position, nullptr);
    ASSERT_NE(edges, nullptr);
    ASSERT_EQ(position->value().size(), 5u);
    ASSERT_EQ(edges->value().size(), 4u);
    for (std::size_t i = 0; i < 5; ++i)
        EXPECT_LT((position->value()[i] - Vec3(2.0 * static_cast<double>(i) / 4, 1, 0)).norm(), 1e-15) << i;
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(edges->value()[i], (Edge{static_cast<Index>(i), static_cast<Index>(i + 1)}));
}

} // namespace
} // namespace flexgraph
