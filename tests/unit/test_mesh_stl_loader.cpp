// MeshSTLLoader on ASCII and binary STL files the test writes: the same
// two-facet square from both, identical corners merged into points in order
// of first appearance, a degenerate facet dropped with a warning; and the
// located errors of bad files (line numbers for ASCII, byte offsets for binary).

#include <cstring>

#include "support/MeshLoaderScenes.h"

namespace flexgraph {
namespace {

class MeshSTLLoader : public test::MeshFiles {};

const char* const asciiSquare = R"(solid square
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 1 1 0
    endloop
  endfacet
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 1 0
      vertex 0 1 0
    endloop
  endfacet
endsolid square
)";

/// A binary STL of the given facets (3 corners each), little-endian float32.
std::string binaryStl(const std::vector<std::array<Vec3, 3>>& facets, const std::string& header = "binary square") {
    std::string out(80, ' ');
    out.replace(0, header.size(), header);
    const auto put32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i)
            out += static_cast<char>(v >> (8 * i) & 0xff);
    };
    put32(static_cast<std::uint32_t>(facets.size()));
    for (const auto& f : facets) {
        for (int i = 0; i < 3; ++i)
            put32(0); // the facet normal, not read
        for (const Vec3& c : f)
            for (int k = 0; k < 3; ++k) {
                const float v = static_cast<float>(c[k]);
                std::uint32_t bits;
                std::memcpy(&bits, &v, 4);
                put32(bits);
            }
        out += std::string(2, '\0');
    }
    return out;
}

const std::vector<std::array<Vec3, 3>> squareFacets = {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)},
                                                       {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}};

TEST_F(MeshSTLLoader, AsciiAndBinaryGiveTheSameMergedMesh) {
    const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}};
    // A binary file whose header starts with "solid" is still binary: its size matches its facet count.
    for (const auto& [name, content] :
         {std::pair{"ascii.stl", std::string(asciiSquare)}, std::pair{"binary.stl", binaryStl(squareFacets)},
          std::pair{"solid.stl", binaryStl(squareFacets, "solid but binary")}}) {
        SCOPED_TRACE(name);
        auto sim = load("MeshSTLLoader", write(name, content));
        EXPECT_EQ(loader(*sim).d_position.value(), points);
        EXPECT_EQ(loader(*sim).d_triangles.value(), triangles);
        EXPECT_TRUE(loader(*sim).d_normals.value().empty());
    }
}

TEST_F(MeshSTLLoader, ReadsEverySolidOfAnAsciiFile) {
    // Two solids, the second ending with SOFA's "end solid" spelling; their corners merge across solids.
    std::string two = std::string(asciiSquare) + asciiSquare;
    two.replace(two.rfind("endsolid square"), 15, "end solid");
    auto sim = load("MeshSTLLoader", write("two.stl", two));
    EXPECT_EQ(loader(*sim).d_position.value().size(), 4u);
    EXPECT_EQ(loader(*sim).d_triangles.value().size(), 4u);
    EXPECT_LOCATED(error("MeshSTLLoader", write("junk.stl", std::string(asciiSquare) + "junk\n")),
                   "junk.stl:17:", "expected another 'solid' or the end of the file after 'endsolid'");
}

TEST_F(MeshSTLLoader, DropsFacetsWhoseCornersMerge) {
    auto facets = squareFacets;
    facets.push_back({Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)});
    const std::string file = write("degenerate.stl", binaryStl(facets));
    auto sim = load("MeshSTLLoader", file);
    EXPECT_EQ(loader(*sim).d_triangles.value().size(), 2u);
    const std::string out = checkOutput("MeshSTLLoader", file);
    EXPECT_NE(out.find("warning: /root/loader: " + file + ": 1 facets have two identical corners and were dropped"),
              std::string::npos)
        << out;
}

TEST_F(MeshSTLLoader, BadFilesGiveLocatedErrors) {
    std::string cut = asciiSquare;
    cut.resize(cut.find("endloop"));
    std::string badNumber = asciiSquare;
    badNumber.replace(badNumber.find("vertex 1 0 0"), 12, "vertex 1 O 0");
    std::string huge = binaryStl(squareFacets);
    huge[83] = '\x7f'; // declares about 2e9 facets
    std::string nan = binaryStl(squareFacets);
    std::memset(nan.data() + 84 + 12, 0xff, 4);
    EXPECT_LOCATED(error("MeshSTLLoader", write("cut.stl", cut)), "cut.stl:", "expected 'endloop' (end of file)");
    EXPECT_LOCATED(error("MeshSTLLoader", write("number.stl", badNumber)), "number.stl:5:", "'O' is not a number");
    EXPECT_LOCATED(error("MeshSTLLoader", write("huge.stl", huge)), "huge.stl: byte 80:", "facets, which take");
    EXPECT_LOCATED(error("MeshSTLLoader", write("nan.stl", nan)), "nan.stl: byte 96:", "is not finite");
    EXPECT_LOCATED(error("MeshSTLLoader", write("short.stl", "abc")), "short.stl: byte 3:", "not an STL file");
}

} // namespace
} // namespace flexgraph
