#include "components/loader/GmshReader.h"

#include <fstream>
#include <stdexcept>
#include <unordered_map>

#include "framework/core/Text.h"
#include "framework/io/InputFile.h"

namespace flexgraph {

namespace {

/// Lines of a text file with their numbers, and located errors.
class Scanner {
public:
    explicit Scanner(std::string file)
        : file_(regularFile(std::move(file)))
        , in_(file_) {
        if (!in_)
            throw std::runtime_error(file_ + ": cannot open the mesh file");
    }

    /// The next line's fields; fails at the end of the file, naming `where`.
    const std::vector<std::string_view>& fields(const std::string& where) {
        if (!read())
            fail("unexpected end of file in " + where);
        return fields_;
    }
    /// The first field of the next line, which must not be blank.
    std::string_view firstField(const std::string& where) {
        fields(where);
        need(1, "a value in " + where + ", not a blank line");
        return fields_[0];
    }
    /// The next line, or false at the end of the file.
    bool read() {
        if (!std::getline(in_, line_))
            return false;
        ++lineNumber_;
        if (!line_.empty() && line_.back() == '\r')
            line_.pop_back();
        fields_ = text::tokens(line_);
        return true;
    }
    const std::vector<std::string_view>& current() const { return fields_; }
    int lineNumber() const { return lineNumber_; }

    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(file_ + ":" + std::to_string(lineNumber_) + ": " + what);
    }
    double number(std::string_view s) const {
        const auto v = text::parseDouble(s);
        if (!v)
            fail("'" + std::string(s) + "' is not a number");
        return *v;
    }
    long integer(std::string_view s, long lo = 0, long hi = 2'000'000'000L) const {
        const auto v = text::parseInteger(s, lo, hi);
        if (!v)
            fail("'" + std::string(s) + "' is not an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                 "]");
        return static_cast<long>(*v);
    }
    /// The current line has at least n fields.
    void need(std::size_t n, const std::string& what) const {
        if (fields_.size() < n)
            fail("expected " + what);
    }
    void expectLine(const std::string& marker) {
        if (!read() || fields_.size() != 1 || fields_[0] != marker)
            fail("expected " + marker);
    }

private:
    /// Checked before in_ opens it: opening a FIFO blocks.
    static std::string regularFile(std::string file) {
        requireRegularFile(file, "mesh file");
        return file;
    }

    std::string file_;
    std::ifstream in_;
    std::string line_;
    std::vector<std::string_view> fields_;
    int lineNumber_ = 0;
};

/// Vertices per element type; 0 for unsupported types.
int verticesOf(long type) {
    switch (type) {
    case 1:
        return 2; // line
    case 2:
        return 3; // triangle
    case 3:
        return 4; // quad
    case 4:
        return 4; // tetrahedron
    case 5:
        return 8; // hexahedron
    case 15:
        return 1; // point
    default:
        return 0;
    }
}

class GmshParser {
public:
    explicit GmshParser(const std::string& file)
        : in_(file) {}

    LoadedMesh parse() {
        bool sawNodes = false;
        while (in_.read()) {
            const auto& f = in_.current();
            if (f.empty())
                continue;
            if (f[0] == "$MeshFormat")
                format();
            else if (f[0] == "$NOD" && version_ == 0) {
                version_ = 1; // the legacy format has no $MeshFormat: it starts with its nodes
                sawNodes = true;
                nodes1();
            } else if (f[0] == "$ELM" && version_ == 1)
                elements1();
            else if (f[0] == "$Nodes") {
                sawNodes = true;
                version_ >= 4 ? nodes4() : nodes2();
            } else if (f[0] == "$Elements")
                version_ >= 4 ? elements4() : elements2();
            else if (f[0].starts_with("$"))
                skipSection(std::string(f[0].substr(1)));
            else
                in_.fail("unexpected text outside a section");
        }
        if (version_ == 0)
            in_.fail("no $MeshFormat (or legacy $NOD) section: not a Gmsh mesh");
        if (!sawNodes)
            in_.fail("no $Nodes section");
        return std::move(mesh_);
    }

private:
    void format() {
        const auto& f = in_.fields("$MeshFormat");
        in_.need(3, "'version file-type data-size'");
        const double version = in_.number(f[0]);
        if (version == 2.2 || version == 2.0 || version == 2.1)
            version_ = 2;
        else if (version == 4.1)
            version_ = 4;
        else
            in_.fail("msh format " + std::string(f[0]) + " is not supported (2.2 and 4.1 are)");
        if (in_.integer(f[1], 0, 1) != 0)
            in_.fail("binary .msh files are not supported: save the mesh as ASCII");
        in_.expectLine("$EndMeshFormat");
    }

    void addNode(long tag, const std::vector<std::string_view>& f, std::size_t first) {
        if (!tags_.emplace(tag, static_cast<Index>(mesh_.points.size())).second)
            in_.fail("node " + std::to_string(tag) + " is defined twice");
        mesh_.points.emplace_back(in_.number(f[first]), in_.number(f[first + 1]), in_.number(f[first + 2]));
    }

    /// Versions 1 and 2 list "tag x y z" lines; tags may start at 0 (SOFA reads such files).
    void nodeLines(const std::string& section, const std::string& end) {
        const long count = in_.integer(in_.firstField(section));
        for (long i = 0; i < count; ++i) {
            const auto& f = in_.fields(section);
            in_.need(4, "'tag x y z'");
            addNode(in_.integer(f[0]), f, 1);
        }
        in_.expectLine(end);
    }
    void nodes1() { nodeLines("$NOD", "$ENDNOD"); }
    void nodes2() { nodeLines("$Nodes", "$EndNodes"); }

    void nodes4() {
        const auto& header = in_.fields("$Nodes");
        in_.need(4, "'numEntityBlocks numNodes minNodeTag maxNodeTag'");
        const long blocks = in_.integer(header[0]);
        for (long b = 0; b < blocks; ++b) {
            const auto& f = in_.fields("$Nodes");
            in_.need(4, "'entityDim entityTag parametric numNodesInBlock'");
            if (in_.integer(f[2], 0, 1) != 0)
                in_.fail("parametric nodes are not supported");
            // The tags grow as they are read: a count in the header is allocated for nothing.
            const long n = in_.integer(f[3]);
            std::vector<long> blockTags;
            for (long i = 0; i < n; ++i)
                blockTags.push_back(in_.integer(in_.firstField("$Nodes"), 1));
            for (long tag : blockTags) {
                const auto& xyz = in_.fields("$Nodes");
                in_.need(3, "'x y z'");
                addNode(tag, xyz, 0);
            }
        }
        in_.expectLine("$EndNodes");
    }

    void addElement(long type, const std::vector<std::string_view>& f, std::size_t first) {
        const int n = verticesOf(type);
        if (n == 0)
            in_.fail("element type " + std::to_string(type) +
                     " is not supported (lines, triangles, quads, tetrahedra, hexahedra and points are)");
        in_.need(first + static_cast<std::size_t>(n), std::to_string(n) + " vertices");
        Index v[8];
        for (int k = 0; k < n; ++k) {
            const long tag = in_.integer(f[first + static_cast<std::size_t>(k)]);
            const auto it = tags_.find(tag);
            if (it == tags_.end())
                in_.fail("element refers to node " + std::to_string(tag) + ", which $Nodes does not define");
            v[k] = it->second;
        }
        switch (type) {
        case 1:
            mesh_.edges.push_back({v[0], v[1]});
            break;
        case 2:
            mesh_.triangles.push_back({v[0], v[1], v[2]});
            break;
        case 3:
            mesh_.quads.push_back({v[0], v[1], v[2], v[3]});
            break;
        case 4:
            mesh_.tetrahedra.push_back({v[0], v[1], v[2], v[3]});
            mesh_.tetrahedronLines.push_back(in_.lineNumber());
            break;
        case 5:
            mesh_.hexahedra.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]});
            break;
        default:
            break; // points
        }
    }

    void elements2() {
        const long count = in_.integer(in_.firstField("$Elements"));
        for (long i = 0; i < count; ++i) {
            const auto& f = in_.fields("$Elements");
            in_.need(3, "'tag type numTags ...'");
            const long tags = in_.integer(f[2], 0, 100);
            addElement(in_.integer(f[1]), f, 3 + static_cast<std::size_t>(tags));
        }
        in_.expectLine("$EndElements");
    }

    /// Version 1: "number type physical-region elementary-region node-count node...".
    void elements1() {
        const long count = in_.integer(in_.firstField("$ELM"));
        for (long i = 0; i < count; ++i) {
            const auto& f = in_.fields("$ELM");
            in_.need(5, "'number type physical elementary node-count nodes...'");
            const long type = in_.integer(f[1]);
            const long nodes = in_.integer(f[4], 0, 1000);
            if (const int n = verticesOf(type); n != 0 && nodes != n)
                in_.fail("element of type " + std::to_string(type) + " lists " + std::to_string(nodes) +
                         " nodes; this type has " + std::to_string(n));
            addElement(type, f, 5);
        }
        in_.expectLine("$ENDELM");
    }

    void elements4() {
        const auto& header = in_.fields("$Elements");
        in_.need(4, "'numEntityBlocks numElements minElementTag maxElementTag'");
        const long blocks = in_.integer(header[0]);
        for (long b = 0; b < blocks; ++b) {
            const auto& f = in_.fields("$Elements");
            in_.need(4, "'entityDim entityTag elementType numElementsInBlock'");
            const long type = in_.integer(f[2]), n = in_.integer(f[3]);
            for (long i = 0; i < n; ++i)
                addElement(type, in_.fields("$Elements"), 1);
        }
        in_.expectLine("$EndElements");
    }

    void skipSection(const std::string& name) {
        while (true) {
            const auto& f = in_.fields("$" + name);
            if (!f.empty() && f[0] == "$End" + name)
                return;
        }
    }

    Scanner in_;
    int version_ = 0;
    std::unordered_map<long, Index> tags_;
    LoadedMesh mesh_;
};

} // namespace

LoadedMesh readGmsh(const std::string& file) {
    return GmshParser(file).parse();
}

} // namespace flexgraph
