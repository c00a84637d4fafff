// MeshGmshLoader on Gmsh's legacy format 1 ($NOD, $ELM), with node tags
// starting at 0, and SOFA's createSubelements (on by default for Gmsh, as
// in SOFA): the boundary triangles of the tetrahedra and their edges.

#include "support/MeshLoaderScenes.h"

namespace flexgraph {
namespace {

class MeshGmshLegacy : public test::MeshFiles {};

/// One tetrahedron and one of its faces, nodes tagged 0..3.
const char* const legacy = R"($NOD
4
0 0 0 0
1 1 0 0
2 0 1 0
3 0 0 1
$ENDNOD
$ELM
2
1 4 1 1 4 0 1 2 3
2 2 1 1 3 0 2 1
$ENDELM
)";

TEST_F(MeshGmshLegacy, ReadsVersion1WithTagsFromZero) {
    auto sim = load("MeshGmshLoader", write("tet.msh", legacy), R"(createSubelements="false")");
    const MeshLoader& l = loader(*sim);
    EXPECT_EQ(l.d_position.value(), (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
    EXPECT_EQ(l.d_tetrahedra.value(), (std::vector<Tetrahedron>{{0, 1, 2, 3}}));
    EXPECT_EQ(l.d_triangles.value(), (std::vector<Triangle>{{0, 2, 1}}));
    EXPECT_TRUE(l.d_edges.value().empty());
}

TEST_F(MeshGmshLegacy, CreatesSubelementsByDefault) {
    auto sim = load("MeshGmshLoader", write("tet.msh", legacy));
    const MeshLoader& l = loader(*sim);
    // The file's face (0 2 1) is SOFA's first face of the tetrahedron: not repeated.
    EXPECT_EQ(l.d_triangles.value(), (std::vector<Triangle>{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}));
    EXPECT_EQ(l.d_edges.value(), (std::vector<Edge>{{2, 1}, {1, 0}, {0, 2}, {1, 3}, {3, 0}, {3, 2}}));
}

TEST_F(MeshGmshLegacy, BadFilesGiveLocatedErrors) {
    std::string cut = legacy;
    cut.resize(cut.find("3 0 0 1"));
    std::string count = legacy;
    count.replace(count.find("1 4 1 1 4"), 9, "1 4 1 1 3");
    std::string unknown = legacy;
    unknown.replace(unknown.find("0 2 1\n"), 5, "0 2 9");
    std::string huge = legacy;
    huge.replace(huge.find("$NOD\n4"), 6, "$NOD\n900000000");
    EXPECT_LOCATED(error("MeshGmshLoader", write("cut.msh", cut)), "cut.msh:5:", "unexpected end of file in $NOD");
    EXPECT_LOCATED(error("MeshGmshLoader", write("count.msh", count)),
                   "count.msh:10:", "element of type 4 lists 3 nodes; this type has 4");
    EXPECT_LOCATED(error("MeshGmshLoader", write("unknown.msh", unknown)),
                   "unknown.msh:11:", "refers to node 9, which $Nodes does not define");
    // The count is not allocated up front: the reader runs into $ENDNOD where it wanted node 5.
    EXPECT_LOCATED(error("MeshGmshLoader", write("huge.msh", huge)), "huge.msh:7:", "expected 'tag x y z'");
}

} // namespace
} // namespace flexgraph
