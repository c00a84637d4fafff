// MeshTrianLoader on .trian files the test writes: points, triangles, the
// border edges and triangles SOFA's loader lists; and the located errors of
// bad files.

#include "support/MeshLoaderScenes.h"

namespace flexgraph {
namespace {

class MeshTrianLoader : public test::MeshFiles {};

/// Two triangles sharing the edge (1 2).
const char* const square = "4\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n2\n0 1 2 1 -1 -1\n1 3 2 -1 0 -1\n";

TEST_F(MeshTrianLoader, ReadsTrianglesAndTheirBorder) {
    auto sim = load("MeshTrianLoader", write("square.trian", square));
    const MeshLoader& l = loader(*sim);
    EXPECT_EQ(l.d_position.value().size(), 4u);
    EXPECT_EQ(l.d_triangles.value(), (std::vector<Triangle>{{0, 1, 2}, {1, 3, 2}}));
    const auto& border = dynamic_cast<const Data<std::vector<Edge>>&>(*l.findField("edgesOnBorder")).value();
    EXPECT_EQ(border, (std::vector<Edge>{{2, 0}, {0, 1}, {3, 2}, {1, 3}}));
    const auto& triangles =
        dynamic_cast<const Data<std::vector<Index>>&>(*l.findField("trianglesOnBorderList")).value();
    EXPECT_EQ(triangles, (std::vector<Index>{0, 1}));
}

TEST_F(MeshTrianLoader, BadFilesGiveLocatedErrors) {
    const auto replaced = [](std::string s, const std::string& from, const std::string& to) {
        return s.replace(s.find(from), from.size(), to);
    };
    EXPECT_LOCATED(error("MeshTrianLoader", write("a.trian", replaced(square, "1 3 2 -1", "1 4 2 -1"))),
                   "a.trian:8:", "point index '4' is not a whole number in [0, 3]");
    EXPECT_LOCATED(error("MeshTrianLoader", write("b.trian", replaced(square, "1 -1 -1", "2 -1 -1"))),
                   "b.trian:7:", "neighbour triangle '2'");
    EXPECT_LOCATED(error("MeshTrianLoader", write("c.trian", replaced(square, "2\n0 1 2", "3\n0 1 2"))),
                   "c.trian:", "unexpected end of file");
    EXPECT_LOCATED(error("MeshTrianLoader", write("d.trian", replaced(square, "1 1 0", "1 one 0"))),
                   "d.trian:5:", "'one' is not a number");
    EXPECT_LOCATED(error("MeshTrianLoader", write("e.trian", std::string(square) + "7\n")),
                   "e.trian:9:", "unexpected text after the 2 triangles");
    const std::string why = error("MeshTrianLoader", write("f.trian", square), R"(trian2="true")");
    EXPECT_NE(why.find("the trian2 variant is not supported"), std::string::npos) << why;
}

} // namespace
} // namespace flexgraph
