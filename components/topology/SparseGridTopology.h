#pragma once
/// SparseGridTopology (SOFA's tag and fields): the cells of a regular grid
/// (RegularGridTopology's n, min, max, cellWidth; node (i, j, k) at
/// min + (i dx, j dy, k dz), m) that meet or lie inside a closed surface mesh,
/// read from `fileTopology` or given as `position` with `triangles` and/or
/// `quads` (e.g. from a loader by src). Cells are classified by
/// SurfaceVoxelizer.h. As in SOFA: the box defaults to the surface's bounding
/// box widened by 1 % of its size on each side; the hexahedra list the
/// boundary cells first, then the inside cells, each group in grid order,
/// with RegularGridTopology's corner order; the nodes of the kept cells are
/// numbered in increasing x, then y, then z (SOFA sorts them by position).
/// After init `position` holds those nodes (as in SOFA, the field is input and
/// output), `quads` the cells' faces and `edges` their grid lines, each once;
/// `triangles` is emptied. A MechanicalObject in the node takes the nodes.
///
/// Coefficients (SOFA's stiffness and mass coefficients of a cell): with
/// nbVirtualFinerLevels L the surface is voxelised on the grid 2^L times
/// finer, and the levels above are built from it, as SOFA builds them: a
/// cell is inside when its 8 sub-cells are, outside when they are, else on
/// the boundary, and its coefficients are the mean of its sub-cells'. A cell
/// of the finest level weighs 1 inside, 0 outside and, on the boundary, 0.5
/// with fillWeighted, else 1 (SparseGridMultipleTopology weighs its regions
/// instead). SOFA's hexahedra scale their cells' stiffness and mass by these;
/// its non-uniform hexahedra integrate the finer levels' cells. The
/// hexahedra stay this grid's.

#include <array>
#include <vector>

#include "components/topology/SurfaceVoxelizer.h"
#include "framework/core/Data.h"
#include "framework/core/Link.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

class SparseGridTopology : public Topology {
public:
    Data<std::vector<Index>> d_n{this,
                                 "n",
                                 {2, 2, 2},
                                 "grid nodes along x, y, z: 3 numbers, each >= 2",
                                 {"3 numbers", [](const std::vector<Index>& n) {
                                      return n.size() == 3 ? std::string()
                                                           : "needs 3 numbers (nodes along x, y, z), got " +
                                                                 std::to_string(n.size());
                                  }}};
    Data<FilePath> d_fileTopology{this, "fileTopology", FilePath(),
                                  "the closed surface to voxelise: a mesh file (.obj, .off, .stl, .msh, .vtk, .vtu, "
                                  ".vtp) whose triangles and quads are used"};
    Data<Vec3> d_min{this, "min", Vec3::Zero(),
                     "lower corner of the grid (m); default: the surface's bounding box widened by 1 % each way"};
    Data<Vec3> d_max{this, "max", Vec3::Zero(), "upper corner of the grid (m); give min and max together"};
    Data<double> d_cellWidth{this, "cellWidth", 0.0,
                             "if > 0, n is ceil((max - min) / cellWidth) + 1 on each axis (then do not set n)",
                             rules::nonNegative<double>()};
    Data<int> d_nbVirtualFinerLevels{this, "nbVirtualFinerLevels", 0,
                                     "SOFA's virtual finer grids: the surface is also voxelised on grids 2, 4, ... "
                                     "2^levels times finer, whose cells NonUniformHexahedronFEMForceFieldAndMass "
                                     "integrates; the hexahedra stay this grid's (at most 6 levels)",
                                     rules::inRange<int>(0, 6)};
    Data<bool> d_fillWeighted{this, "fillWeighted", true,
                              "the finest cells' coefficients are 0.5 on the boundary and 1 inside; else all 1. "
                              "SOFA's hexahedra scale their cells' stiffness and mass by the coefficients"};
    Data<bool> d_onlyInsideCells{this, "onlyInsideCells", false, "keep the inside cells only, not the boundary ones"};
    Data<std::vector<Vec3>> d_position{this,
                                       "position",
                                       {},
                                       "in: the surface's points (m), with triangles and/or quads; out: the grid "
                                       "nodes of the kept cells"};
    Data<std::vector<Triangle>> d_triangles{this, "triangles", {}, "in: the surface's triangles; emptied at init"};
    Data<std::vector<Quad>> d_quads{this, "quads", {}, "in: the surface's quads; out: the faces of the kept cells"};
    Data<std::vector<Edge>> d_edges{this, "edges", {}, "the grid lines of the kept cells", {}, BaseData::Kind::Output};
    Data<std::vector<Hexahedron>> d_hexahedra{this, "hexahedra", {}, "the kept cells", {}, BaseData::Kind::Output};
    Link<Base> l_src{this, "src", "copy same-named fields (position, triangles, quads) from this object, e.g. a loader",
                     "object", BaseLink::Role::Source};

    SparseGridTopology();
    void init(InitContext& ctx) override;

    const std::vector<Vec3>& points() const override { return d_position.value(); }
    const std::vector<Edge>& edges() const override { return d_edges.value(); }
    const std::vector<Triangle>& triangles() const override { return d_triangles.value(); }
    const std::vector<Quad>& quads() const override { return d_quads.value(); }
    const std::vector<Tetrahedron>& tetrahedra() const override { return noTetrahedra_; }
    const std::vector<Hexahedron>& hexahedra() const override { return d_hexahedra.value(); }

    /// The regular grid the cells come from, after init.
    const GridBox& grid() const { return levels_.front().grid; }
    /// Per hexahedron: Boundary or Inside.
    const std::vector<CellKind>& cellKinds() const { return kinds_; }
    /// Per hexahedron: its cell number in the regular grid (GridBox::cell).
    const std::vector<std::size_t>& regularCells() const { return regularCells_; }
    /// Per hexahedron: SOFA's stiffness coefficient (see the top).
    std::vector<double> stiffnessCoefficients() const { return keptCoefficients(Coefficient::Stiffness); }
    /// Per hexahedron: SOFA's mass coefficient (see the top).
    std::vector<double> massCoefficients() const { return keptCoefficients(Coefficient::Mass); }

    /// The number of virtual finer levels voxelised at init.
    int virtualFinerLevels() const { return int(levels_.size()) - 1; }
    /// The stiffness coefficient of sub-cell `sub` (each index in
    /// [0, 2^level)) of hexahedron h at `level` (0 .. virtualFinerLevels())
    /// below this grid, sub-cell axes along the grid's x, y, z; 0 outside the
    /// surface. Level 0 is stiffnessCoefficients()[h].
    double finerStiffnessCoefficient(std::size_t h, int level, const std::array<int, 3>& sub) const {
        return finerCoefficient(Coefficient::Stiffness, h, level, sub);
    }
    /// The same for the mass coefficient.
    double finerMassCoefficient(std::size_t h, int level, const std::array<int, 3>& sub) const {
        return finerCoefficient(Coefficient::Mass, h, level, sub);
    }

protected:
    /// The cells of one level of the grid: per cell (GridBox::cell) its kind and coefficients.
    struct Voxels {
        std::vector<CellKind> kinds;
        std::vector<double> stiffness, mass;
    };

    /// The surfaces to voxelise; their bounding box is the grid's default box.
    virtual std::vector<ClosedSurface> readSurfaces();
    /// The closed surface of a mesh file (resolved as the scene's files are).
    ClosedSurface readSurfaceFile(const FilePath& file) const;
    /// The finest level's cells: each surface's voxels (here the one
    /// surface's, weighed by fillWeighted).
    virtual Voxels finestVoxels(const GridBox& finest, const std::vector<ClosedSurface>& surfaces) const;
    /// The finest level's cells, after init.
    const Voxels& finest() const { return levels_.back().voxels; }
    const GridBox& finestGrid() const { return levels_.back().grid; }

private:
    enum class Coefficient { Stiffness, Mass };
    struct Level {
        GridBox grid;
        Voxels voxels;
    };

    ClosedSurface readSurface();
    GridBox chooseGrid(const std::vector<ClosedSurface>& surfaces);
    void buildLevels(const GridBox& grid, const std::vector<ClosedSurface>& surfaces);
    void keepCells(const std::vector<CellKind>& kinds);
    void listFacesAndEdges();
    static Voxels coarsened(const GridBox& coarse, const GridBox& fine, const Voxels& sub);
    std::vector<double> keptCoefficients(Coefficient which) const;
    double finerCoefficient(Coefficient which, std::size_t h, int level, const std::array<int, 3>& sub) const;

    std::vector<Level> levels_; ///< 0: this grid, ..., nbVirtualFinerLevels: the finest
    std::vector<CellKind> kinds_;
    std::vector<std::size_t> regularCells_;
    std::vector<Tetrahedron> noTetrahedra_;
};

} // namespace flexgraph
