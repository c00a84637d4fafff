#include "components/topology/SparseGridTopology.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "components/loader/MeshFile.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

constexpr const char* axisName[3] = {"x", "y", "z"};
constexpr double maxNodes = 10'000'000;

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The corners of cell (x, y, z) in RegularGridTopology's order.
std::array<std::array<Index, 3>, 8> cellCorners(Index x, Index y, Index z) {
    return {{{x, y, z},
             {x + 1, y, z},
             {x + 1, y + 1, z},
             {x, y + 1, z},
             {x, y, z + 1},
             {x + 1, y, z + 1},
             {x + 1, y + 1, z + 1},
             {x, y + 1, z + 1}}};
}

} // namespace

SparseGridTopology::SparseGridTopology() {
    addAlias(d_fileTopology, "filename");
}

ClosedSurface SparseGridTopology::readSurface() {
    if (!d_fileTopology.isSet())
        return makeClosedSurface(d_position.value(), d_triangles.value(), d_quads.value(),
                                 "the surface given by position, triangles and quads");
    for (const BaseData* field : {static_cast<const BaseData*>(&d_position), static_cast<const BaseData*>(&d_triangles),
                                  static_cast<const BaseData*>(&d_quads)})
        if (field->isSet())
            throw ComponentError("'" + field->name() + "' is given and fileTopology too: give the surface one way");
    if (!l_src.empty())
        throw ComponentError("give fileTopology or src, not both");
    return readSurfaceFile(d_fileTopology.value());
}

ClosedSurface SparseGridTopology::readSurfaceFile(const FilePath& path) const {
    const std::string file = resolveFile(path);
    if (endsWith(file, ".raw") || endsWith(file, ".voxel"))
        throw ComponentError("voxel files (" + file + ") are not supported: give a closed surface mesh");
    LoadedMesh mesh;
    try {
        mesh = readMeshFile(file);
    } catch (const std::runtime_error& e) {
        throw ComponentError(e.what());
    }
    return makeClosedSurface(std::move(mesh.points), mesh.triangles, mesh.quads, file);
}

GridBox SparseGridTopology::chooseGrid(const std::vector<ClosedSurface>& surfaces) {
    GridBox box;
    if (d_min.isSet() != d_max.isSet())
        throw ComponentError("give min and max together (or neither: the surface's bounding box)");
    if (d_min.isSet()) {
        box.lo = d_min.value();
        box.hi = d_max.value();
    } else { // SOFA's default: the bounding box, widened by 1 % of its size each way
        Vec3 lo = surfaces.front().points[0], hi = lo;
        for (const ClosedSurface& surface : surfaces)
            for (const Vec3& p : surface.points) {
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
        const Vec3 margin = (hi - lo) / 100;
        box.lo = lo - margin;
        box.hi = hi + margin;
    }
    const std::vector<Index>& n = d_n.value();
    box.n = {n[0], n[1], n[2]};
    for (int a = 0; a < 3; ++a) {
        if (!(box.lo[a] < box.hi[a]))
            throw ComponentError("min " + printValue(box.lo[a]) + " must be below max " + printValue(box.hi[a]) +
                                 " along " + axisName[a] + (d_min.isSet() ? "" : " (the surface is flat there)"));
        if (d_cellWidth.value() > 0) {
            if (d_n.isSet())
                throw ComponentError("set either n or cellWidth, not both");
            const double count = std::ceil((box.hi[a] - box.lo[a]) / d_cellWidth.value()) + 1;
            if (!(count <= maxNodes))
                throw ComponentError("cellWidth " + printValue(d_cellWidth.value()) + " m gives " + printValue(count) +
                                     " nodes along " + axisName[a]);
            box.n[a] = static_cast<Index>(std::max(count, 2.0));
        }
        if (box.n[a] < 2)
            throw ComponentError("n = " + printValue(n) + ": every axis needs at least 2 nodes (" + axisName[a] +
                                 " has " + std::to_string(box.n[a]) + "); SOFA would silently use 2");
    }
    if (double(box.n[0]) * box.n[1] * box.n[2] > maxNodes)
        throw ComponentError("n = " + printValue(n) + " makes more than 10 million grid nodes");
    return box;
}

/// Numbers the kept cells' nodes in increasing x, then y, then z, and lists
/// the boundary cells, then the inside ones.
void SparseGridTopology::keepCells(const std::vector<CellKind>& kinds) {
    const GridBox& box = grid();
    const std::array<Index, 3> c = box.cellsPerAxis();
    kinds_.clear();
    regularCells_.clear();
    for (CellKind wanted : {CellKind::Boundary, CellKind::Inside}) {
        if (wanted == CellKind::Boundary && d_onlyInsideCells.value())
            continue;
        for (std::size_t cell = 0; cell < kinds.size(); ++cell)
            if (kinds[cell] == wanted) {
                kinds_.push_back(wanted);
                regularCells_.push_back(cell);
            }
    }
    const auto nodeOf = [&](const std::array<Index, 3>& ijk) {
        return ijk[0] + std::size_t(box.n[0]) * (ijk[1] + std::size_t(box.n[1]) * ijk[2]);
    };
    std::vector<Index> number(std::size_t(box.n[0]) * box.n[1] * box.n[2], 0); // 0: unused, else 1 + number
    for (std::size_t cell : regularCells_)
        for (const auto& ijk :
             cellCorners(Index(cell % c[0]), Index(cell / c[0] % c[1]), Index(cell / (std::size_t(c[0]) * c[1]))))
            number[nodeOf(ijk)] = 1;
    std::vector<Vec3> points;
    for (Index i = 0; i < box.n[0]; ++i)
        for (Index j = 0; j < box.n[1]; ++j)
            for (Index k = 0; k < box.n[2]; ++k)
                if (Index& slot = number[nodeOf({i, j, k})]; slot != 0) {
                    points.push_back(box.node(i, j, k));
                    slot = Index(points.size());
                }
    std::vector<Hexahedron> hexahedra;
    hexahedra.reserve(regularCells_.size());
    for (std::size_t cell : regularCells_) {
        Hexahedron h;
        const auto corners =
            cellCorners(Index(cell % c[0]), Index(cell / c[0] % c[1]), Index(cell / (std::size_t(c[0]) * c[1])));
        for (int v = 0; v < 8; ++v)
            h[v] = number[nodeOf(corners[v])] - 1;
        hexahedra.push_back(h);
    }
    d_position.setValue(std::move(points));
    d_hexahedra.setValue(std::move(hexahedra));
}

/// The cells' faces (in RegularGridTopology's orientation: normal to z, y,
/// x) and grid lines, each listed once, in order of first appearance.
void SparseGridTopology::listFacesAndEdges() {
    static constexpr int faces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                        {3, 2, 6, 7}, {0, 3, 7, 4}, {1, 2, 6, 5}};
    static constexpr int lines[12][2] = {{0, 1}, {3, 2}, {4, 5}, {7, 6}, {0, 3}, {1, 2},
                                         {4, 7}, {5, 6}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    std::vector<Quad> quads;
    std::vector<Edge> edges;
    std::map<Quad, bool> seenFaces;
    std::map<Edge, bool> seenLines;
    for (const Hexahedron& h : d_hexahedra.value()) {
        for (const auto& f : faces) {
            const Quad q{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
            Quad key = q;
            std::sort(key.begin(), key.end());
            if (seenFaces.emplace(key, true).second)
                quads.push_back(q);
        }
        for (const auto& l : lines) {
            const Edge e{h[l[0]], h[l[1]]};
            if (seenLines.emplace(Edge{std::min(e[0], e[1]), std::max(e[0], e[1])}, true).second)
                edges.push_back(e);
        }
    }
    d_quads.setValue(std::move(quads));
    d_edges.setValue(std::move(edges));
    d_triangles.setValue({});
}

std::vector<ClosedSurface> SparseGridTopology::readSurfaces() {
    if (!d_fileTopology.isSet() && !d_position.isSet() && l_src.empty())
        throw ComponentError("no surface: give fileTopology (alias filename), or position with triangles or quads "
                             "(e.g. src=\"@loader\")");
    std::vector<ClosedSurface> surfaces;
    surfaces.push_back(readSurface());
    return surfaces;
}

void SparseGridTopology::init(InitContext&) {
    const std::vector<ClosedSurface> surfaces = readSurfaces();
    buildLevels(chooseGrid(surfaces), surfaces);
    keepCells(levels_.front().voxels.kinds);
    const GridBox& box = grid();
    if (kinds_.empty())
        throw ComponentError(std::string("no cell kept: the surface meets no cell of the grid between min (") +
                             printValue(box.lo) + ") and max (" + printValue(box.hi) + ")" +
                             (d_onlyInsideCells.value() ? " or has none wholly inside (onlyInsideCells)" : ""));
    listFacesAndEdges();
    d_min.setValue(box.lo); // as SOFA does, so that @grid.min and @grid.max show the box used
    d_max.setValue(box.hi);
    d_n.setValue({box.n[0], box.n[1], box.n[2]});
}

SparseGridTopology::Voxels SparseGridTopology::finestVoxels(const GridBox& finest,
                                                            const std::vector<ClosedSurface>& surfaces) const {
    Voxels v;
    v.kinds = voxelizeClosedSurface(finest, surfaces.front());
    v.stiffness.resize(v.kinds.size());
    for (std::size_t c = 0; c < v.kinds.size(); ++c)
        v.stiffness[c] = v.kinds[c] == CellKind::Outside  ? 0.0
                         : v.kinds[c] == CellKind::Inside ? 1.0
                         : d_fillWeighted.value()         ? 0.5
                                                          : 1.0;
    v.mass = v.stiffness;
    return v;
}

/// A cell is Inside when its 8 sub-cells are, Outside when they are, else
/// Boundary; its coefficients are the mean of its sub-cells', as SOFA builds
/// the levels from the finest.
SparseGridTopology::Voxels SparseGridTopology::coarsened(const GridBox& coarse, const GridBox& fine,
                                                         const Voxels& sub) {
    Voxels v;
    const std::size_t count = coarse.cellCount();
    v.kinds.resize(count);
    v.stiffness.resize(count);
    v.mass.resize(count);
    const std::array<Index, 3> c = coarse.cellsPerAxis();
    for (Index k = 0; k < c[2]; ++k)
        for (Index j = 0; j < c[1]; ++j)
            for (Index i = 0; i < c[0]; ++i) {
                int inside = 0, outside = 0;
                double stiffness = 0, mass = 0;
                for (int child = 0; child < 8; ++child) {
                    const std::size_t f =
                        fine.cell(2 * i + (child & 1), 2 * j + (child >> 1 & 1), 2 * k + (child >> 2 & 1));
                    inside += sub.kinds[f] == CellKind::Inside;
                    outside += sub.kinds[f] == CellKind::Outside;
                    stiffness += sub.stiffness[f];
                    mass += sub.mass[f];
                }
                const std::size_t cell = coarse.cell(i, j, k);
                v.kinds[cell] = inside == 8 ? CellKind::Inside : outside == 8 ? CellKind::Outside : CellKind::Boundary;
                v.stiffness[cell] = stiffness / 8;
                v.mass[cell] = mass / 8;
            }
    return v;
}

void SparseGridTopology::buildLevels(const GridBox& grid, const std::vector<ClosedSurface>& surfaces) {
    const int finer = d_nbVirtualFinerLevels.value();
    levels_.assign(std::size_t(finer) + 1, Level{});
    for (int level = 0; level <= finer; ++level) {
        GridBox& g = levels_[std::size_t(level)].grid;
        g = grid;
        double nodes = 1;
        for (int a = 0; a < 3; ++a) {
            g.n[a] = (grid.n[a] - 1) * (Index(1) << level) + 1;
            nodes *= double(g.n[a]);
        }
        if (!(nodes <= maxNodes))
            throw ComponentError("nbVirtualFinerLevels = " + std::to_string(finer) + ": level " +
                                 std::to_string(level) + " has more than 10 million grid nodes");
    }
    levels_.back().voxels = finestVoxels(levels_.back().grid, surfaces);
    for (int level = finer - 1; level >= 0; --level) {
        Level& coarse = levels_[std::size_t(level)];
        const Level& fine = levels_[std::size_t(level) + 1];
        coarse.voxels = coarsened(coarse.grid, fine.grid, fine.voxels);
    }
}

std::vector<double> SparseGridTopology::keptCoefficients(Coefficient which) const {
    const Voxels& v = levels_.front().voxels;
    std::vector<double> out(regularCells_.size());
    for (std::size_t h = 0; h < out.size(); ++h)
        out[h] = (which == Coefficient::Stiffness ? v.stiffness : v.mass)[regularCells_[h]];
    return out;
}

double SparseGridTopology::finerCoefficient(Coefficient which, std::size_t h, int level,
                                            const std::array<int, 3>& sub) const {
    if (level < 0 || level > virtualFinerLevels())
        throw std::out_of_range("finer coefficient: level " + std::to_string(level) + " of " +
                                std::to_string(virtualFinerLevels()));
    const std::array<Index, 3> c = grid().cellsPerAxis();
    const std::size_t cell = regularCells_.at(h);
    const std::array<std::size_t, 3> coarse{cell % c[0], cell / c[0] % c[1], cell / (std::size_t(c[0]) * c[1])};
    const std::size_t scale = std::size_t(1) << level;
    std::array<Index, 3> fine{};
    for (int a = 0; a < 3; ++a) {
        if (sub[a] < 0 || std::size_t(sub[a]) >= scale)
            throw std::out_of_range("finer coefficient: sub-cell index " + std::to_string(sub[a]));
        fine[a] = Index(coarse[a] * scale + std::size_t(sub[a]));
    }
    const Level& l = levels_[std::size_t(level)];
    const std::size_t index = l.grid.cell(fine[0], fine[1], fine[2]);
    return (which == Coefficient::Stiffness ? l.voxels.stiffness : l.voxels.mass)[index];
}

namespace {
const bool registered = registerComponent<SparseGridTopology>(
    {.tag = "SparseGridTopology",
     .description = "The hexahedra of a regular grid that meet or lie inside a closed surface mesh (voxelised)",
     .aliases = {"SparseGrid"}});
} // namespace

} // namespace flexgraph
