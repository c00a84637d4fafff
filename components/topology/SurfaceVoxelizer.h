#pragma once
/// Classifies the cells of a regular grid against a closed surface
/// (ClosedSurface.h): a cell is Boundary if a surface triangle meets it (the
/// closed box, by the exact separating-axis test of TriangleBoxOverlap.h),
/// Inside if it lies within the surface, else Outside. Cells that meet no
/// triangle fall into 6-connected components that no triangle crosses (two
/// face neighbours and the segment between their centres lie in cells no
/// triangle meets), so the winding number (WindingNumber.h) is one integer
/// on each: it is evaluated once per component, at the centre of its first
/// cell in grid order, and is nonzero inside. Deterministic: the result
/// depends only on the grid and the surface.

#include <array>
#include <cstdint>
#include <vector>

#include "components/topology/ClosedSurface.h"
#include "framework/math/Types.h"

namespace flexgraph {

/// n[0] x n[1] x n[2] nodes (each >= 2) evenly spaced from lo to hi (m), as
/// RegularGridTopology places them: node (i, j, k) at lo + (i dx, j dy, k dz).
struct GridBox {
    std::array<Index, 3> n{2, 2, 2};
    Vec3 lo = Vec3::Zero(), hi = Vec3::Ones();

    Vec3 spacing() const;
    Vec3 node(Index i, Index j, Index k) const;
    std::array<Index, 3> cellsPerAxis() const { return {n[0] - 1, n[1] - 1, n[2] - 1}; }
    std::size_t cellCount() const { return std::size_t(n[0] - 1) * (n[1] - 1) * (n[2] - 1); }
    /// Cell (i, j, k) is number i + c0 (j + c1 k), c = cellsPerAxis().
    std::size_t cell(Index i, Index j, Index k) const {
        return i + std::size_t(n[0] - 1) * (j + std::size_t(n[1] - 1) * k);
    }
};

enum class CellKind : std::uint8_t { Outside, Boundary, Inside };

/// One kind per cell, numbered as GridBox::cell.
std::vector<CellKind> voxelizeClosedSurface(const GridBox& grid, const ClosedSurface& surface);

} // namespace flexgraph
