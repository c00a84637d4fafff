// BoxROI (components/engine/BoxROI.cpp): the points and elements inside its
// boxes, from the topology in its context or from elements given to it
// (SOFA's triangles="@loader.triangles", src="@loader"), the compute flags,
// and the refused re-selection.

#include <gtest/gtest.h>

#include "support/TestScene.h"

namespace flexgraph {
namespace {

// A 3 x 2 grid of points (x = 0, 0.5, 1; y = 0, 1) and its four triangles.
const char* kGrid = R"(<GridMeshCreator name="loader" resolution="3 2"/>)";

std::vector<Index> indicesOf(Simulation& sim, const std::string& field) {
    const BaseData* data = test::componentAt<Component>(sim, "/box").findField(field);
    EXPECT_NE(data, nullptr) << field;
    return data == nullptr ? std::vector<Index>{} : ValueTraits<std::vector<Index>>::parse(data->text());
}

std::unique_ptr<Simulation> scene(const std::string& body) {
    return test::makeSimulation("<Node name=\"root\">\n  " + std::string(kGrid) + "\n  " + body + "\n</Node>\n");
}

TEST(BoxROI, GivenTrianglesAreSelectedWhenAllTheirPointsAreInside) {
    // The box holds x <= 0.6: points 0, 1, 3, 4, and the triangles of the first cell.
    auto sim = scene(R"(<BoxROI name="box" box="-0.1 -0.1 -0.1  0.6 1.1 0.1" position="@loader.position"
                                triangles="@loader.triangles"/>)");
    EXPECT_EQ(indicesOf(*sim, "indices"), (std::vector<Index>{0, 1, 3, 4}));
    EXPECT_EQ(indicesOf(*sim, "triangleIndices"), (std::vector<Index>{0, 1}));
}

TEST(BoxROI, SrcTakesThePointsAndElementsOfALoader) {
    auto sim = scene(R"(<BoxROI name="box" src="@loader" box="0.4 -0.1 -0.1  1.1 1.1 0.1" strict="false"/>)");
    EXPECT_EQ(indicesOf(*sim, "indices"), (std::vector<Index>{1, 2, 4, 5}));
    // Centres inside x >= 0.4: the second cell's two triangles (x = 5/6, 2/3), not the first's (1/3, 1/6).
    EXPECT_EQ(indicesOf(*sim, "triangleIndices"), (std::vector<Index>{2, 3}));
}

TEST(BoxROI, AComputeFlagLeavesItsKindOut) {
    auto sim = scene(R"(<BoxROI name="box" src="@loader" box="-1 -1 -1  2 2 2" computeTriangles="false"/>)");
    EXPECT_EQ(indicesOf(*sim, "indices").size(), 6u);
    EXPECT_TRUE(indicesOf(*sim, "triangleIndices").empty());
}

TEST(BoxROI, ReselectingEveryStepIsRefused) {
    try {
        scene(R"(<BoxROI name="box" src="@loader" box="-1 -1 -1  2 2 2" doUpdate="true"/>)");
        ADD_FAILURE() << "doUpdate=true was accepted";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("selects once, at init"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace flexgraph
