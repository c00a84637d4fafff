#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "components/loader/VtkCells.h"
#include "components/loader/VtkReader.h"
#include "framework/core/Text.h"
#include "framework/io/InputFile.h"

namespace flexgraph {

namespace {

/// Whitespace-separated tokens of a file, with the line each one is on, and
/// the raw big-endian sections of BINARY files (located by byte offset).
class Tokens {
public:
    explicit Tokens(std::string file)
        : file_(std::move(file))
        , size_(requireRegularFile(file_, "mesh file"))
        , in_(file_, std::ios::binary) {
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
    /// `count` big-endian values of `width` bytes, starting on the line after the current one.
    std::string raw(std::size_t count, std::size_t width, const std::string& what) {
        if (index_ < fields_.size())
            fail("binary data of " + what + " must start on the line after its header, not after " +
                 text::quoted(fields_[index_]));
        binary_ = true;
        start_ = static_cast<std::uint64_t>(in_.tellg());
        // Bounded by the file's size before anything is allocated.
        if (count > (size_ - std::min<std::uint64_t>(size_, start_)) / width)
            fail(what + " declares " + std::to_string(count) + " values of " + std::to_string(width) +
                 " bytes, more than the " + std::to_string(size_ - std::min<std::uint64_t>(size_, start_)) +
                 " bytes left in the file");
        std::string bytes(count * width, '\0');
        in_.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        return bytes;
    }
    bool binary() const { return binary_; }
    std::uint64_t dataStart() const { return start_; }
    int lineNumber() const { return lineNumber_; }
    [[noreturn]] void fail(const std::string& what) const {
        if (binary_)
            failAtByte(static_cast<std::uint64_t>(std::max<std::streamoff>(0, in_.tellg())), what);
        throw std::runtime_error(file_ + ":" + std::to_string(lineNumber_) + ": " + what);
    }
    [[noreturn]] void failAtByte(std::uint64_t byte, const std::string& what) const {
        throw std::runtime_error(file_ + ": byte " + std::to_string(byte) + ": " + what);
    }

private:
    std::string file_;
    std::uint64_t size_;
    mutable std::ifstream in_; // tellg() in fail(), which is const
    std::string text_;
    std::vector<std::string_view> fields_;
    std::size_t index_ = 0;
    int lineNumber_ = 0;
    bool binary_ = false;
    std::uint64_t start_ = 0;
};

constexpr long maxCount = 100'000'000L;

std::uint64_t bigEndian(const char* p, std::size_t width) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < width; ++i)
        v = v << 8 | static_cast<unsigned char>(p[i]);
    return v;
}

/// The integers of a CELLS, CELL_TYPES, POLYGONS, LINES... section, as text tokens or big-endian int32.
class IntStream {
public:
    IntStream(Tokens& in, bool binary, std::size_t count, const std::string& section)
        : in_(in)
        , binary_(binary) {
        if (binary_) {
            bytes_ = in.raw(count, 4, section);
            start_ = in.dataStart();
        }
    }
    std::int64_t next(const std::string& what) {
        if (!binary_) {
            const std::string t = in_.expect(what);
            const auto v = text::parseInteger(t, std::numeric_limits<std::int32_t>::min(),
                                              std::numeric_limits<std::int64_t>::max());
            if (!v)
                in_.fail(what + ": " + text::quoted(t) + " is not a whole number");
            return *v;
        }
        if (position_ + 4 > bytes_.size())
            fail("unexpected end of the section: expected " + what);
        const auto v = static_cast<std::int32_t>(static_cast<std::uint32_t>(bigEndian(bytes_.data() + position_, 4)));
        position_ += 4;
        return v;
    }
    int line() const { return binary_ ? 0 : in_.lineNumber(); }
    [[noreturn]] void fail(const std::string& what) const {
        if (binary_)
            in_.failAtByte(start_ + (position_ >= 4 ? position_ - 4 : 0), what);
        in_.fail(what);
    }

private:
    Tokens& in_;
    bool binary_;
    std::string bytes_;
    std::uint64_t start_ = 0;
    std::size_t position_ = 0;
};

enum class Dataset { UnstructuredGrid, PolyData };

/// The header; returns whether the data is BINARY and which dataset it is.
std::pair<bool, Dataset> readHeader(Tokens& in) {
    if (!in.line("the '# vtk DataFile' header").starts_with("# vtk DataFile"))
        in.fail("not a legacy VTK file (the first line must start with '# vtk DataFile')");
    in.line("a title");
    const std::string format = std::string(text::trim(in.line("ASCII or BINARY")));
    if (format != "ASCII" && format != "BINARY")
        in.fail("the format line must be ASCII or BINARY, not " + text::quoted(format));
    if (in.expect("DATASET") != "DATASET")
        in.fail("expected 'DATASET UNSTRUCTURED_GRID' or 'DATASET POLYDATA'");
    const std::string dataset = in.expect("the dataset type");
    if (dataset != "UNSTRUCTURED_GRID" && dataset != "POLYDATA")
        in.fail("dataset " + text::quoted(dataset) + " is not supported (UNSTRUCTURED_GRID and POLYDATA are)");
    return {format == "BINARY", dataset == "POLYDATA" ? Dataset::PolyData : Dataset::UnstructuredGrid};
}

void readPoints(Tokens& in, bool binary, LoadedMesh& mesh) {
    if (in.expect("POINTS") != "POINTS")
        in.fail("expected POINTS");
    const long n = in.integer(0, maxCount);
    const std::string type = in.expect("the point data type");
    if (!binary) {
        // Points (and cells below) grow as they are read: the header's count is not allocated up front.
        for (long i = 0; i < n; ++i) {
            Vec3 p;
            for (int k = 0; k < 3; ++k) // one at a time: argument order is unspecified
                p[k] = in.number();
            mesh.points.push_back(p);
        }
        return;
    }
    if (type != "float" && type != "double")
        in.fail("binary points of type " + text::quoted(type) + " are not supported (float and double are)");
    const std::size_t width = type == "float" ? 4 : 8;
    const std::string bytes = in.raw(static_cast<std::size_t>(n) * 3, width, "POINTS");
    for (std::size_t i = 0; i < static_cast<std::size_t>(n) * 3; i += 3) {
        Vec3 p;
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint64_t bits = bigEndian(bytes.data() + (i + k) * width, width);
            p[static_cast<Eigen::Index>(k)] = width == 4
                                                  ? double(std::bit_cast<float>(static_cast<std::uint32_t>(bits)))
                                                  : std::bit_cast<double>(bits);
            if (!std::isfinite(p[static_cast<Eigen::Index>(k)]))
                in.failAtByte(in.dataStart() + (i + k) * width, "point " + std::to_string(i / 3) + " is not finite");
        }
        mesh.points.push_back(p);
    }
}

/// The point count at the start of cell `c`, 1 to 64.
std::size_t cellSize(IntStream& in, std::size_t c) {
    const std::int64_t v = in.next("the point count of cell " + std::to_string(c));
    if (v == 0)
        in.fail("cell " + std::to_string(c) + " lists no points (its point count is 0)");
    if (v < 0 || v > 64)
        in.fail("cell " + std::to_string(c) + " lists " + std::to_string(v) + " points; a cell has 1 to 64");
    return static_cast<std::size_t>(v);
}

/// A point index of cell `c`, checked against the POINTS read before.
Index pointIndex(IntStream& in, std::size_t c, long points) {
    const std::int64_t v = in.next("a point index of cell " + std::to_string(c));
    if (v < 0)
        in.fail("cell " + std::to_string(c) + ": point index " + std::to_string(v) + " is negative");
    if (points == 0)
        in.fail("cell " + std::to_string(c) + " refers to point " + std::to_string(v) +
                " but the file has no points (POINTS 0)");
    if (v >= points)
        in.fail("cell " + std::to_string(c) + " refers to point " + std::to_string(v) + " but the file has " +
                std::to_string(points) + " points (0 to " + std::to_string(points - 1) + ")");
    return static_cast<Index>(v);
}

/// A section of cells as "count index..." lists: CELLS, or POLYDATA's VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS.
struct CellLists {
    std::vector<std::vector<Index>> cells;
    std::vector<int> lines;
};

CellLists readCellLists(Tokens& in, bool binary, const std::string& section, const LoadedMesh& mesh) {
    const long n = in.integer(0, maxCount);
    const long size = in.integer(0, 10 * maxCount);
    IntStream ints(in, binary, static_cast<std::size_t>(size), section);
    const long points = static_cast<long>(mesh.points.size());
    CellLists lists;
    long used = 0;
    for (std::size_t c = 0; c < static_cast<std::size_t>(n); ++c) {
        lists.cells.emplace_back(cellSize(ints, c));
        lists.lines.push_back(ints.line());
        for (Index& v : lists.cells.back())
            v = pointIndex(ints, c, points);
        used += static_cast<long>(lists.cells.back().size()) + 1;
    }
    if (used != size)
        ints.fail(section + " declares " + std::to_string(size) + " numbers but its " + std::to_string(n) +
                  " cells hold " + std::to_string(used));
    return lists;
}

void addCell(Tokens& in, LoadedMesh& mesh, long type, const std::vector<Index>& v, std::size_t c, int line) {
    if (const std::string problem = addVtkCell(mesh, type, v, c, line); !problem.empty())
        in.fail(problem);
}

void readUnstructuredCells(Tokens& in, bool binary, LoadedMesh& mesh) {
    if (in.expect("CELLS") != "CELLS")
        in.fail("expected CELLS");
    const CellLists lists = readCellLists(in, binary, "CELLS", mesh);
    if (in.expect("CELL_TYPES") != "CELL_TYPES" || in.integer(0, maxCount) != static_cast<long>(lists.cells.size()))
        in.fail("expected CELL_TYPES with one type per cell");
    IntStream types(in, binary, lists.cells.size(), "CELL_TYPES");
    for (std::size_t c = 0; c < lists.cells.size(); ++c) {
        const std::int64_t type = types.next("the type of cell " + std::to_string(c));
        if (const std::string problem = addVtkCell(mesh, static_cast<long>(type), lists.cells[c], c, lists.lines[c]);
            !problem.empty())
            types.fail(problem);
    }
}

/// POLYDATA's sections, in any order, until the point or cell data (which are not read).
void readPolyData(Tokens& in, bool binary, LoadedMesh& mesh) {
    std::size_t cell = 0;
    for (std::string key = in.next(); !key.empty(); key = in.next()) {
        if (key == "POINT_DATA" || key == "CELL_DATA" || key == "FIELD" || key == "METADATA")
            return;
        long type = 0;
        if (key == "VERTICES")
            type = 2;
        else if (key == "LINES")
            type = 4;
        else if (key == "POLYGONS")
            type = 7;
        else if (key == "TRIANGLE_STRIPS")
            type = 6;
        else
            in.fail("unexpected " + text::quoted(key) +
                    " in POLYDATA (VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS, POINT_DATA, CELL_DATA are read)");
        const CellLists lists = readCellLists(in, binary, key, mesh);
        for (std::size_t c = 0; c < lists.cells.size(); ++c, ++cell)
            addCell(in, mesh, lists.cells[c].size() == 1 && type == 2 ? 1 : type, lists.cells[c], cell, lists.lines[c]);
    }
}

} // namespace

LoadedMesh readLegacyVtk(const std::string& file) {
    Tokens in(file);
    LoadedMesh mesh;
    const auto [binary, dataset] = readHeader(in);
    readPoints(in, binary, mesh);
    if (dataset == Dataset::UnstructuredGrid)
        readUnstructuredCells(in, binary, mesh);
    else
        readPolyData(in, binary, mesh);
    return mesh;
}

} // namespace flexgraph
