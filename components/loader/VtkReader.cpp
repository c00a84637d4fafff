#include "components/loader/VtkReader.h"

#include <fstream>
#include <limits>
#include <stdexcept>

#include "framework/core/Text.h"
#include "framework/io/InputFile.h"

namespace flexgraph {

namespace {

/// Whitespace-separated tokens of a file, with the line each one is on.
class Tokens {
public:
    explicit Tokens(std::string file)
        : file_(regularFile(std::move(file)))
        , in_(file_) {
        if (!in_)
            throw std::runtime_error(file_ + ": cannot open the mesh file");
    }

    /// The next line, whole (the header's title and format lines).
    std::string line(const std::string& what) {
        std::string l;
        if (!std::getline(in_, l))
            fail("unexpected end of file: expected " + what);
        ++lineNumber_;
        if (!l.empty() && l.back() == '\r')
            l.pop_back();
        return l;
    }
    /// The next token, or "" at the end of the file.
    std::string next() {
        while (index_ >= fields_.size()) {
            if (!std::getline(in_, text_))
                return {};
            ++lineNumber_;
            fields_ = text::tokens(text_);
            index_ = 0;
        }
        return std::string(fields_[index_++]);
    }
    std::string expect(const std::string& what) {
        std::string t = next();
        if (t.empty())
            fail("unexpected end of file: expected " + what);
        return t;
    }
    double number() {
        const std::string t = expect("a number");
        const auto v = text::parseDouble(t);
        if (!v)
            fail("'" + t + "' is not a number");
        return *v;
    }
    long integer(long lo, long hi) {
        const std::string t = expect("an integer");
        const auto v = text::parseInteger(t, lo, hi);
        if (!v)
            fail("'" + t + "' is not an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        return static_cast<long>(*v);
    }
    int lineNumber() const { return lineNumber_; }
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(file_ + ":" + std::to_string(lineNumber_) + ": " + what);
    }

private:
    /// Checked before in_ opens it: opening a FIFO blocks.
    static std::string regularFile(std::string file) {
        requireRegularFile(file, "mesh file");
        return file;
    }

    std::string file_;
    std::ifstream in_;
    std::string text_;
    std::vector<std::string_view> fields_;
    std::size_t index_ = 0;
    int lineNumber_ = 0;
};

constexpr long maxCount = 100'000'000L;

void readHeader(Tokens& in) {
    if (!in.line("the '# vtk DataFile' header").starts_with("# vtk DataFile"))
        in.fail("not a legacy VTK file (the first line must start with '# vtk DataFile')");
    in.line("a title");
    const std::string format = std::string(text::trim(in.line("ASCII or BINARY")));
    if (format != "ASCII")
        in.fail("only ASCII legacy VTK files are supported, this one is '" + format + "'");
    if (in.expect("DATASET") != "DATASET" || in.expect("UNSTRUCTURED_GRID") != "UNSTRUCTURED_GRID")
        in.fail("expected 'DATASET UNSTRUCTURED_GRID'");
}

void readPoints(Tokens& in, LoadedMesh& mesh) {
    if (in.expect("POINTS") != "POINTS")
        in.fail("expected POINTS");
    const long n = in.integer(0, maxCount);
    in.expect("the point data type");
    // Points (and cells below) grow as they are read: the header's count is not allocated up front.
    for (long i = 0; i < n; ++i) {
        Vec3 p;
        for (int k = 0; k < 3; ++k) // one at a time: argument order is unspecified
            p[k] = in.number();
        mesh.points.push_back(p);
    }
}

/// The vertex count of a supported cell type; 0 for vertices (skipped).
int verticesOf(long type, Tokens& in) {
    switch (type) {
    case 1:
        return 0;
    case 3:
        return 2;
    case 5:
        return 3;
    case 9:
        return 4;
    case 10:
        return 4;
    case 12:
        return 8;
    default:
        in.fail("cell type " + std::to_string(type) +
                " is not supported (1 vertex, 3 line, 5 triangle, 9 quad, 10 tetrahedron, 12 hexahedron are)");
    }
}

/// The point count at the start of cell `c`'s line, 1 to 64.
std::size_t cellSize(Tokens& in, std::size_t c) {
    const std::string t = in.expect("the point count of cell " + std::to_string(c));
    const auto v = text::parseInteger(t, 0, std::numeric_limits<std::int64_t>::max());
    if (!v)
        in.fail("cell " + std::to_string(c) + ": its point count " + text::quoted(t) + " is not a whole number");
    if (*v == 0)
        in.fail("cell " + std::to_string(c) + " lists no points (its point count is 0)");
    if (*v > 64)
        in.fail("cell " + std::to_string(c) + " lists " + std::to_string(*v) + " points; a cell has at most 64");
    return static_cast<std::size_t>(*v);
}

/// A point index of cell `c`, checked against the POINTS read before.
Index pointIndex(Tokens& in, std::size_t c, long points) {
    const std::string t = in.expect("a point index of cell " + std::to_string(c));
    const auto v = text::parseInteger(t, 0, std::numeric_limits<std::int64_t>::max());
    if (!v)
        in.fail("cell " + std::to_string(c) + ": point index " + text::quoted(t) + " is not a whole number >= 0");
    if (points == 0)
        in.fail("cell " + std::to_string(c) + " refers to point " + std::to_string(*v) +
                " but the file has no points (POINTS 0)");
    if (*v >= points)
        in.fail("cell " + std::to_string(c) + " refers to point " + std::to_string(*v) + " but the file has " +
                std::to_string(points) + " points (0 to " + std::to_string(points - 1) + ")");
    return static_cast<Index>(*v);
}

void readCells(Tokens& in, LoadedMesh& mesh) {
    if (in.expect("CELLS") != "CELLS")
        in.fail("expected CELLS");
    const long n = in.integer(0, maxCount);
    in.integer(0, 10 * maxCount); // the total size, implied by the cells
    const long points = static_cast<long>(mesh.points.size());
    std::vector<std::vector<Index>> cells;
    std::vector<int> lines;
    for (std::size_t c = 0; c < static_cast<std::size_t>(n); ++c) {
        cells.emplace_back(cellSize(in, c));
        lines.push_back(in.lineNumber());
        for (Index& v : cells.back())
            v = pointIndex(in, c, points);
    }
    if (in.expect("CELL_TYPES") != "CELL_TYPES" || in.integer(0, maxCount) != n)
        in.fail("expected CELL_TYPES with one type per cell");
    for (std::size_t c = 0; c < cells.size(); ++c) {
        const long type = in.integer(0, 100);
        const int count = verticesOf(type, in);
        const auto& v = cells[c];
        if (count > 0 && static_cast<int>(v.size()) != count)
            in.fail("cell " + std::to_string(c) + " of type " + std::to_string(type) + " has " +
                    std::to_string(v.size()) + " vertices, not " + std::to_string(count));
        switch (type) {
        case 3:
            mesh.edges.push_back({v[0], v[1]});
            break;
        case 5:
            mesh.triangles.push_back({v[0], v[1], v[2]});
            break;
        case 9:
            mesh.quads.push_back({v[0], v[1], v[2], v[3]});
            break;
        case 10:
            mesh.tetrahedra.push_back({v[0], v[1], v[2], v[3]});
            mesh.tetrahedronLines.push_back(lines[c]);
            break;
        case 12:
            mesh.hexahedra.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]});
            break;
        default:
            break; // vertices
        }
    }
}

} // namespace

LoadedMesh readLegacyVtk(const std::string& file) {
    Tokens in(file);
    LoadedMesh mesh;
    readHeader(in);
    readPoints(in, mesh);
    readCells(in, mesh);
    return mesh;
}

} // namespace flexgraph
