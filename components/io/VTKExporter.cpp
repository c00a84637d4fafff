/// VTKExporter: writes the points of a node's mechanical state (or given
/// positions) and the chosen cells of its topology to ParaView files, with
/// the state's velocities and chosen point and cell fields (SOFA's tag and
/// fields). Coordinates are in m, velocities in m/s; every number is written
/// in ASCII with full round-trip precision (Float64), so the output of a run
/// is deterministic.
///
/// Files, counting from N = 0: XML format `<base><N>.vtu` (VTK XML
/// UnstructuredGrid), legacy format `<base>_<N>.vtk` (VTK legacy
/// UNSTRUCTURED_GRID); with overwrite, `<base>.vtu` or `<base>.vtk`. A ParaView
/// collection `<base>.pvd` lists every file written with its simulated time.
/// It is written when the run ends, and as a checkpoint after the 1st, 2nd,
/// 4th, 8th, ... file, so that a run cut short still has one and the cost of
/// the collection stays linear in the number of files (rewriting it after
/// every file made 4x the steps cost 9 to 11x the time). Every file is
/// written atomically, inside the run's output folder (OutputPath.h).

#include <algorithm>
#include <bit>
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <set>

#include "components/topology/TopologyChoice.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/PathResolver.h"
#include "framework/core/Text.h"
#include "framework/io/AtomicFile.h"
#include "framework/io/OutputPath.h"
#include "framework/mechanics/Controller.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

namespace fs = std::filesystem;

/// VTK cell type codes.
constexpr std::uint8_t vtkLine = 3, vtkTriangle = 5, vtkQuad = 9, vtkTetra = 10, vtkHexahedron = 12;

/// The VTK names of a value type: XML array type, legacy type, number of components.
struct VtkName {
    const char* xml = nullptr;
    const char* legacy = nullptr;
    int components = 1;
};
template <class T>
constexpr VtkName vtkName{};
template <>
constexpr VtkName vtkName<double>{"Float64", "double", 1};
template <>
constexpr VtkName vtkName<Vec3>{"Float64", "double", 3};
template <>
constexpr VtkName vtkName<Index>{"UInt32", "unsigned_int", 1};
template <>
constexpr VtkName vtkName<std::int64_t>{"Int64", "long", 1};
template <>
constexpr VtkName vtkName<std::uint8_t>{"UInt8", "unsigned_char", 1};

void appendValue(std::string& out, double v) {
    text::appendDouble(out, v);
}
void appendValue(std::string& out, const Vec3& v) {
    for (int k = 0; k < 3; ++k) {
        if (k > 0)
            out += ' ';
        text::appendDouble(out, v[k]);
    }
}
template <std::integral T>
void appendValue(std::string& out, T v) {
    out += std::to_string(v);
}

/// One data array as text, one tuple per line.
struct Array {
    std::string name;
    const char* xmlType = "";
    const char* legacyType = "";
    int components = 1;
    std::size_t count = 0; ///< number of tuples
    std::string values;
};

template <class T>
Array makeArray(std::string name, const std::vector<T>& values) {
    constexpr VtkName type = vtkName<T>;
    static_assert(type.xml != nullptr, "no VTK type for this value type");
    Array a{std::move(name), type.xml, type.legacy, type.components, values.size(), {}};
    for (const T& v : values) {
        appendValue(a.values, v);
        a.values += '\n';
    }
    return a;
}

/// A value type the framework has Data fields of (std::vector<int> has none yet).
template <class T>
concept FieldValue = requires(const T& v, std::string& s) {
    ValueTraits<T>::print(v, s);
};

using ArrayReader = std::function<Array(const std::string& name)>;

/// Sets `reader` if `field` holds a std::vector<T>.
template <class T>
bool bindReader(const BaseData& field, ArrayReader& reader) {
    if constexpr (FieldValue<std::vector<T>>) {
        if (const auto* d = dynamic_cast<const Data<std::vector<T>>*>(&field)) {
            reader = [d](const std::string& name) {
                return makeArray(name, d->value());
            };
            return true;
        }
    }
    return false;
}

/// A field named in pointsDataFields or cellsDataFields.
struct ExportedField {
    std::string name;  ///< the array's name in the files
    std::string where; ///< the entry as written, for messages
    ArrayReader read;
};

/// Cells in VTK's layout: connectivity, cumulative end offsets, type codes.
struct Cells {
    std::vector<std::int64_t> connectivity;
    std::vector<std::int64_t> offsets;
    std::vector<std::uint8_t> types;
    std::size_t pointsUsed = 0; ///< one past the largest point index
};

template <class Element>
void addCells(Cells& cells, const std::vector<Element>& elements, std::uint8_t type, const char* what,
              std::size_t points) {
    for (std::size_t k = 0; k < elements.size(); ++k) {
        for (Index i : elements[k]) {
            if (!indexBelow(i, points))
                throw ComponentError(std::string(what) + ": element " + std::to_string(k) + " uses point " +
                                     std::to_string(i) + " but only " + std::to_string(points) + " points are written");
            cells.connectivity.push_back(i);
            cells.pointsUsed = std::max<std::size_t>(cells.pointsUsed, i + 1);
        }
        cells.offsets.push_back(static_cast<std::int64_t>(cells.connectivity.size()));
        cells.types.push_back(type);
    }
}

/// What one file holds.
struct Snapshot {
    std::vector<Vec3> points;
    std::vector<Array> pointData, cellData;
};

std::string xmlEscaped(std::string_view s) {
    std::string out;
    for (char c : s)
        out += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '"' ? "&quot;" : std::string(1, c);
    return out;
}

void appendDataArray(std::string& out, const Array& a) {
    out += "        <DataArray type=\"" + std::string(a.xmlType) + "\" Name=\"" + xmlEscaped(a.name) + "\"";
    if (a.components > 1)
        out += " NumberOfComponents=\"" + std::to_string(a.components) + "\"";
    out += " format=\"ascii\">\n" + a.values + "        </DataArray>\n";
}

void appendXmlSection(std::string& out, const char* tag, const std::vector<Array>& arrays) {
    if (arrays.empty())
        return;
    out += "      <" + std::string(tag) + ">\n";
    for (const Array& a : arrays)
        appendDataArray(out, a);
    out += "      </" + std::string(tag) + ">\n";
}

std::string vtuText(const Snapshot& s, const Cells& c) {
    std::string out = "<?xml version=\"1.0\"?>\n"
                      "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
                      "byte_order=\"LittleEndian\">\n  <UnstructuredGrid>\n";
    out += "    <Piece NumberOfPoints=\"" + std::to_string(s.points.size()) + "\" NumberOfCells=\"" +
           std::to_string(c.types.size()) + "\">\n";
    appendXmlSection(out, "PointData", s.pointData);
    appendXmlSection(out, "CellData", s.cellData);
    out += "      <Points>\n";
    appendDataArray(out, makeArray("Points", s.points));
    out += "      </Points>\n      <Cells>\n";
    appendDataArray(out, makeArray("connectivity", c.connectivity));
    appendDataArray(out, makeArray("offsets", c.offsets));
    appendDataArray(out, makeArray("types", c.types));
    out += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
    return out;
}

/// As FIELD arrays, which readers load all of (they load one SCALARS and one VECTORS by default).
void appendLegacyData(std::string& out, const char* section, std::size_t count, const std::vector<Array>& arrays) {
    if (arrays.empty())
        return;
    out += std::string(section) + " " + std::to_string(count) + "\nFIELD FieldData " + std::to_string(arrays.size()) +
           "\n";
    for (const Array& a : arrays)
        out += a.name + " " + std::to_string(a.components) + " " + std::to_string(a.count) + " " + a.legacyType + "\n" +
               a.values;
}

std::string legacyText(const Snapshot& s, const Cells& c, double time) {
    std::string out = "# vtk DataFile Version 3.0\nflexgraph VTKExporter, t = ";
    text::appendDouble(out, time);
    out += " s\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " + std::to_string(s.points.size()) + " double\n" +
           makeArray("", s.points).values;
    const std::size_t n = c.types.size();
    if (n > 0) {
        out += "CELLS " + std::to_string(n) + " " + std::to_string(n + c.connectivity.size()) + "\n";
        for (std::size_t k = 0; k < n; ++k) {
            const std::int64_t begin = k == 0 ? 0 : c.offsets[k - 1];
            out += std::to_string(c.offsets[k] - begin);
            for (std::int64_t i = begin; i < c.offsets[k]; ++i)
                out += " " + std::to_string(c.connectivity[static_cast<std::size_t>(i)]);
            out += '\n';
        }
        out += "CELL_TYPES " + std::to_string(n) + "\n" + makeArray("", c.types).values;
    }
    appendLegacyData(out, "POINT_DATA", s.points.size(), s.pointData);
    appendLegacyData(out, "CELL_DATA", n, s.cellData);
    return out;
}

/// The files written so far (absolute paths) and their simulated times (s).
using Collection = std::vector<std::pair<fs::path, double>>;

std::string pvdText(const Collection& entries, const fs::path& folder) {
    std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                      "byte_order=\"LittleEndian\">\n  <Collection>\n";
    for (const auto& [file, time] : entries) {
        out += "    <DataSet timestep=\"";
        text::appendDouble(out, time);
        out += "\" group=\"\" part=\"0\" file=\"" + xmlEscaped(file.lexically_relative(folder).generic_string()) +
               "\"/>\n";
    }
    out += "  </Collection>\n</VTKFile>\n";
    return out;
}

/// See the file comment.
class VTKExporter final : public Controller {
public:
    Data<FilePath> d_filename{this, "filename", FilePath(),
                              "output base name ('.vtu'/'.vtk' dropped), relative to the run's output folder and "
                              "inside it; default: the component's name",
                              rules::outputFile()};
    Data<bool> d_xmlFormat{this, "XMLformat", true,
                           "true: VTK XML UnstructuredGrid (.vtu), false: legacy VTK (.vtk); ASCII"};
    Data<std::vector<Vec3>> d_position{this, "position", std::vector<Vec3>(),
                                       "points to write (m); default: the state's positions"};
    Data<bool> d_edges{this, "edges", true, "write the topology's edges (VTK lines)"};
    Data<bool> d_triangles{this, "triangles", false, "write the topology's triangles"};
    Data<bool> d_quads{this, "quads", false, "write the topology's quads"};
    Data<bool> d_tetras{this, "tetras", false, "write the topology's tetrahedra"};
    Data<bool> d_hexas{this, "hexas", false, "write the topology's hexahedra"};
    Data<std::vector<std::string>> d_pointsDataFields{
        this, "pointsDataFields", std::vector<std::string>(),
        "point data, '[name=]object.field': lists of scalars, Vec3 or integers, one per point"};
    Data<std::vector<std::string>> d_cellsDataFields{
        this, "cellsDataFields", std::vector<std::string>(),
        "cell data, '[name=]object.field', one value per cell (edges ... hexas, in that order)"};
    Data<unsigned> d_exportEvery{this, "exportEveryNumberOfSteps", 0, "write a file every N steps (0: never)"};
    Data<bool> d_exportAtBegin{this, "exportAtBegin", false, "write a file when the run starts"};
    Data<bool> d_exportAtEnd{this, "exportAtEnd", false, "write a file when the run ends"};
    Data<bool> d_overwrite{this, "overwrite", false, "write every export to one unnumbered file"};
    Link<MechanicalState> l_state{this, "mstate", "state giving points and velocities; default: the one in context",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "topology giving the cells; default: the one in context", "Topology"};

    void init(InitContext& ctx) override {
        (void)baseName(); // checks the file name
        resolveSources(ctx);
        cells_ = buildCells(currentPoints().size());
        pointFields_.clear();
        cellFields_.clear();
        for (const std::string& entry : d_pointsDataFields.value())
            pointFields_.push_back(resolveField(ctx, entry, "pointsDataFields"));
        for (const std::string& entry : d_cellsDataFields.value())
            cellFields_.push_back(resolveField(ctx, entry, "cellsDataFields"));
        checkNames();
        (void)snapshot(); // checks the sizes of the fields now
        fileCount_ = 0;
        collection_.clear();
    }

    void onSimulationStart(const StepInfo& info) override {
        if (d_exportAtBegin.value())
            write(info);
    }
    void onEndStep(const StepInfo& info) override {
        const unsigned every = d_exportEvery.value();
        if (every > 0 && info.step % every == 0)
            write(info);
    }
    void onSimulationEnd(const StepInfo& info) override {
        if (d_exportAtEnd.value())
            write(info);
        if (!collection_.empty())
            writeCollection(info);
    }

private:
    void resolveSources(InitContext& ctx) {
        usePosition_ = d_position.isSet(); // written or linked
        state_ = l_state.get();
        if (state_ == nullptr && !usePosition_)
            state_ = findInContext<MechanicalState>(*node(), "mechanical state");
        if (state_ != nullptr)
            ctx.require(*state_);
        topology_ = l_topology.get();
        if (topology_ != nullptr)
            ctx.require(*topology_);
        else
            topology_ = topologyInContext(ctx);
        if (!usePosition_ && state_ == nullptr && (topology_ == nullptr || topology_->points().empty()))
            throw ComponentError("no points to write: set position, or put the exporter beside a "
                                 "MechanicalObject or a topology with points");
        writesVelocity_ = !usePosition_ && state_ != nullptr && isPointKind(state_->kind());
        const bool anyCells =
            d_edges.value() || d_triangles.value() || d_quads.value() || d_tetras.value() || d_hexas.value();
        if (topology_ == nullptr && anyCells)
            ctx.diagnostics().notice(location(), path(),
                                     "no topology in this node or its ancestors: writing points only");
    }

    /// The topology of the nearest node holding any. When it holds several
    /// (SOFA takes the first), they must agree on what this exporter writes:
    /// the chosen cells, and the points when they come from the topology.
    Topology* topologyInContext(InitContext& ctx) const {
        const std::vector<Topology*> all = topologiesOfNearestNode(ctx, *node(), false);
        if (all.empty())
            return nullptr;
        const bool pointsFromTopology = !usePosition_ && state_ == nullptr;
        for (const Topology* other : all) {
            std::string differ;
            const auto check = [&](bool written, bool same, const char* what) {
                if (written && !same)
                    differ += (differ.empty() ? "" : ", ") + std::string(what);
            };
            const Topology& first = *all.front();
            check(pointsFromTopology, other->points() == first.points(), "points");
            check(d_edges.value(), other->edges() == first.edges(), "edges");
            check(d_triangles.value(), other->triangles() == first.triangles(), "triangles");
            check(d_quads.value(), other->quads() == first.quads(), "quads");
            check(d_tetras.value(), other->tetrahedra() == first.tetrahedra(), "tetrahedra");
            check(d_hexas.value(), other->hexahedra() == first.hexahedra(), "hexahedra");
            if (!differ.empty())
                throw ComponentError("node " + all.front()->node()->path() + " has more than one topology (" +
                                     componentNames(all) + ") and they differ in what this exporter writes (" + differ +
                                     "); choose one with a link");
        }
        return all.front();
    }

    std::vector<Vec3> currentPoints() const {
        if (usePosition_)
            return d_position.value();
        if (state_ != nullptr)
            return state_->centers();
        return topology_->points();
    }

    Cells buildCells(std::size_t points) const {
        Cells c;
        if (topology_ == nullptr)
            return c;
        if (d_edges.value())
            addCells(c, topology_->edges(), vtkLine, "edges", points);
        if (d_triangles.value())
            addCells(c, topology_->triangles(), vtkTriangle, "triangles", points);
        if (d_quads.value())
            addCells(c, topology_->quads(), vtkQuad, "quads", points);
        if (d_tetras.value())
            addCells(c, topology_->tetrahedra(), vtkTetra, "tetras", points);
        if (d_hexas.value())
            addCells(c, topology_->hexahedra(), vtkHexahedron, "hexas", points);
        return c;
    }

    /// "[name=]object.field", with SOFA's optional '@' before the path.
    ExportedField resolveField(InitContext& ctx, const std::string& entry, const char* list) {
        ExportedField f{{}, std::string(list) + " entry '" + entry + "'", {}};
        std::string path = entry;
        if (const std::size_t eq = path.find('='); eq != std::string::npos) {
            f.name = path.substr(0, eq);
            path.erase(0, eq + 1);
        }
        if (path.starts_with('@'))
            path.erase(0, 1);
        std::string why;
        const BaseData* field = paths::findField(*node(), path, why);
        if (field == nullptr)
            throw ComponentError(f.where + ": " + why);
        if (f.name.empty())
            f.name = path.substr(path.rfind('.') + 1); // SOFA: the field's name
        if (auto* owner = dynamic_cast<Component*>(field->owner()); owner != nullptr && owner != this)
            ctx.require(*owner); // its outputs are computed in its init
        if (!bindReader<double>(*field, f.read) && !bindReader<Vec3>(*field, f.read) &&
            !bindReader<Index>(*field, f.read) && !bindReader<int>(*field, f.read))
            throw ComponentError(f.where + ": '" + field->name() + "' is a " + field->typeName() +
                                 "; only lists of scalars, Vec3, indices or integers can be written");
        return f;
    }

    /// Array names are unique within point data and within cell data.
    void checkNames() const {
        std::set<std::string> names{writesVelocity_ ? "velocity" : ""};
        for (const ExportedField& f : pointFields_)
            if (!names.insert(f.name).second)
                throw ComponentError(f.where + ": another point array is named '" + f.name + "'");
        names.clear();
        for (const ExportedField& f : cellFields_)
            if (!names.insert(f.name).second)
                throw ComponentError(f.where + ": another cell array is named '" + f.name + "'");
    }

    Array velocities() const {
        std::vector<double> v(static_cast<std::size_t>(state_->dofCount()), 0.0);
        state_->writeVelocities(v.data());
        // Points are written in 3-D: a Vec1 velocity is (v, 0, 0), a Vec2 one (vx, vy, 0).
        const std::size_t n = static_cast<std::size_t>(dofSize(state_->kind()));
        std::vector<Vec3> perPoint(static_cast<std::size_t>(state_->size()), Vec3::Zero());
        for (std::size_t i = 0; i < perPoint.size(); ++i)
            for (std::size_t c = 0; c < n; ++c)
                perPoint[i][static_cast<int>(c)] = v[n * i + c];
        return makeArray("velocity", perPoint);
    }

    static Array readField(const ExportedField& f, std::size_t expected, const char* what) {
        Array a = f.read(f.name);
        if (a.count != expected)
            throw ComponentError(f.where + ": " + std::to_string(a.count) + " values but " + std::to_string(expected) +
                                 " " + what + " are written");
        return a;
    }

    /// The current values; throws ComponentError when a size no longer matches.
    Snapshot snapshot() const {
        Snapshot s;
        s.points = currentPoints();
        if (s.points.size() < cells_.pointsUsed)
            throw ComponentError("the cells use " + std::to_string(cells_.pointsUsed) + " points but only " +
                                 std::to_string(s.points.size()) + " points are written");
        if (writesVelocity_)
            s.pointData.push_back(velocities());
        for (const ExportedField& f : pointFields_)
            s.pointData.push_back(readField(f, s.points.size(), "points"));
        for (const ExportedField& f : cellFields_)
            s.cellData.push_back(readField(f, cells_.types.size(), "cells"));
        return s;
    }

    /// The file name without its .vtu/.vtk extension (the component's name by
    /// default), relative to the output folder; throws when it would leave it.
    std::string baseName() const {
        std::string name = d_filename.value().text.empty() ? this->name() : d_filename.value().text;
        if (name.ends_with(".vtu") || name.ends_with(".vtk"))
            name.resize(name.size() - 4);
        if (const std::string why = outputPathViolation(name); !why.empty())
            throw ComponentError("the output base name '" + name + "' " + why);
        return name;
    }

    /// The output path without extension, in the output folder.
    fs::path basePath(const StepInfo& info) const {
        return fs::absolute(insideOutputFolder(fs::path(info.outputDirectory), baseName())).lexically_normal();
    }

    fs::path dataFile(const fs::path& base) const {
        const bool xml = d_xmlFormat.value();
        std::string name = base.filename().string();
        if (!d_overwrite.value())
            name += (xml ? "" : "_") + std::to_string(fileCount_);
        return base.parent_path() / (name + (xml ? ".vtu" : ".vtk"));
    }

    void write(const StepInfo& info) {
        if (info.outputDirectory.empty())
            return; // the run writes no outputs (StepInfo::outputDirectory)
        Snapshot s;
        try {
            s = snapshot();
        } catch (const ComponentError& e) {
            throw ComponentError(path() + ": " + e.what());
        }
        const fs::path base = basePath(info);
        ensureWritableDirectory(base.parent_path().string());
        const fs::path file = dataFile(base);
        // One file per export: synced once, when the run's outputs are committed.
        writeFileAtomically(file.string(), d_xmlFormat.value() ? vtuText(s, cells_) : legacyText(s, cells_, info.time),
                            Durability::AtCommit);
        ++fileCount_;
        if (d_overwrite.value())
            collection_.clear();
        collection_.emplace_back(file, info.time);
        if (std::has_single_bit(collection_.size()) && !d_overwrite.value())
            writeCollection(info); // a checkpoint
    }

    void writeCollection(const StepInfo& info) const {
        const fs::path base = basePath(info);
        const fs::path pvd = base.parent_path() / (base.filename().string() + ".pvd");
        writeFileAtomically(pvd.string(), pvdText(collection_, base.parent_path()));
    }

    MechanicalState* state_ = nullptr;
    Topology* topology_ = nullptr;
    bool usePosition_ = false;
    bool writesVelocity_ = false;
    Cells cells_;
    std::vector<ExportedField> pointFields_, cellFields_;
    unsigned fileCount_ = 0;
    Collection collection_;
};

const bool registered = registerComponent<VTKExporter>(
    {.tag = "VTKExporter",
     .description = "Writes the points, cells and chosen fields of a mesh to ParaView files "
                    "(.vtu or legacy .vtk, and a .pvd collection)"});

} // namespace
} // namespace flexgraph
