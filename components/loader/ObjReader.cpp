#include "components/loader/ObjReader.h"

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>
#include <tuple>

#include "components/loader/TextLines.h"
#include "framework/core/Text.h"

namespace flexgraph {

namespace {

/// A face corner: indices into the file's positions, texture coordinates and normals (-1: none).
struct Corner {
    long position = -1, texcoord = -1, normal = -1;
    bool operator<(const Corner& o) const { return std::tie(texcoord, normal) < std::tie(o.texcoord, o.normal); }
};

/// A face or line statement: its corners (a range of the corner list) and where it is.
struct Statement {
    std::size_t first = 0, size = 0;
    int line = 0;
    bool polyline = false; ///< an 'l' statement: consecutive edges
};

enum ElementKind { EdgeKind, TriangleKind, QuadKind };

/// What the file declares, before the points are numbered.
struct ObjFile {
    std::vector<Vec3> positions, normals;
    std::vector<Vec2> texcoords;
    std::vector<Corner> corners;
    std::vector<Statement> statements;
    /// Group boundaries: before statement `statement`, the group and material became these.
    struct GroupStart {
        std::size_t statement;
        std::string group, material;
    };
    std::vector<GroupStart> groups;
    std::vector<std::string> warnings;
};

class ObjParser {
public:
    explicit ObjParser(const std::string& file)
        : in_(file, '#') {}

    ObjFile parse() {
        obj_.groups.push_back({0, "Default_Group", ""});
        while (in_.next())
            if (in_.line().find_first_not_of('\0') == std::string::npos && !in_.line().empty())
                ++padding_; // a line of NUL bytes: padding some exporters leave at the end
            else
                statement();
        if (shortPositions_ > 0)
            obj_.warnings.push_back(std::to_string(shortPositions_) +
                                    " 'v' lines give fewer than 3 coordinates: the missing ones are 0, as SOFA "
                                    "reads them");
        if (padding_ > 0)
            obj_.warnings.push_back(std::to_string(padding_) + " lines of NUL bytes were skipped");
        return std::move(obj_);
    }
    const TextLines& lines() const { return in_; }

private:
    void statement() {
        const auto& w = in_.words();
        if (w.empty())
            return;
        const std::string_view key = w[0];
        if (key == "v")
            position();
        else if (key == "vn")
            obj_.normals.push_back(vector3(3, 3, "'vn x y z'"));
        else if (key == "vt")
            texcoord();
        else if (key == "f" || key == "l")
            face(key == "l");
        else if (key == "g")
            startGroup(groupName(), obj_.groups.back().material);
        else if (key == "usemtl")
            startGroup(obj_.groups.back().group, w.size() > 1 ? std::string(w[1]) : std::string());
        else if (key == "o" || key == "s" || key == "mtllib" || key == "p")
            return; // object names, smoothing groups, material files and points: nothing for the mesh
        else if (isFreeForm(key))
            in_.fail(text::quoted(key) + ": free-form curves and surfaces are not supported (polygonal OBJ only)");
        else
            in_.fail("unknown OBJ statement " + text::quoted(key) +
                     " (v, vn, vt, f, l, g, o, s, usemtl, mtllib and p are read)");
    }

    static bool isFreeForm(std::string_view key) {
        for (const char* k : {"vp", "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole",
                              "scrv", "sp", "end", "con"})
            if (key == k)
                return true;
        return false;
    }

    /// 'v x y z', with w or r g b after; 'v x' and 'v x y' (scalar fields stored as OBJ) get 0 for the
    /// missing coordinates, as SOFA reads them, with a warning.
    void position() {
        const auto& w = in_.words();
        if (w.size() == 2 || w.size() == 3) {
            ++shortPositions_;
            obj_.positions.emplace_back(in_.number(w[1]), w.size() == 3 ? in_.number(w[2]) : 0.0, 0.0);
            return;
        }
        obj_.positions.push_back(vector3(3, 6, "'v x y z' (optionally w, or r g b)"));
    }

    /// Numbers 1..(min..max) of the current line, the first three as a point.
    Vec3 vector3(std::size_t least, std::size_t most, const char* form) {
        const auto& w = in_.words();
        const std::size_t n = w.size() - 1;
        if (n < least || n > most || (n != 3 && n != 4 && n != 6))
            in_.fail("expected " + std::string(form) + ", got " + std::to_string(n) + " numbers");
        for (std::size_t i = 4; i <= n; ++i)
            in_.number(w[i]); // checked, not kept
        return {in_.number(w[1]), in_.number(w[2]), in_.number(w[3])};
    }

    void texcoord() {
        const auto& w = in_.words();
        if (w.size() < 2 || w.size() > 4)
            in_.fail("expected 'vt u [v [w]]', got " + std::to_string(w.size() - 1) + " numbers");
        const double u = in_.number(w[1]);
        const double v = w.size() > 2 ? in_.number(w[2]) : 0.0;
        if (w.size() > 3)
            in_.number(w[3]);
        obj_.texcoords.emplace_back(u, v);
    }

    std::string groupName() const {
        std::string name;
        for (std::size_t i = 1; i < in_.words().size(); ++i)
            name += (i > 1 ? " " : "") + std::string(in_.words()[i]);
        return name;
    }

    void startGroup(std::string group, std::string material) {
        if (obj_.groups.back().statement == obj_.statements.size())
            obj_.groups.pop_back(); // nothing was declared under the previous one
        obj_.groups.push_back({obj_.statements.size(), std::move(group), std::move(material)});
    }

    /// One index of a corner: 1-based, or negative counting back from the last one defined.
    long index(std::string_view word, std::size_t defined, const char* what) {
        const auto v = text::parseInteger(word, -2'000'000'000LL, 2'000'000'000LL);
        if (!v || *v == 0)
            in_.fail("face vertex " + text::quoted(word) + ": the " + what +
                     " index must be a whole number, 1-based or negative (relative), not 0");
        if (*v > 0)
            return static_cast<long>(*v - 1); // checked against the counts at the end: files may refer ahead
        const long resolved = static_cast<long>(defined) + static_cast<long>(*v);
        if (resolved < 0)
            in_.fail("face vertex " + text::quoted(word) + ": relative " + what + " index " + std::to_string(*v) +
                     " goes before the first one (" + std::to_string(defined) + " defined so far)");
        return resolved;
    }

    Corner corner(std::string_view word) {
        std::string_view parts[3];
        std::size_t count = 0;
        for (std::size_t start = 0;; ++count) {
            const std::size_t slash = word.find('/', start);
            if (count == 3)
                in_.fail("face vertex " + text::quoted(word) + " has more than 3 parts (v/vt/vn)");
            parts[count] = word.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
            if (slash == std::string_view::npos)
                break;
            start = slash + 1;
        }
        if (parts[0].empty())
            in_.fail("face vertex " + text::quoted(word) + " has no position index");
        Corner c;
        c.position = index(parts[0], obj_.positions.size(), "position");
        if (!parts[1].empty())
            c.texcoord = index(parts[1], obj_.texcoords.size(), "texture coordinate");
        if (!parts[2].empty())
            c.normal = index(parts[2], obj_.normals.size(), "normal");
        return c;
    }

    void face(bool polyline) {
        const auto& w = in_.words();
        if (w.size() < 3)
            in_.fail(std::string(polyline ? "a line" : "a face") + " needs at least 2 vertices, got " +
                     std::to_string(w.size() - 1));
        Statement s{obj_.corners.size(), w.size() - 1, in_.lineNumber(), polyline};
        for (std::size_t i = 1; i < w.size(); ++i)
            obj_.corners.push_back(corner(w[i]));
        obj_.statements.push_back(s);
    }

    TextLines in_;
    ObjFile obj_;
    std::size_t shortPositions_ = 0, padding_ = 0;
};

/// Numbers the points and lists the elements, with or without seams.
class ObjMeshBuilder {
public:
    ObjMeshBuilder(ObjFile obj, const TextLines& lines, const ObjOptions& options)
        : obj_(std::move(obj))
        , lines_(lines)
        , options_(options) {}

    LoadedMesh build() {
        checkIndices();
        options_.handleSeams ? numberSeamPoints() : numberFilePoints();
        elements();
        mesh_.warnings = std::move(obj_.warnings);
        return std::move(mesh_);
    }

private:
    void checkIndices() const {
        const auto check = [&](long i, std::size_t count, const Statement& s, const char* what, const char* key) {
            if (i >= static_cast<long>(count))
                lines_.failAt(s.line, std::string(what) + " index " + std::to_string(i + 1) + " is out of range: the " +
                                          "file has " + std::to_string(count) + " ('" + key + "' lines)");
        };
        for (const Statement& s : obj_.statements)
            for (std::size_t k = s.first; k < s.first + s.size; ++k) {
                const Corner& c = obj_.corners[k];
                check(c.position, obj_.positions.size(), s, "position", "v");
                check(c.texcoord, obj_.texcoords.size(), s, "texture coordinate", "vt");
                check(c.normal, obj_.normals.size(), s, "normal", "vn");
            }
    }

    bool anyCorner(long Corner::*field) const {
        return std::any_of(obj_.corners.begin(), obj_.corners.end(), [&](const Corner& c) { return c.*field >= 0; });
    }

    /// One point per position: normals summed over the corners then normalised, the first corner's texcoord.
    void numberFilePoints() {
        mesh_.points = obj_.positions;
        const std::size_t n = mesh_.points.size();
        const bool normals = anyCorner(&Corner::normal), texcoords = anyCorner(&Corner::texcoord);
        if (normals)
            mesh_.normals.assign(n, Vec3::Zero());
        if (texcoords)
            mesh_.texcoords.assign(n, Vec2::Zero());
        std::vector<bool> textured(texcoords ? n : 0, false);
        for (const Corner& c : obj_.corners) {
            const auto p = static_cast<std::size_t>(c.position);
            if (c.normal >= 0)
                mesh_.normals[p] += obj_.normals[static_cast<std::size_t>(c.normal)];
            if (c.texcoord >= 0 && !textured[p]) {
                mesh_.texcoords[p] = obj_.texcoords[static_cast<std::size_t>(c.texcoord)];
                textured[p] = true;
            }
        }
        for (Vec3& v : mesh_.normals)
            if (const double length = v.norm(); length > 0)
                v /= length;
        pointOf_ = [](const Corner& c) {
            return static_cast<Index>(c.position);
        };
    }

    /// One point per distinct (position, texcoord, normal), numbered by position, then texcoord, then normal.
    void numberSeamPoints() {
        std::vector<std::map<Corner, Index>> variants(obj_.positions.size());
        for (const Corner& c : obj_.corners)
            variants[static_cast<std::size_t>(c.position)].emplace(c, 0);
        const bool normals = anyCorner(&Corner::normal), texcoords = anyCorner(&Corner::texcoord);
        for (std::size_t p = 0; p < variants.size(); ++p)
            for (auto& [c, index] : variants[p]) {
                index = static_cast<Index>(mesh_.points.size());
                mesh_.points.push_back(obj_.positions[p]);
                mesh_.positionIndices.push_back(static_cast<Index>(p));
                if (normals)
                    mesh_.normals.push_back(
                        c.normal >= 0 ? obj_.normals[static_cast<std::size_t>(c.normal)].normalized() : Vec3::Zero());
                if (texcoords)
                    mesh_.texcoords.push_back(c.texcoord >= 0 ? obj_.texcoords[static_cast<std::size_t>(c.texcoord)]
                                                              : Vec2::Zero());
            }
        variants_ = std::move(variants);
        pointOf_ = [this](const Corner& c) {
            return variants_[static_cast<std::size_t>(c.position)].at(c);
        };
    }

    void addEdge(Index a, Index b) { mesh_.edges.push_back({std::min(a, b), std::max(a, b)}); }

    void element(const Statement& s) {
        std::vector<Index> v(s.size);
        for (std::size_t k = 0; k < s.size; ++k)
            v[k] = pointOf_(obj_.corners[s.first + k]);
        if (s.polyline) {
            for (std::size_t k = 1; k < v.size(); ++k)
                addEdge(v[k - 1], v[k]);
        } else if (v.size() == 2)
            addEdge(v[0], v[1]);
        else if (v.size() == 4 && !options_.triangulate)
            mesh_.quads.push_back({v[0], v[1], v[2], v[3]});
        else
            for (std::size_t j = 2; j < v.size(); ++j)
                mesh_.triangles.push_back({v[0], v[j - 1], v[j]});
    }

    /// The elements in file order, and a group for each run declared under one group and material.
    void elements() {
        for (std::size_t g = 0; g < obj_.groups.size(); ++g) {
            const std::size_t end = g + 1 < obj_.groups.size() ? obj_.groups[g + 1].statement : obj_.statements.size();
            const std::size_t before[3] = {mesh_.edges.size(), mesh_.triangles.size(), mesh_.quads.size()};
            for (std::size_t s = obj_.groups[g].statement; s < end; ++s)
                element(obj_.statements[s]);
            const auto close = [&](std::vector<PrimitiveGroup>& groups, std::size_t first, std::size_t now) {
                if (now > first)
                    groups.push_back({obj_.groups[g].group, obj_.groups[g].material, -1, first, now - first});
            };
            close(mesh_.edgeGroups, before[EdgeKind], mesh_.edges.size());
            close(mesh_.triangleGroups, before[TriangleKind], mesh_.triangles.size());
            close(mesh_.quadGroups, before[QuadKind], mesh_.quads.size());
        }
    }

    ObjFile obj_;
    const TextLines& lines_;
    ObjOptions options_;
    LoadedMesh mesh_;
    std::vector<std::map<Corner, Index>> variants_;
    std::function<Index(const Corner&)> pointOf_;
};

} // namespace

LoadedMesh readObj(const std::string& file, const ObjOptions& options) {
    ObjParser parser(file);
    ObjFile obj = parser.parse();
    return ObjMeshBuilder(std::move(obj), parser.lines(), options).build();
}

} // namespace flexgraph
