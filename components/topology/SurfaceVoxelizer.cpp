#include "components/topology/SurfaceVoxelizer.h"

#include <algorithm>
#include <cmath>

#include "components/topology/TriangleBoxOverlap.h"
#include "components/topology/WindingNumber.h"

namespace flexgraph {

Vec3 GridBox::spacing() const {
    return Vec3((hi[0] - lo[0]) / (n[0] - 1), (hi[1] - lo[1]) / (n[1] - 1), (hi[2] - lo[2]) / (n[2] - 1));
}

Vec3 GridBox::node(Index i, Index j, Index k) const {
    const Vec3 h = spacing();
    return lo + Vec3(i * h[0], j * h[1], k * h[2]);
}

namespace {

/// The cells along one axis that the interval [lo, hi] may touch, widened by
/// one cell each way so that round-off in the division loses no cell (the
/// exact test decides).
std::array<Index, 2> cellRange(double lo, double hi, double origin, double step, Index cells) {
    const double first = std::floor((lo - origin) / step) - 1, last = std::floor((hi - origin) / step) + 1;
    const double top = double(cells) - 1;
    return {Index(std::clamp(first, 0.0, top)), Index(std::clamp(last, 0.0, top))};
}

void markBoundary(const GridBox& grid, const ClosedSurface& s, std::vector<CellKind>& kinds) {
    const Vec3 h = grid.spacing();
    const Vec3 half = h / 2;
    const std::array<Index, 3> cells = grid.cellsPerAxis();
    for (const Triangle& t : s.triangles) {
        const Vec3 &a = s.points[t[0]], &b = s.points[t[1]], &c = s.points[t[2]];
        const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
        if ((hi.array() < grid.lo.array()).any() || (lo.array() > grid.hi.array()).any())
            continue; // wholly outside the grid's box
        std::array<std::array<Index, 2>, 3> range;
        for (int k = 0; k < 3; ++k)
            range[k] = cellRange(lo[k], hi[k], grid.lo[k], h[k], cells[k]);
        for (Index z = range[2][0]; z <= range[2][1]; ++z)
            for (Index y = range[1][0]; y <= range[1][1]; ++y)
                for (Index x = range[0][0]; x <= range[0][1]; ++x) {
                    CellKind& kind = kinds[grid.cell(x, y, z)];
                    if (kind != CellKind::Boundary && triangleOverlapsBox(a, b, c, grid.node(x, y, z) + half, half))
                        kind = CellKind::Boundary;
                }
    }
}

/// Labels the component of unvisited, non-boundary cells holding `seed` with
/// `kind`, by a breadth-first walk over face neighbours.
void fillComponent(const GridBox& grid, std::size_t seed, CellKind kind, std::vector<CellKind>& kinds,
                   std::vector<bool>& visited, std::vector<std::size_t>& queue) {
    const std::array<Index, 3> c = grid.cellsPerAxis();
    queue.assign(1, seed);
    visited[seed] = true;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::size_t cell = queue[head];
        kinds[cell] = kind;
        const Index x = Index(cell % c[0]), y = Index(cell / c[0] % c[1]), z = Index(cell / (std::size_t(c[0]) * c[1]));
        const std::array<std::array<long, 3>, 6> steps = {
            {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}}};
        for (const auto& d : steps) {
            const long nx = long(x) + d[0], ny = long(y) + d[1], nz = long(z) + d[2];
            if (nx < 0 || ny < 0 || nz < 0 || nx >= long(c[0]) || ny >= long(c[1]) || nz >= long(c[2]))
                continue;
            const std::size_t next = grid.cell(Index(nx), Index(ny), Index(nz));
            if (!visited[next] && kinds[next] != CellKind::Boundary) {
                visited[next] = true;
                queue.push_back(next);
            }
        }
    }
}

} // namespace

std::vector<CellKind> voxelizeClosedSurface(const GridBox& grid, const ClosedSurface& surface) {
    std::vector<CellKind> kinds(grid.cellCount(), CellKind::Outside);
    markBoundary(grid, surface, kinds);
    std::vector<bool> visited(kinds.size(), false);
    std::vector<std::size_t> queue;
    const std::array<Index, 3> c = grid.cellsPerAxis();
    const Vec3 half = grid.spacing() / 2;
    for (Index z = 0; z < c[2]; ++z)
        for (Index y = 0; y < c[1]; ++y)
            for (Index x = 0; x < c[0]; ++x) {
                const std::size_t cell = grid.cell(x, y, z);
                if (visited[cell] || kinds[cell] == CellKind::Boundary)
                    continue;
                const double w = windingNumber(surface.points, surface.triangles, grid.node(x, y, z) + half);
                fillComponent(grid, cell, std::lround(w) != 0 ? CellKind::Inside : CellKind::Outside, kinds, visited,
                              queue);
            }
    return kinds;
}

} // namespace flexgraph
