// The options every mesh loader shares (MeshLoader.h), on an OBJ the test
// writes: SOFA's order scale -> rotate -> translate with SOFA's Euler
// convention (about x, then y, then z, fixed axes, degrees), the legacy
// uniform `scale`, normals rotated with the points, flipNormals and
// triangulate on quads.

#include <cmath>

#include "support/MeshLoaderScenes.h"

namespace flexgraph {
namespace {

class MeshLoaderTransform : public test::MeshFiles {
protected:
    std::string quad() const {
        return write("quad.obj", "v 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\nvn 1 0 0\nf 1//1 2//1 3//1 4//1\n");
    }
};

void expectNear(const Vec3& a, const Vec3& b) {
    EXPECT_LT((a - b).norm(), 1e-12) << a.transpose() << " vs " << b.transpose();
}

TEST_F(MeshLoaderTransform, ScalesThenRotatesXThenYThenZThenTranslates) {
    auto sim = load("MeshOBJLoader", quad(), R"(scale3d="2 3 4" rotation="90 0 90" translation="10 0 0")");
    const auto& p = loader(*sim).d_position.value();
    // (1,0,0) -> scaled (2,0,0) -> about x: (2,0,0) -> about z by 90: (0,2,0) -> + (10,0,0).
    expectNear(p[0], Vec3(10, 2, 0));
    // (0,1,0) -> (0,3,0) -> about x by 90: (0,0,3) -> about z: unchanged -> (10,0,3).
    expectNear(p[1], Vec3(10, 0, 3));
    // (0,0,1) -> (0,0,4) -> about x: (0,-4,0) -> about z: (4,0,0) -> (14,0,0).
    expectNear(p[2], Vec3(14, 0, 0));
    // The normal (1,0,0) turns with the points: (0,1,0).
    expectNear(loader(*sim).d_normals.value()[0], Vec3(0, 1, 0));
}

TEST_F(MeshLoaderTransform, RotationAboutYAloneAndUniformScale) {
    auto sim = load("MeshOBJLoader", quad(), R"(rotation="0 90 0" scale="0.5 0.5 0.5")");
    // (0,0,1) * 0.5 about y by 90 degrees: (0.5, 0, 0).
    expectNear(loader(*sim).d_position.value()[2], Vec3(0.5, 0, 0));
    auto twice = load("MeshOBJLoader", quad(), R"(scale="2" scale3d="1 2 3")");
    expectNear(loader(*twice).d_position.value()[3], Vec3(2, 4, 6));
    const std::string why = error("MeshOBJLoader", quad(), R"(scale="1 2 3")");
    EXPECT_NE(why.find("SOFA would use only the first"), std::string::npos) << why;
}

TEST_F(MeshLoaderTransform, AMatrixReplacesScaleRotationAndTranslation) {
    // A quarter turn about z, then a shift of 1 along x.
    auto sim = load("MeshOBJLoader", quad(), R"(transformation="0 -1 0 1  1 0 0 0  0 0 1 0  0 0 0 1")");
    expectNear(loader(*sim).d_position.value()[0], Vec3(1, 1, 0));
    expectNear(loader(*sim).d_position.value()[1], Vec3(0, 0, 0));
    expectNear(loader(*sim).d_normals.value()[0], Vec3(0, 1, 0));
    const std::string both =
        error("MeshOBJLoader", quad(), R"(transformation="1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1" translation="1 0 0")");
    EXPECT_NE(both.find("give transformation or translation, not both"), std::string::npos) << both;
    const std::string projective =
        error("MeshOBJLoader", quad(), R"(transformation="1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1")");
    EXPECT_NE(projective.find("the last row must be 0 0 0 1"), std::string::npos) << projective;
}

TEST_F(MeshLoaderTransform, SubelementsOfAHexahedron) {
    const std::string cube = write("cube.vtk", "# vtk DataFile Version 3.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                                               "POINTS 8 double\n0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n"
                                               "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n");
    auto sim = load("MeshVTKLoader", cube, R"(createSubelements="true")");
    const auto& quads = loader(*sim).d_quads.value();
    EXPECT_EQ(quads,
              (std::vector<Quad>{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}));
    EXPECT_EQ(loader(*sim).d_edges.value().size(), 12u);
    EXPECT_TRUE(loader(*sim).d_triangles.value().empty());
}

TEST_F(MeshLoaderTransform, FlipsAndTriangulates) {
    auto flipped = load("MeshOBJLoader", quad(), R"(flipNormals="true")");
    EXPECT_EQ(loader(*flipped).d_quads.value(), (std::vector<Quad>{{3, 2, 1, 0}}));
    auto both = load("MeshOBJLoader", quad(), R"(flipNormals="true" triangulate="true")");
    EXPECT_EQ(loader(*both).d_triangles.value(), (std::vector<Triangle>{{2, 1, 0}, {3, 2, 0}}));
}

} // namespace
} // namespace flexgraph
