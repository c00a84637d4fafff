// MeshVTKLoader on VTK files the test writes: the same two tetrahedra and
// triangle as XML UnstructuredGrid in every DataArray encoding (ascii,
// base64 with UInt32 and UInt64 headers, appended raw, zlib-compressed) and
// byte order, as PolyData, and as a binary legacy file; and the located
// errors of bad files (bad base64, bad zlib stream, counts that disagree,
// indices out of range, huge declared sizes, truncation).

#include <bit>
#include <cstring>
#include <zlib.h>

#include "support/MeshLoaderScenes.h"

namespace flexgraph {
namespace {

class MeshVTKFormats : public test::MeshFiles {};

const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
const std::vector<std::int64_t> connectivity = {0, 1, 2, 3, 1, 2, 3, 4, 0, 1, 2};
const std::vector<std::int64_t> offsets = {4, 8, 11};
const std::vector<std::int64_t> types = {10, 10, 5};

struct Encoding {
    std::string format = "ascii"; ///< ascii, binary or appended
    bool header64 = false, bigEndian = false, compressed = false;
    std::size_t blockSize = 0;   ///< compressed blocks' size; 0: one block
    bool appendedBase64 = false; ///< AppendedData encoding="base64" (else raw)
};

std::string bytesOf(std::uint64_t v, std::size_t width, bool bigEndian) {
    std::string out(width, '\0');
    for (std::size_t i = 0; i < width; ++i)
        out[bigEndian ? width - 1 - i : i] = static_cast<char>(v >> (8 * i) & 0xff);
    return out;
}

std::string base64(const std::string& bytes) {
    const char* chars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t triple = 0;
        for (std::size_t k = 0; k < 3; ++k)
            triple = triple << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k)
            out += k <= n ? chars[triple >> (18 - 6 * k) & 63] : '=';
    }
    return out;
}

/// VTK's header and data: the byte count, or one zlib block's sizes, then the (compressed) bytes.
std::string withHeader(const std::string& data, const Encoding& e) {
    const std::size_t w = e.header64 ? 8 : 4;
    if (!e.compressed)
        return bytesOf(data.size(), w, e.bigEndian) + data;
    const std::size_t block = e.blockSize != 0 ? e.blockSize : data.size();
    std::string sizes, blocks;
    std::size_t count = 0;
    for (std::size_t at = 0; at < data.size(); at += block, ++count) {
        const std::size_t n = std::min(block, data.size() - at);
        uLongf packedSize = compressBound(n);
        std::string packed(packedSize, '\0');
        compress(reinterpret_cast<Bytef*>(packed.data()), &packedSize, reinterpret_cast<const Bytef*>(data.data() + at),
                 n);
        packed.resize(packedSize);
        sizes += bytesOf(packed.size(), w, e.bigEndian);
        blocks += packed;
    }
    const std::size_t last = data.size() - (count - 1) * block;
    return bytesOf(count, w, e.bigEndian) + bytesOf(block, w, e.bigEndian) + bytesOf(last, w, e.bigEndian) + sizes +
           blocks;
}

/// Writes DataArrays in one encoding, collecting the appended bytes.
class ArrayWriter {
public:
    explicit ArrayWriter(Encoding e)
        : e_(std::move(e)) {}

    std::string doubles(const std::vector<double>& v, const std::string& attributes) {
        std::string ascii, bytes;
        for (double x : v) {
            ascii += text::formatDouble(x) + " ";
            bytes += bytesOf(std::bit_cast<std::uint64_t>(x), 8, e_.bigEndian);
        }
        return array("Float64", attributes, ascii, bytes);
    }
    std::string integers(const std::vector<std::int64_t>& v, const std::string& type, std::size_t width,
                         const std::string& attributes) {
        std::string ascii, bytes;
        for (std::int64_t x : v) {
            ascii += std::to_string(x) + " ";
            bytes += bytesOf(static_cast<std::uint64_t>(x), width, e_.bigEndian);
        }
        return array(type, attributes, ascii, bytes);
    }
    const std::string& appended() const { return appended_; }

private:
    std::string array(const std::string& type, const std::string& attributes, const std::string& ascii,
                      const std::string& bytes) {
        std::string open = "<DataArray type=\"" + type + "\" " + attributes + " format=\"" + e_.format + "\"";
        if (e_.format == "ascii")
            return open + ">\n" + ascii + "\n</DataArray>\n";
        if (e_.format == "binary")
            return open + ">\n" + base64(withHeader(bytes, e_)) + "\n</DataArray>\n";
        open += " offset=\"" + std::to_string(appended_.size()) + "\"/>\n";
        appended_ += e_.appendedBase64 ? base64(withHeader(bytes, e_)) : withHeader(bytes, e_);
        return open;
    }
    Encoding e_;
    std::string appended_;
};

std::string unstructuredGrid(const Encoding& e) {
    ArrayWriter w(e);
    std::vector<double> xyz, normals;
    for (const Vec3& p : points)
        for (int k = 0; k < 3; ++k) {
            xyz.push_back(p[k]);
            normals.push_back(k == 2 ? 1.0 : 0.0);
        }
    std::string body = "<Piece NumberOfPoints=\"5\" NumberOfCells=\"3\">\n<PointData Normals=\"n\">\n" +
                       w.doubles(normals, "Name=\"n\" NumberOfComponents=\"3\"") + "</PointData>\n<Points>\n" +
                       w.doubles(xyz, "NumberOfComponents=\"3\"") + "</Points>\n<Cells>\n" +
                       w.integers(connectivity, "Int64", 8, "Name=\"connectivity\"") +
                       w.integers(offsets, "Int32", 4, "Name=\"offsets\"") +
                       w.integers(types, "UInt8", 1, "Name=\"types\"") + "</Cells>\n</Piece>\n";
    std::string root = std::string("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"") +
                       (e.bigEndian ? "BigEndian" : "LittleEndian") + "\" header_type=\"" +
                       (e.header64 ? "UInt64" : "UInt32") + "\"" +
                       (e.compressed ? " compressor=\"vtkZLibDataCompressor\"" : "") + ">\n";
    std::string file = "<?xml version=\"1.0\"?>\n" + root + "<UnstructuredGrid>\n" + body + "</UnstructuredGrid>\n";
    if (e.format == "appended")
        file += std::string("<AppendedData encoding=\"") + (e.appendedBase64 ? "base64" : "raw") + "\">\n_" +
                w.appended() + "\n</AppendedData>\n";
    return file + "</VTKFile>\n";
}

void expectTwoTetsAndATriangle(const MeshLoader& l) {
    EXPECT_EQ(l.d_position.value(), points);
    EXPECT_EQ(l.d_tetrahedra.value(), (std::vector<Tetrahedron>{{0, 1, 2, 3}, {1, 2, 3, 4}}));
    EXPECT_EQ(l.d_triangles.value(), (std::vector<Triangle>{{0, 1, 2}}));
}

TEST_F(MeshVTKFormats, EveryXmlEncodingGivesTheSameMesh) {
    const std::vector<Encoding> encodings = {
        {"ascii"},
        {"binary"},
        {"binary", true, true},
        {"binary", false, false, true},
        {"binary", true, true, true},
        {"appended"},
        {"appended", true, false, true},
        {"appended", false, true, false},
        {"binary", false, false, true, 16},         // several zlib blocks, the last one partial
        {"appended", true, true, true, 24},         // the same, appended, big-endian, UInt64 headers
        {"appended", false, false, false, 0, true}, // appended base64
        {"appended", false, false, true, 16, true},
    };
    for (const Encoding& e : encodings) {
        SCOPED_TRACE(e.format + (e.header64 ? " UInt64" : " UInt32") + (e.bigEndian ? " big-endian" : "") +
                     (e.compressed ? " zlib blocks of " + std::to_string(e.blockSize) : "") +
                     (e.appendedBase64 ? " base64" : ""));
        auto sim = load("MeshVTKLoader", write("grid.vtu", unstructuredGrid(e)));
        expectTwoTetsAndATriangle(loader(*sim));
        EXPECT_EQ(loader(*sim).d_normals.value(), std::vector<Vec3>(5, Vec3(0, 0, 1)));
    }
}

TEST_F(MeshVTKFormats, PolyDataPolygonsAndLines) {
    const std::string file = R"(<VTKFile type="PolyData" byte_order="LittleEndian">
<PolyData><Piece NumberOfPoints="5" NumberOfPolys="2" NumberOfLines="1">
<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 1 1 0 0 1 0 2 0 0</DataArray></Points>
<Lines><DataArray type="Int32" Name="connectivity" format="ascii">0 4 2</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">3</DataArray></Lines>
<Polys><DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3 1 4 2</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">4 7</DataArray></Polys>
</Piece></PolyData></VTKFile>
)";
    auto sim = load("MeshVTKLoader", write("surface.vtp", file));
    EXPECT_EQ(loader(*sim).d_quads.value(), (std::vector<Quad>{{0, 1, 2, 3}}));
    EXPECT_EQ(loader(*sim).d_triangles.value(), (std::vector<Triangle>{{1, 4, 2}}));
    EXPECT_EQ(loader(*sim).d_edges.value(), (std::vector<Edge>{{0, 4}, {4, 2}}));
}

/// The legacy binary file: big-endian float points and int32 cell lists.
std::string legacyBinary(const std::string& dataset) {
    std::string f = "# vtk DataFile Version 3.0\ntwo tets\nBINARY\nDATASET " + dataset + "\nPOINTS 5 float\n";
    for (const Vec3& p : points)
        for (int k = 0; k < 3; ++k)
            f += bytesOf(std::bit_cast<std::uint32_t>(static_cast<float>(p[k])), 4, true);
    const auto ints = [&](const std::vector<std::int64_t>& v) {
        for (std::int64_t x : v)
            f += bytesOf(static_cast<std::uint64_t>(x), 4, true);
        f += "\n";
    };
    if (dataset == "UNSTRUCTURED_GRID") {
        f += "\nCELLS 3 14\n";
        ints({4, 0, 1, 2, 3, 4, 1, 2, 3, 4, 3, 0, 1, 2});
        f += "CELL_TYPES 3\n";
        ints(types);
    } else {
        f += "\nPOLYGONS 1 4\n";
        ints({3, 0, 1, 2});
    }
    return f;
}

TEST_F(MeshVTKFormats, BinaryLegacyFiles) {
    auto grid = load("MeshVTKLoader", write("grid.vtk", legacyBinary("UNSTRUCTURED_GRID")));
    expectTwoTetsAndATriangle(loader(*grid));
    auto surface = load("MeshVTKLoader", write("surface.vtk", legacyBinary("POLYDATA")));
    EXPECT_EQ(loader(*surface).d_triangles.value(), (std::vector<Triangle>{{0, 1, 2}}));
}

TEST_F(MeshVTKFormats, AsciiLegacyPolyDataStripsPolygonsAndPolylines) {
    const std::string file = "# vtk DataFile Version 3.0\nsurface\nASCII\nDATASET POLYDATA\nPOINTS 6 float\n"
                             "0 0 0 1 0 0 0 1 0 1 1 0 0 2 0 1 2 0\nVERTICES 1 2\n1 5\nLINES 1 4\n3 0 1 3\n"
                             "POLYGONS 1 6\n5 0 1 3 5 4\nTRIANGLE_STRIPS 1 5\n4 0 1 2 3\nPOINT_DATA 6\n";
    auto sim = load("MeshVTKLoader", write("surface.vtk", file));
    const MeshLoader& l = loader(*sim);
    EXPECT_EQ(l.d_edges.value(), (std::vector<Edge>{{0, 1}, {1, 3}}));
    // The pentagon's fan, then the strip's two triangles, the second one reversed to face the same way.
    EXPECT_EQ(l.d_triangles.value(), (std::vector<Triangle>{{0, 1, 3}, {0, 3, 5}, {0, 5, 4}, {0, 1, 2}, {2, 1, 3}}));
}

TEST_F(MeshVTKFormats, BadFilesGiveLocatedErrors) {
    const auto replaced = [](std::string s, const std::string& from, const std::string& to) {
        return s.replace(s.find(from), from.size(), to);
    };
    const std::string ascii = unstructuredGrid({"ascii"});
    const std::string binary = unstructuredGrid({"binary"});
    const std::string zipped = unstructuredGrid({"binary", false, false, true});
    const std::string appended = unstructuredGrid({"appended"});
    // The compressed points' first data character (after the 16-byte header's 24 characters), changed.
    std::string badZlib = zipped;
    const std::size_t points =
        badZlib.find('>', badZlib.find("NumberOfComponents=\"3\" format", badZlib.find("<Points>")));
    badZlib[points + 2 + 24] = badZlib[points + 2 + 24] == 'A' ? 'B' : 'A';
    const struct {
        std::string name, content, where, what;
    } cases[] = {
        {"number.vtu", replaced(ascii, "0 1 2 3 1", "0 1 x 3 1"), "number.vtu:", "'x' is not a whole number"},
        {"index.vtu", replaced(ascii, "0 1 2 3 1", "0 1 2 9 1"), "index.vtu:", "cell 0 refers to point 9"},
        {"count.vtu", replaced(ascii, "NumberOfPoints=\"5\"", "NumberOfPoints=\"6\""),
         "count.vtu:", "but NumberOfPoints is 6"},
        {"offsets.vtu", replaced(ascii, "NumberOfCells=\"3\"", "NumberOfCells=\"4\""),
         "offsets.vtu:", "types lists 3 cells, but the piece has 4"},
        {"base64.vtu",
         replaced(binary, "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">\n",
                  "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">\n*"),
         "base64.vtu:", "bad base64"},
        {"zlib.vtu", badZlib, "zlib.vtu:", "is not a valid zlib stream"},
        {"huge.vtu", replaced(appended, "offset=\"0\"", "offset=\"99999999\""),
         "huge.vtu:", "is past the end of the appended data"},
        {"truncated.vtu", ascii.substr(0, ascii.size() / 2), "truncated.vtu:", "not valid XML"},
        {"legacy.vtk", replaced(legacyBinary("UNSTRUCTURED_GRID"), "POINTS 5", "POINTS 99999999"),
         "legacy.vtk:", "more than the"},
        {"cells.vtk", replaced(legacyBinary("UNSTRUCTURED_GRID"), "CELLS 3 14", "CELLS 3 13"), "cells.vtk: byte",
         "expected a point index of cell 2"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        EXPECT_LOCATED(error("MeshVTKLoader", write(c.name, c.content)), c.where, c.what);
    }
}

TEST_F(MeshVTKFormats, HugeDeclaredSizesAreRefusedBeforeAllocating) {
    const auto file = [](const std::string& header, const std::string& compressor) {
        return "<VTKFile type=\"UnstructuredGrid\" byte_order=\"LittleEndian\"" + compressor +
               ">\n<UnstructuredGrid><Piece NumberOfPoints=\"1\" NumberOfCells=\"0\">\n<Points>\n"
               "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">" +
               base64(header + std::string(24, '\0')) +
               "</DataArray>\n</Points></Piece></UnstructuredGrid></VTKFile>\n";
    };
    const struct {
        std::string name, content, what;
    } cases[] = {
        {"bytes.vtu", file(bytesOf(0xfffffff0u, 4, false), ""), "4294967280 bytes declared, but only"},
        {"blocks.vtu",
         file(bytesOf(0xfffffff0u, 4, false) + bytesOf(16, 4, false) + bytesOf(16, 4, false),
              " compressor=\"vtkZLibDataCompressor\""),
         "declares 4294967280 compressed blocks"},
        {"bomb.vtu",
         file(bytesOf(1, 4, false) + bytesOf(0xfffffff0u, 4, false) + bytesOf(0xfffffff0u, 4, false) +
                  bytesOf(8, 4, false),
              " compressor=\"vtkZLibDataCompressor\""),
         "more than zlib can compress"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        EXPECT_LOCATED(error("MeshVTKLoader", write(c.name, c.content)), c.name + ":", c.what);
    }
}

} // namespace
} // namespace flexgraph
