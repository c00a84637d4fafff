#include "components/loader/VtkXmlReader.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <zlib.h>

#include <tinyxml2.h>

#include "components/loader/Base64.h"
#include "components/loader/VtkCells.h"
#include "framework/core/Text.h"
#include "framework/io/InputFile.h"

namespace flexgraph {

namespace {

using tinyxml2::XMLElement;

/// The file: its XML (without the appended data, which may hold any byte) and the appended data.
class VtkXmlFile {
public:
    explicit VtkXmlFile(const std::string& file)
        : file_(file) {
        const std::uintmax_t size = requireRegularFile(file, "mesh file");
        std::ifstream in(file, std::ios::binary);
        if (!in)
            throw std::runtime_error(file + ": cannot open the mesh file");
        std::string text(size, '\0'); // the file's own size
        in.read(text.data(), static_cast<std::streamsize>(size));
        text.resize(static_cast<std::size_t>(in.gcount()));
        splitAppended(text);
        if (doc_.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
            fail(doc_.ErrorLineNum(), std::string("not valid XML: ") + doc_.ErrorStr());
        readRoot();
    }

    [[noreturn]] void fail(int line, const std::string& what) const {
        throw std::runtime_error(file_ + ":" + std::to_string(line) + ": " + what);
    }
    [[noreturn]] void fail(const XMLElement& e, const std::string& what) const { fail(e.GetLineNum(), what); }

    const XMLElement& dataset() const { return *dataset_; }
    bool polyData() const { return polyData_; }
    bool bigEndian() const { return bigEndian_; }
    std::size_t headerWidth() const { return headerWidth_; }
    bool compressed() const { return compressed_; }
    const std::string& appended() const { return appended_; }
    bool appendedBase64() const { return appendedBase64_; }

private:
    /// Cuts the bytes after <AppendedData ...>'s '_' marker out of `text` (they follow the last XML element).
    void splitAppended(std::string& text) {
        const std::size_t open = text.find("<AppendedData");
        if (open == std::string::npos)
            return;
        const std::size_t tagEnd = text.find('>', open);
        const std::size_t close = text.rfind("</AppendedData>");
        if (tagEnd == std::string::npos || close == std::string::npos || close < tagEnd)
            fail(lineOf(text, open), "<AppendedData> is not closed");
        const std::size_t marker = text.find_first_not_of(" \t\r\n", tagEnd + 1);
        if (marker == std::string::npos || marker >= close || text[marker] != '_')
            fail(lineOf(text, tagEnd), "the appended data must start with '_'");
        appended_ = text.substr(marker + 1, close - marker - 1);
        text.erase(tagEnd + 1, close - tagEnd - 1);
        appendedEncoding_ = text.substr(open, tagEnd - open);
    }
    static int lineOf(const std::string& text, std::size_t at) {
        return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    }

    void readRoot() {
        const XMLElement* root = doc_.RootElement();
        if (root == nullptr || std::string_view(root->Name()) != "VTKFile")
            fail(root ? root->GetLineNum() : 1, "not a VTK XML file (the root element must be <VTKFile>)");
        const char* type = root->Attribute("type");
        const std::string_view kind = type ? type : "";
        if (kind != "UnstructuredGrid" && kind != "PolyData")
            fail(*root, "VTKFile type " + text::quoted(kind) + " is not supported (UnstructuredGrid, PolyData are)");
        polyData_ = kind == "PolyData";
        dataset_ = root->FirstChildElement(type);
        if (dataset_ == nullptr)
            fail(*root, "no <" + std::string(kind) + "> element");
        const std::string order = attribute(*root, "byte_order", "LittleEndian");
        if (order != "LittleEndian" && order != "BigEndian")
            fail(*root, "byte_order " + text::quoted(order) + " must be LittleEndian or BigEndian");
        bigEndian_ = order == "BigEndian";
        const std::string header = attribute(*root, "header_type", "UInt32");
        if (header != "UInt32" && header != "UInt64")
            fail(*root, "header_type " + text::quoted(header) + " must be UInt32 or UInt64");
        headerWidth_ = header == "UInt64" ? 8 : 4;
        const std::string compressor = attribute(*root, "compressor", "");
        if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
            fail(*root, "compressor " + text::quoted(compressor) + " is not supported (vtkZLibDataCompressor is)");
        compressed_ = !compressor.empty();
        if (const XMLElement* a = root->FirstChildElement("AppendedData")) {
            const std::string encoding = attribute(*a, "encoding", "raw");
            if (encoding != "raw" && encoding != "base64")
                fail(*a, "AppendedData encoding " + text::quoted(encoding) + " must be raw or base64");
            appendedBase64_ = encoding == "base64";
        }
    }

public:
    static std::string attribute(const XMLElement& e, const char* name, const char* otherwise) {
        const char* v = e.Attribute(name);
        return v ? v : otherwise;
    }

private:
    std::string file_;
    tinyxml2::XMLDocument doc_;
    const XMLElement* dataset_ = nullptr;
    bool polyData_ = false, bigEndian_ = false, compressed_ = false, appendedBase64_ = false;
    std::size_t headerWidth_ = 4;
    std::string appended_, appendedEncoding_;
};

/// The bytes of a binary or appended array, from raw bytes or base64 text, taken in order.
class ByteSource {
public:
    ByteSource(const VtkXmlFile& file, const XMLElement& e, std::string_view data, std::size_t start, bool base64)
        : file_(file)
        , element_(e)
        , data_(data)
        , position_(start)
        , base64_(base64) {
        if (start > data.size())
            file.fail(e, "offset " + std::to_string(start) + " is past the end of the appended data (" +
                             std::to_string(data.size()) + " bytes)");
    }

    /// At most this many bytes are left (base64: 3 per 4 characters, white space included).
    std::uint64_t bytesLeft() const {
        return (data_.size() - position_) / (base64_ ? 4 : 1) * (base64_ ? 3 : 1) + buffer_.size();
    }

    std::string take(std::uint64_t n, const std::string& what) {
        const std::uint64_t left = bytesLeft();
        if (n > left) // checked before anything is allocated
            file_.fail(element_, what + ": " + std::to_string(n) + " bytes declared, but only " + std::to_string(left) +
                                     " are left in the data");
        if (!base64_) {
            std::string out(data_.substr(position_, n));
            position_ += n;
            return out;
        }
        if (const auto bad = decodeBase64(data_, position_, n, buffer_))
            file_.fail(element_, what + ": bad base64 at character " + std::to_string(*bad) + " of the data");
        if (buffer_.size() < n)
            file_.fail(element_, what + ": the base64 data ends after " + std::to_string(buffer_.size()) + " of its " +
                                     std::to_string(n) + " bytes");
        std::string out = buffer_.substr(0, n);
        buffer_.erase(0, n);
        return out;
    }

private:
    const VtkXmlFile& file_;
    const XMLElement& element_;
    std::string_view data_;
    std::size_t position_;
    bool base64_;
    std::string buffer_;
};

std::uint64_t unsignedAt(const std::string& bytes, std::size_t at, std::size_t width, bool bigEndian) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < width; ++i) {
        const std::size_t k = bigEndian ? i : width - 1 - i;
        v = v << 8 | static_cast<unsigned char>(bytes[at + k]);
    }
    return v;
}

/// One array's bytes: VTK's header (the byte count, or the compression blocks' sizes), then the data.
std::string arrayBytes(const VtkXmlFile& file, const XMLElement& e, ByteSource& source, const std::string& what) {
    const std::size_t w = file.headerWidth();
    const auto header = [&](std::uint64_t count) {
        if (count > source.bytesLeft() / w) // before count * w can overflow
            file.fail(e, "the header of " + what + " declares " + std::to_string(count) +
                             " compressed blocks, more than the " + std::to_string(source.bytesLeft()) +
                             " bytes left in the data");
        const std::string h = source.take(count * w, "the header of " + what);
        std::vector<std::uint64_t> values(count);
        for (std::size_t i = 0; i < count; ++i)
            values[i] = unsignedAt(h, i * w, w, file.bigEndian());
        return values;
    };
    if (!file.compressed())
        return source.take(header(1)[0], "the data of " + what);
    const auto [blocks, blockSize, lastSize] = [&] {
        const auto v = header(3);
        return std::tuple{v[0], v[1], v[2]};
    }();
    const std::vector<std::uint64_t> sizes = header(blocks); // take() bounds `blocks` by the data left
    std::string out;
    for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::uint64_t expected = b + 1 == blocks && lastSize != 0 ? lastSize : blockSize;
        const std::string packed = source.take(sizes[b], what + ", compressed block " + std::to_string(b));
        if (expected > 1032 * sizes[b] + 64)
            file.fail(e, what + ", compressed block " + std::to_string(b) + " claims " + std::to_string(expected) +
                             " bytes from " + std::to_string(sizes[b]) + ": more than zlib can compress");
        const std::size_t at = out.size();
        out.resize(at + expected);
        uLongf length = static_cast<uLongf>(expected);
        const int status = uncompress(reinterpret_cast<Bytef*>(out.data() + at), &length,
                                      reinterpret_cast<const Bytef*>(packed.data()), static_cast<uLong>(packed.size()));
        if (status != Z_OK || length != expected)
            file.fail(e, what + ", compressed block " + std::to_string(b) + " is not a valid zlib stream of " +
                             std::to_string(expected) + " bytes (" +
                             (status == Z_OK ? "its length differs" : zError(status)) + ")");
    }
    return out;
}

/// The byte width of a DataArray type, and whether it is a floating-point or a signed type.
struct ValueType {
    std::size_t width = 0;
    bool floating = false, isSigned = false;
};

ValueType valueType(const VtkXmlFile& file, const XMLElement& e) {
    const std::string t = VtkXmlFile::attribute(e, "type", "");
    for (const auto& [name, type] :
         std::initializer_list<std::pair<const char*, ValueType>>{{"Int8", {1, false, true}},
                                                                  {"UInt8", {1, false, false}},
                                                                  {"Int16", {2, false, true}},
                                                                  {"UInt16", {2, false, false}},
                                                                  {"Int32", {4, false, true}},
                                                                  {"UInt32", {4, false, false}},
                                                                  {"Int64", {8, false, true}},
                                                                  {"UInt64", {8, false, false}},
                                                                  {"Float32", {4, true, true}},
                                                                  {"Float64", {8, true, true}}})
        if (t == name)
            return type;
    file.fail(e, "DataArray type " + text::quoted(t) + " is not supported (Int8 ... UInt64, Float32, Float64 are)");
}

double binaryValue(const std::string& bytes, std::size_t at, const ValueType& type, bool bigEndian) {
    const std::uint64_t bits = unsignedAt(bytes, at, type.width, bigEndian);
    if (type.floating)
        return type.width == 4 ? double(std::bit_cast<float>(static_cast<std::uint32_t>(bits)))
                               : std::bit_cast<double>(bits);
    if (!type.isSigned)
        return static_cast<double>(bits);
    const std::uint64_t sign = std::uint64_t(1) << (8 * type.width - 1);
    return bits & sign ? -static_cast<double>((~bits & (sign - 1)) + 1) : static_cast<double>(bits);
}

/// NumberOfComponents, 1 when absent; anything but a whole number from 1 to 16 is an error.
std::size_t componentCount(const VtkXmlFile& file, const XMLElement& e) {
    const char* text = e.Attribute("NumberOfComponents");
    if (text == nullptr)
        return 1;
    const auto n = text::parseInteger(text, 1, 16);
    if (!n)
        file.fail(e, "NumberOfComponents " + text::quoted(text) + " is not a whole number from 1 to 16");
    return static_cast<std::size_t>(*n);
}

/// Reads VtkXmlFile arrays as numbers (integers exactly when below 2^53, which indices are).
class ArrayReader {
public:
    explicit ArrayReader(const VtkXmlFile& file)
        : file_(file) {}

    std::vector<double> read(const XMLElement& e, const std::string& what, std::size_t components) const {
        const ValueType type = valueType(file_, e);
        const std::string format = VtkXmlFile::attribute(e, "format", "ascii");
        const std::size_t declared = componentCount(file_, e);
        if (declared != components)
            file_.fail(e, what + " has " + std::to_string(declared) + " components per value, not " +
                              std::to_string(components));
        std::vector<double> values;
        if (format == "ascii")
            values = ascii(e, what, type);
        else if (format == "binary" || format == "appended")
            values = binary(e, what, type, format == "appended");
        else
            file_.fail(e, what + ": format " + text::quoted(format) + " must be ascii, binary or appended");
        if (values.size() % components != 0)
            file_.fail(e, what + " holds " + std::to_string(values.size()) + " numbers, not a multiple of " +
                              std::to_string(components));
        for (double v : values)
            if (!std::isfinite(v))
                file_.fail(e, what + " holds a value that is not finite");
        return values;
    }

private:
    std::vector<double> ascii(const XMLElement& e, const std::string& what, const ValueType& type) const {
        const char* text = e.GetText();
        std::vector<double> values;
        int line = e.GetLineNum();
        std::string_view rest = text ? text : "";
        while (!rest.empty()) {
            const std::size_t start = rest.find_first_not_of(" \t\r\n");
            if (start == std::string_view::npos)
                break;
            line += static_cast<int>(std::count(rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(start), '\n'));
            rest.remove_prefix(start);
            const std::size_t end = std::min(rest.find_first_of(" \t\r\n"), rest.size());
            const std::string_view token = rest.substr(0, end);
            rest.remove_prefix(end);
            std::optional<double> v;
            if (type.floating)
                v = text::parseDouble(token);
            else if (const auto i =
                         text::parseInteger(token, type.isSigned ? std::numeric_limits<std::int64_t>::min() : 0,
                                            std::numeric_limits<std::int64_t>::max()))
                v = static_cast<double>(*i);
            if (!v)
                file_.fail(line, what + ": " + text::quoted(token) + " is not " +
                                     (type.floating ? "a number" : "a whole number of its type"));
            values.push_back(*v);
        }
        return values;
    }

    std::vector<double> binary(const XMLElement& e, const std::string& what, const ValueType& type,
                               bool appended) const {
        std::string bytes;
        if (appended) {
            if (!e.Attribute("offset"))
                file_.fail(e, what + ": an appended DataArray needs its offset");
            const auto offset = text::parseInteger(e.Attribute("offset"), 0, std::numeric_limits<std::int64_t>::max());
            if (!offset)
                file_.fail(e, what + ": offset " + text::quoted(e.Attribute("offset")) + " is not a whole number");
            ByteSource source(file_, e, file_.appended(), static_cast<std::size_t>(*offset), file_.appendedBase64());
            bytes = arrayBytes(file_, e, source, what);
        } else {
            ByteSource source(file_, e, e.GetText() ? e.GetText() : "", 0, true);
            bytes = arrayBytes(file_, e, source, what);
        }
        if (bytes.size() % type.width != 0)
            file_.fail(e, what + ": " + std::to_string(bytes.size()) + " bytes is not a whole number of values of " +
                              std::to_string(type.width) + " bytes");
        std::vector<double> values(bytes.size() / type.width);
        for (std::size_t i = 0; i < values.size(); ++i)
            values[i] = binaryValue(bytes, i * type.width, type, file_.bigEndian());
        return values;
    }

    const VtkXmlFile& file_;
};

/// The points, cells and point data of every Piece.
class PieceReader {
public:
    explicit PieceReader(const VtkXmlFile& file)
        : file_(file)
        , arrays_(file) {}

    LoadedMesh read() {
        const XMLElement* piece = file_.dataset().FirstChildElement("Piece");
        if (piece == nullptr)
            file_.fail(file_.dataset(), "no <Piece>");
        for (; piece != nullptr; piece = piece->NextSiblingElement("Piece"))
            readPiece(*piece);
        if (normalsSeen_ && mesh_.normals.size() != mesh_.points.size())
            file_.fail(file_.dataset(), "some pieces give point normals and some do not");
        if (texcoordsSeen_ && mesh_.texcoords.size() != mesh_.points.size())
            file_.fail(file_.dataset(), "some pieces give texture coordinates and some do not");
        return std::move(mesh_);
    }

private:
    std::size_t count(const XMLElement& piece, const char* name) const {
        const char* v = piece.Attribute(name);
        if (v == nullptr)
            return 0;
        const auto n = text::parseInteger(v, 0, std::numeric_limits<std::uint32_t>::max() - 1);
        if (!n)
            file_.fail(piece, std::string(name) + " " + text::quoted(v) + " is not a whole number");
        return static_cast<std::size_t>(*n);
    }

    const XMLElement& child(const XMLElement& parent, const char* name) const {
        const XMLElement* c = parent.FirstChildElement(name);
        if (c == nullptr)
            file_.fail(parent, std::string("no <") + name + "> in <" + parent.Name() + ">");
        return *c;
    }

    const XMLElement* namedArray(const XMLElement& parent, std::string_view name) const {
        for (const XMLElement* a = parent.FirstChildElement("DataArray"); a; a = a->NextSiblingElement("DataArray"))
            if (const char* n = a->Attribute("Name"); n && n == name)
                return a;
        return nullptr;
    }

    const XMLElement& requiredArray(const XMLElement& parent, const char* name) const {
        const XMLElement* a = namedArray(parent, name);
        if (a == nullptr)
            file_.fail(parent, std::string("no DataArray Name=\"") + name + "\" in <" + parent.Name() + ">");
        return *a;
    }

    void readPiece(const XMLElement& piece) {
        base_ = mesh_.points.size();
        const std::size_t points = count(piece, "NumberOfPoints");
        const XMLElement& array = child(child(piece, "Points"), "DataArray");
        const std::vector<double> xyz = arrays_.read(array, "Points", 3);
        if (xyz.size() != 3 * points)
            file_.fail(array, "Points holds " + std::to_string(xyz.size() / 3) + " points, but NumberOfPoints is " +
                                  std::to_string(points));
        for (std::size_t i = 0; i < xyz.size(); i += 3)
            mesh_.points.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
        if (file_.polyData()) {
            for (const auto& [section, number, type] :
                 {std::tuple{"Verts", "NumberOfVerts", 2L}, std::tuple{"Lines", "NumberOfLines", 4L},
                  std::tuple{"Strips", "NumberOfStrips", 6L}, std::tuple{"Polys", "NumberOfPolys", 7L}})
                if (const XMLElement* cells = piece.FirstChildElement(section))
                    readCells(*cells, count(piece, number), type);
        } else if (const std::size_t cells = count(piece, "NumberOfCells"); cells > 0)
            readCells(child(piece, "Cells"), cells, 0);
        if (const XMLElement* data = piece.FirstChildElement("PointData"))
            readPointData(*data, points);
    }

    /// connectivity and offsets (the end of each cell), and types (UnstructuredGrid) or `type` (PolyData).
    void readCells(const XMLElement& cells, std::size_t declared, long type) {
        const XMLElement& connectivityArray = requiredArray(cells, "connectivity");
        const XMLElement& offsetsArray = requiredArray(cells, "offsets");
        const std::vector<double> connectivity = arrays_.read(connectivityArray, "connectivity", 1);
        const std::vector<double> offsets = arrays_.read(offsetsArray, "offsets", 1);
        std::vector<double> types;
        if (type == 0) {
            const XMLElement& typesArray = requiredArray(cells, "types");
            types = arrays_.read(typesArray, "types", 1);
            for (double t : types)
                if (t != std::floor(t))
                    file_.fail(typesArray, "cell type " + text::formatDouble(t) + " is not a whole number");
            if (types.size() != declared)
                file_.fail(typesArray, "types lists " + std::to_string(types.size()) + " cells, but the piece has " +
                                           std::to_string(declared));
        }
        if (offsets.size() != declared)
            file_.fail(offsetsArray, "offsets lists " + std::to_string(offsets.size()) + " cells, but the piece has " +
                                         std::to_string(declared));
        const std::size_t points = mesh_.points.size() - base_;
        std::vector<Index> v;
        for (std::size_t c = 0, start = 0; c < declared; ++c) {
            if (offsets[c] != std::floor(offsets[c]) || offsets[c] < static_cast<double>(start) ||
                offsets[c] > static_cast<double>(connectivity.size()))
                file_.fail(offsetsArray, "offset " + text::formatDouble(offsets[c]) + " of cell " + std::to_string(c) +
                                             " is not between the previous one (" + std::to_string(start) +
                                             ") and the connectivity's size (" + std::to_string(connectivity.size()) +
                                             ")");
            const auto end = static_cast<std::size_t>(offsets[c]);
            v.clear();
            for (std::size_t k = start; k < end; ++k) {
                if (connectivity[k] != std::floor(connectivity[k]) || connectivity[k] < 0 ||
                    connectivity[k] >= static_cast<double>(points))
                    file_.fail(connectivityArray, "cell " + std::to_string(c) + " refers to point " +
                                                      text::formatDouble(connectivity[k]) + " but the piece has " +
                                                      std::to_string(points) + " points");
                v.push_back(static_cast<Index>(base_ + static_cast<std::size_t>(connectivity[k])));
            }
            start = end;
            const long cellType = type != 0 ? (type == 2 && v.size() == 1 ? 1 : type) : static_cast<long>(types[c]);
            if (v.empty())
                file_.fail(offsetsArray, "cell " + std::to_string(c) + " has no points");
            if (const std::string problem = addVtkCell(mesh_, cellType, v, c, cells.GetLineNum()); !problem.empty())
                file_.fail(type == 0 ? requiredArray(cells, "types") : cells, problem);
        }
    }

    /// The normals and texture coordinates PointData names, or its arrays called Normals and TCoords.
    void readPointData(const XMLElement& data, std::size_t points) {
        const auto find = [&](const char* attribute) {
            const char* name = data.Attribute(attribute);
            const XMLElement* a = namedArray(data, name ? name : attribute);
            if (name != nullptr && a == nullptr)
                file_.fail(data, std::string(attribute) + "=" + text::quoted(name) + " names no DataArray");
            return a;
        };
        if (const XMLElement* normals = find("Normals")) {
            const std::vector<double> n = arrays_.read(*normals, "Normals", 3);
            if (n.size() != 3 * points)
                file_.fail(*normals, "Normals holds " + std::to_string(n.size() / 3) + " vectors for " +
                                         std::to_string(points) + " points");
            if (mesh_.normals.size() != base_)
                file_.fail(*normals, "an earlier piece gave no point normals");
            for (std::size_t i = 0; i < n.size(); i += 3)
                mesh_.normals.emplace_back(n[i], n[i + 1], n[i + 2]);
            normalsSeen_ = true;
        }
        if (const XMLElement* tcoords = find("TCoords")) {
            const std::size_t components = componentCount(file_, *tcoords);
            if (components != 2 && components != 3)
                file_.fail(*tcoords, "TCoords must have 2 or 3 components, not " + std::to_string(components));
            const std::vector<double> t = arrays_.read(*tcoords, "TCoords", components);
            if (t.size() != components * points)
                file_.fail(*tcoords, "TCoords holds " + std::to_string(t.size() / components) + " values for " +
                                         std::to_string(points) + " points");
            if (mesh_.texcoords.size() != base_)
                file_.fail(*tcoords, "an earlier piece gave no texture coordinates");
            for (std::size_t i = 0; i < t.size(); i += components)
                mesh_.texcoords.emplace_back(t[i], t[i + 1]);
            texcoordsSeen_ = true;
        }
    }

    const VtkXmlFile& file_;
    ArrayReader arrays_;
    LoadedMesh mesh_;
    std::size_t base_ = 0;
    bool normalsSeen_ = false, texcoordsSeen_ = false;
};

} // namespace

LoadedMesh readVtkXml(const std::string& file) {
    const VtkXmlFile xml(file);
    return PieceReader(xml).read();
}

} // namespace flexgraph
