// MeshOBJLoader on OBJ files the test writes: positions, normals and texture
// coordinates per point with and without handleSeams, quads kept or split
// (triangulate), polygons split in a fan, lines as edges, groups and
// materials, relative indices; and the located errors of bad files.

#include "support/MeshLoaderScenes.h"

namespace flexgraph {
namespace {

class MeshOBJLoader : public test::MeshFiles {};

/// A unit square (a quad, 4 positions) over a triangle, with 2 normals and 5 texture coordinates: the corner at
/// position 2 appears with two texture coordinates, a seam.
const char* const seamed = R"(# a seam at position 2
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 2 0 0
vn 0 0 1
vn 0 0 -1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vt 0.5 0.5
g square
usemtl red
f 1/1/1 2/2/1 3/3/1 4/4/1
g wing
f 2/2/2 5/5/2 3/5/2
)";

TEST_F(MeshOBJLoader, KeepsQuadsAndGivesOneNormalAndTexcoordPerPosition) {
    auto sim = load("MeshOBJLoader", write("seamed.obj", seamed));
    const MeshLoader& l = loader(*sim);
    EXPECT_EQ(l.d_position.value().size(), 5u);
    EXPECT_EQ(l.d_quads.value(), (std::vector<Quad>{{0, 1, 2, 3}}));
    EXPECT_EQ(l.d_triangles.value(), (std::vector<Triangle>{{1, 4, 2}}));
    // Position 1 has corners with normals +z and -z: their sum is 0, left as 0; position 0 has +z only.
    ASSERT_EQ(l.d_normals.value().size(), 5u);
    EXPECT_EQ(l.d_normals.value()[0], Vec3(0, 0, 1));
    EXPECT_EQ(l.d_normals.value()[1], Vec3(0, 0, 0));
    EXPECT_EQ(l.d_normals.value()[4], Vec3(0, 0, -1));
    // The first corner's texture coordinate: position 2 is (1, 1) in the quad, before the triangle's (0.5, 0.5).
    ASSERT_EQ(l.d_texcoords.value().size(), 5u);
    EXPECT_EQ(l.d_texcoords.value()[2], Vec2(1, 1));
    EXPECT_EQ(l.d_texcoords.value()[4], Vec2(0.5, 0.5));
    ASSERT_EQ(l.d_quadsGroups.value().size(), 1u);
    EXPECT_EQ(l.d_quadsGroups.value()[0], (PrimitiveGroup{"square", "red", -1, 0, 1}));
    ASSERT_EQ(l.d_trianglesGroups.value().size(), 1u);
    EXPECT_EQ(l.d_trianglesGroups.value()[0], (PrimitiveGroup{"wing", "red", -1, 0, 1}));
    EXPECT_EQ(l.d_trianglesGroups.text(), "wing red -1 0 1");
}

TEST_F(MeshOBJLoader, HandleSeamsMakesAPointPerDistinctCorner) {
    auto sim = load("MeshOBJLoader", write("seamed.obj", seamed), R"(handleSeams="true")");
    const MeshLoader& l = loader(*sim);
    // Positions 0, 3, 4 have one variant; 1 has (vt 2, vn 1) and (vt 2, vn 2); 2 has (vt 3, vn 1) and (vt 5, vn 2).
    const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}};
    EXPECT_EQ(l.d_position.value(), points);
    EXPECT_EQ(l.d_quads.value(), (std::vector<Quad>{{0, 1, 3, 5}}));
    EXPECT_EQ(l.d_triangles.value(), (std::vector<Triangle>{{2, 6, 4}}));
    const std::vector<Vec3> normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, -1}, {0, 0, 1}, {0, 0, -1}, {0, 0, 1}, {0, 0, -1}};
    EXPECT_EQ(l.d_normals.value(), normals);
    const std::vector<Vec2> uv = {{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0.5, 0.5}, {0, 1}, {0.5, 0.5}};
    EXPECT_EQ(l.d_texcoords.value(), uv);
}

TEST_F(MeshOBJLoader, TriangulatesQuadsAndSplitsPolygonsInAFan) {
    const std::string file = write("poly.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 1 0\n"
                                               "f 1 2 3 4\nf -5 -4 -3 -2 -1\nl 1 3 5\nf 4 2\n");
    auto plain = load("MeshOBJLoader", file);
    EXPECT_EQ(loader(*plain).d_quads.value(), (std::vector<Quad>{{0, 1, 2, 3}}));
    EXPECT_EQ(loader(*plain).d_triangles.value(), (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}));
    // A line's segments and a 2-vertex face are edges, smaller index first.
    EXPECT_EQ(loader(*plain).d_edges.value(), (std::vector<Edge>{{0, 2}, {2, 4}, {1, 3}}));
    EXPECT_TRUE(loader(*plain).d_normals.value().empty());
    EXPECT_TRUE(loader(*plain).d_texcoords.value().empty());
    auto split = load("MeshOBJLoader", file, R"(triangulate="1")");
    EXPECT_TRUE(loader(*split).d_quads.value().empty());
    EXPECT_EQ(loader(*split).d_triangles.value(),
              (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 3}, {0, 3, 4}}));
}

TEST_F(MeshOBJLoader, ScalarPositionsGetZerosAsInSofa) {
    // SOFA's scenes store a scalar field as 'v t' lines; SOFA reads them as (t, 0, 0).
    const std::string file = write("field.obj", "v 0.5\nv 1 2\n");
    auto sim = load("MeshOBJLoader", file);
    EXPECT_EQ(loader(*sim).d_position.value(), (std::vector<Vec3>{{0.5, 0, 0}, {1, 2, 0}}));
    const std::string out = checkOutput("MeshOBJLoader", file);
    EXPECT_NE(out.find("2 'v' lines give fewer than 3 coordinates: the missing ones are 0"), std::string::npos) << out;
}

TEST_F(MeshOBJLoader, BadFilesGiveLocatedErrors) {
    struct Case {
        const char* content;
        const char* where;
        const char* what;
    };
    const Case cases[] = {
        {"v 0 0 0\nv 1 zero 0\n", "bad.obj:2:", "'zero' is not a number"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n", "bad.obj:4:", "the position index must be a whole number"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n# end\n", "bad.obj:4:", "position index 7 is out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/4 2/1 3/1\nvt 0 0\n",
         "bad.obj:4:", "texture coordinate index 4 is out of range"},
        {"v 0 0 0\nf 0 1 1\n", "bad.obj:2:", "not 0"},
        {"v 0 0 0\nv 1 0 0\nf -3 1 2\n", "bad.obj:3:", "goes before the first one"},
        {"v 0 0 0 0 0\n", "bad.obj:1:", "expected 'v x y z'"},
        {"v 0 0 0\nf 1\n", "bad.obj:2:", "a face needs at least 2 vertices"},
        {"v 0 0 0\ncurv 0 1 1 2\n", "bad.obj:2:", "free-form curves and surfaces are not supported"},
        {"v 0 0 0\nbogus 1\n", "bad.obj:2:", "unknown OBJ statement 'bogus'"},
        {"v 1e999 0 0\n", "bad.obj:1:", "is not a number"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.content);
        EXPECT_LOCATED(error("MeshOBJLoader", write("bad.obj", c.content)), c.where, c.what);
    }
}

} // namespace
} // namespace flexgraph
