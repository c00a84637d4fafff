#include "components/loader/StlReader.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>

#include "components/loader/TextLines.h"
#include "framework/core/Text.h"
#include "framework/io/InputFile.h"

namespace flexgraph {

namespace {

/// Numbers corners into points, merging identical coordinates, and keeps the non-degenerate facets.
class CornerMerger {
public:
    explicit CornerMerger(LoadedMesh& mesh)
        : mesh_(mesh) {}

    void facet(const std::array<Vec3, 3>& corners) {
        Triangle t;
        for (std::size_t k = 0; k < 3; ++k) {
            const auto [it, added] = index_.emplace(key(corners[k]), static_cast<Index>(mesh_.points.size()));
            if (added)
                mesh_.points.push_back(corners[k]);
            t[k] = it->second;
        }
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            ++degenerate_;
        else
            mesh_.triangles.push_back(t);
    }
    void finish() {
        if (degenerate_ > 0)
            mesh_.warnings.push_back(std::to_string(degenerate_) +
                                     " facets have two identical corners and were dropped, as SOFA drops them");
    }

private:
    static std::array<double, 3> key(const Vec3& p) { return {p.x(), p.y(), p.z()}; }
    LoadedMesh& mesh_;
    std::map<std::array<double, 3>, Index> index_;
    std::size_t degenerate_ = 0;
};

/// "keyword" then the rest of the words, on one line.
void expectWords(TextLines& in, std::initializer_list<const char*> words, const std::string& form) {
    while (in.next() && in.words().empty()) {
    }
    const auto& w = in.words();
    std::size_t i = 0;
    for (const char* word : words) {
        if (i >= w.size() || w[i] != word)
            in.fail("expected '" + form + "'" +
                    (w.empty() ? std::string(" (end of file)") : ", got " + text::quoted(in.line())));
        ++i;
    }
}

Vec3 numbers3(TextLines& in, std::size_t first, const std::string& form) {
    const auto& w = in.words();
    if (w.size() != first + 3)
        in.fail("expected '" + form + "'");
    return {in.number(w[first]), in.number(w[first + 1]), in.number(w[first + 2])};
}

/// After an endsolid: true when another "solid" follows, false at the end of the file; anything else is an error.
bool nextSolid(TextLines& in) {
    while (in.next())
        if (!in.words().empty()) {
            if (in.words()[0] == "solid")
                return true;
            in.fail("expected another 'solid' or the end of the file after 'endsolid', got " + text::quoted(in.line()));
        }
    return false;
}

LoadedMesh readAscii(const std::string& file) {
    TextLines in(file);
    LoadedMesh mesh;
    CornerMerger merger(mesh);
    expectWords(in, {"solid"}, "solid NAME");
    while (true) {
        while (in.next() && in.words().empty()) {
        }
        const auto& w = in.words();
        if (w.empty())
            in.fail("unexpected end of file: expected 'facet normal' or 'endsolid'");
        if (w[0] == "endsolid" || w[0] == "end") { // SOFA's reader ends at "end" too ("end solid")
            if (!nextSolid(in))
                break;
            continue;
        }
        if (w.size() < 2 || w[0] != "facet" || w[1] != "normal")
            in.fail("expected 'facet normal nx ny nz' or 'endsolid', got " + text::quoted(in.line()));
        numbers3(in, 2, "facet normal nx ny nz");
        expectWords(in, {"outer", "loop"}, "outer loop");
        std::array<Vec3, 3> corners;
        for (Vec3& c : corners) {
            expectWords(in, {"vertex"}, "vertex x y z");
            c = numbers3(in, 1, "vertex x y z");
        }
        expectWords(in, {"endloop"}, "endloop");
        expectWords(in, {"endfacet"}, "endfacet");
        merger.facet(corners);
    }
    merger.finish();
    return mesh;
}

[[noreturn]] void failAtByte(const std::string& file, std::uint64_t byte, const std::string& what) {
    throw std::runtime_error(file + ": byte " + std::to_string(byte) + ": " + what);
}

float littleEndianFloat(const unsigned char* p) {
    const std::uint32_t bits =
        std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
    return std::bit_cast<float>(bits);
}

LoadedMesh readBinary(const std::string& file, std::ifstream& in, std::uint32_t facets) {
    LoadedMesh mesh;
    CornerMerger merger(mesh);
    in.seekg(84);
    unsigned char record[50];
    for (std::uint32_t f = 0; f < facets; ++f) {
        const std::uint64_t at = 84 + 50ull * f;
        if (!in.read(reinterpret_cast<char*>(record), sizeof record))
            failAtByte(file, at, "facet " + std::to_string(f) + " is cut short");
        std::array<Vec3, 3> corners;
        for (std::size_t k = 0; k < 3; ++k)
            for (std::size_t c = 0; c < 3; ++c) {
                const float v = littleEndianFloat(record + 12 + 12 * k + 4 * c);
                if (!std::isfinite(v))
                    failAtByte(file, at + 12 + 12 * k + 4 * c,
                               "facet " + std::to_string(f) + ": corner " + std::to_string(k) + " is not finite");
                corners[k][static_cast<Eigen::Index>(c)] = v;
            }
        merger.facet(corners);
    }
    merger.finish();
    return mesh;
}

/// Text that begins as ASCII STL does: "solid", and "facet" or "endsolid" soon after.
bool looksAscii(const std::string& head) {
    std::size_t start = head.find_first_not_of(" \t\r\n");
    if (start == std::string::npos || head.compare(start, 5, "solid") != 0)
        return false;
    return head.find("facet") != std::string::npos || head.find("endsolid") != std::string::npos;
}

} // namespace

LoadedMesh readStl(const std::string& file) {
    const std::uintmax_t size = requireRegularFile(file, "mesh file");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw std::runtime_error(file + ": cannot open the mesh file");
    std::string head(512, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    if (looksAscii(head))
        return readAscii(file);
    if (size < 84)
        failAtByte(file, size,
                   "not an STL file: too short for a binary STL header (84 bytes) and not ASCII STL "
                   "(which starts with 'solid')");
    const auto* b = reinterpret_cast<const unsigned char*>(head.data() + 80);
    const std::uint32_t facets =
        std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
    // The size check bounds what is read (and allocated) by the file's size.
    if (84 + 50ull * facets != size)
        failAtByte(file, 80,
                   "binary STL declares " + std::to_string(facets) + " facets, which take " +
                       std::to_string(84 + 50ull * facets) + " bytes, but the file has " + std::to_string(size) +
                       " (and it is not ASCII STL, which starts with 'solid')");
    in.clear();
    return readBinary(file, in, facets);
}

} // namespace flexgraph
