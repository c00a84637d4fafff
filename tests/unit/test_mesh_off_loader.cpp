// MeshOffLoader on OFF files the test writes: points, triangles, quads,
// comments and face colours; and the located errors of bad files.

#include "support/MeshLoaderScenes.h"

namespace flexgraph {
namespace {

class MeshOffLoader : public test::MeshFiles {};

const char* const square = "OFF\n# a quad and a triangle\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n"
                           "4 0 1 2 3\n3 1 4 2 255 0 0\n";

TEST_F(MeshOffLoader, ReadsTrianglesAndQuads) {
    auto sim = load("MeshOffLoader", write("square.off", square));
    EXPECT_EQ(loader(*sim).d_position.value().size(), 5u);
    EXPECT_EQ(loader(*sim).d_quads.value(), (std::vector<Quad>{{0, 1, 2, 3}}));
    EXPECT_EQ(loader(*sim).d_triangles.value(), (std::vector<Triangle>{{1, 4, 2}}));
}

TEST_F(MeshOffLoader, BadFilesGiveLocatedErrors) {
    const auto replaced = [](std::string s, const std::string& from, const std::string& to) {
        return s.replace(s.find(from), from.size(), to);
    };
    EXPECT_LOCATED(error("MeshOffLoader", write("a.off", replaced(square, "OFF", "COFF"))),
                   "a.off:1:", "the first line must be 'OFF'");
    EXPECT_LOCATED(error("MeshOffLoader", write("b.off", replaced(square, "3 1 4 2", "3 1 5 2"))),
                   "b.off:10:", "vertex index '5' is not a whole number in [0, 4]");
    EXPECT_LOCATED(error("MeshOffLoader", write("c.off", replaced(square, "4 0 1 2 3", "5 0 1 2 3 4"))),
                   "c.off:9:", "the vertex count of a face (triangles and quads are read) '5'");
    EXPECT_LOCATED(error("MeshOffLoader", write("d.off", replaced(square, "5 2 0", "5 3 0"))),
                   "d.off:", "unexpected end of file: expected face 2");
    EXPECT_LOCATED(error("MeshOffLoader", write("e.off", replaced(square, "1 1 0", "1 1 z"))),
                   "e.off:6:", "'z' is not a number");
}

} // namespace
} // namespace flexgraph
