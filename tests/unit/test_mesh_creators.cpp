// GridMeshCreator and StringMeshCreator (components/loader/MeshCreators.cpp):
// the points, the elements and their orientation for each triangle pattern,
// the loader transform applied after, and the refused resolutions.

#include "support/MeshLoaderScenes.h"

namespace flexgraph {
namespace {

class MeshCreators : public test::MeshFiles {
protected:
    std::unique_ptr<Simulation> create(const std::string& tag, const std::string& attributes) const {
        return test::makeSimulation("<Node name=\"root\">\n  <" + tag + " name=\"loader\" " + attributes +
                                    "/>\n</Node>\n");
    }
    std::string refused(const std::string& tag, const std::string& attributes) const {
        try {
            create(tag, attributes);
        } catch (const std::exception& e) {
            return e.what();
        }
        ADD_FAILURE() << tag << " " << attributes << " was accepted";
        return {};
    }
};

/// The normal of triangle t of `mesh`, unnormalised (twice its area).
Vec3 normalOf(const MeshLoader& mesh, const Triangle& t) {
    const auto& p = mesh.d_position.value();
    return (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
}

TEST_F(MeshCreators, AGridHasItsVerticesRowByRowOnTheUnitSquare) {
    auto sim = create("GridMeshCreator", R"(resolution="3 2" trianglePattern="0")");
    const MeshLoader& grid = loader(*sim);
    const std::vector<Vec3> expected = {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 1, 0}, {1, 1, 0}};
    EXPECT_EQ(grid.d_position.value(), expected);
    const std::vector<Quad> quads = {{0, 1, 4, 3}, {1, 2, 5, 4}};
    EXPECT_EQ(grid.d_quads.value(), quads);
    EXPECT_TRUE(grid.d_triangles.value().empty());
}

TEST_F(MeshCreators, EachTrianglePatternCoversTheCellsCounterClockwise) {
    // Pattern 2 (SOFA's default): every diagonal from (i, j) to (i+1, j+1);
    // 3: the other diagonal; 1: the two alternating, cell by cell.
    const std::vector<std::pair<std::string, std::vector<Triangle>>> patterns = {
        {"2", {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}}},
        {"3", {{0, 1, 3}, {1, 4, 3}, {1, 2, 4}, {2, 5, 4}}},
        {"1", {{0, 1, 4}, {0, 4, 3}, {1, 2, 4}, {2, 5, 4}}},
    };
    for (const auto& [pattern, triangles] : patterns) {
        auto sim = create("GridMeshCreator", "resolution=\"3 2\" trianglePattern=\"" + pattern + "\"");
        const MeshLoader& grid = loader(*sim);
        EXPECT_EQ(grid.d_triangles.value(), triangles) << "pattern " << pattern;
        double area = 0;
        for (const Triangle& t : grid.d_triangles.value()) {
            EXPECT_GT(normalOf(grid, t).z(), 0) << "pattern " << pattern;
            area += 0.5 * normalOf(grid, t).norm();
        }
        EXPECT_DOUBLE_EQ(area, 1.0) << "pattern " << pattern << ": the triangles tile the unit square";
    }
}

TEST_F(MeshCreators, TheLoaderTransformAppliesAfterCreation) {
    auto sim = create("GridMeshCreator", R"(resolution="2 2" scale3d="2 4 1" translation="0 2 0")");
    const std::vector<Vec3> expected = {{0, 2, 0}, {2, 2, 0}, {0, 6, 0}, {2, 6, 0}};
    EXPECT_EQ(loader(*sim).d_position.value(), expected);
}

TEST_F(MeshCreators, AStringIsAChainOfEdgesOnTheUnitSegment) {
    auto sim = create("StringMeshCreator", R"(resolution="5" rotation="0 0 90")");
    const MeshLoader& string = loader(*sim);
    ASSERT_EQ(string.d_position.value().size(), 5u);
    // Rotated a quarter turn about z: the x axis becomes the y axis.
    EXPECT_LT((string.d_position.value()[2] - Vec3(0, 0.5, 0)).norm(), 1e-15);
    const std::vector<Edge> edges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}};
    EXPECT_EQ(string.d_edges.value(), edges);
}

TEST_F(MeshCreators, SofasFilenameIsAcceptedAndSaidNotToBeRead) {
    const std::string scene = write("grid.xml", R"(<Node name="root">
  <GridMeshCreator name="loader" filename="nofile" resolution="2 2"/>
</Node>
)");
    const test::CommandResult r = test::runFlexgraph("check '" + scene + "'");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("filename=\"nofile\" is not read"), std::string::npos) << r.output;
}

TEST_F(MeshCreators, RigidFramesTakingTheGridsPointsSitThereUnrotated) {
    // SOFA's src link from points to frames (its SubsetMultiMapping example).
    auto sim = test::makeSimulation(R"(<Node name="root">
  <GridMeshCreator name="loader" resolution="2 2" translation="0 2 0"/>
  <MechanicalObject template="Rigid3d" name="frames" src="@loader"/>
</Node>
)");
    const auto& frames = test::componentAt<MechanicalState>(*sim, "/frames");
    ASSERT_EQ(frames.size(), 4);
    std::vector<double> q(static_cast<std::size_t>(frames.coordCount()));
    frames.writePositions(q.data());
    const std::vector<double> last(q.end() - 7, q.end());
    EXPECT_EQ(last, (std::vector<double>{1, 3, 0, 0, 0, 0, 1})) << "centre (1, 3, 0), identity quaternion";
}

TEST_F(MeshCreators, ResolutionsThatAreNotAMeshAreRefused) {
    EXPECT_NE(refused("GridMeshCreator", R"(resolution="1 4")").find("at least 2 each way"), std::string::npos);
    EXPECT_NE(refused("GridMeshCreator", R"(resolution="2.5 4")").find("whole numbers"), std::string::npos);
    EXPECT_NE(refused("GridMeshCreator", R"(resolution="3000 3000")").find("more than 4194304 vertices"),
              std::string::npos);
    EXPECT_NE(refused("GridMeshCreator", R"(trianglePattern="4")").find("trianglePattern"), std::string::npos);
    EXPECT_NE(refused("StringMeshCreator", R"(resolution="1")").find("resolution"), std::string::npos);
}

} // namespace
} // namespace flexgraph
