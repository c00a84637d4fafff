#include "components/topology/RegularGridTopology.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <new>

#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

constexpr const char* axisName[3] = {"x", "y", "z"};
constexpr double maxNodes = 10'000'000;

/// The triangles' edges in order of first appearance, each oriented as it
/// first appears (edge j of a triangle joins its vertices j+1 and j+2).
std::vector<Edge> triangleEdges(const std::vector<Triangle>& triangles) {
    std::vector<Edge> edges;
    std::map<Edge, bool> seen;
    for (const Triangle& t : triangles)
        for (int j = 0; j < 3; ++j) {
            const Index a = t[(j + 1) % 3], b = t[(j + 2) % 3];
            if (seen.emplace(Edge{std::min(a, b), std::max(a, b)}, true).second)
                edges.push_back({a, b});
        }
    return edges;
}

} // namespace

/// nx ny nz and xmin ... zmax: SOFA reads them only when all are given and
/// silently ignores a partial set; here a partial set or a clash is an error.
void RegularGridTopology::readOlderForm() {
    n_ = {d_n.value()[0], d_n.value()[1], d_n.value()[2]};
    lo_ = d_min.value();
    hi_ = d_max.value();
    const int counts = d_nx.isSet() + d_ny.isSet() + d_nz.isSet();
    if (counts != 0 && counts != 3)
        throw ComponentError("give all of nx, ny and nz, or use n");
    if (counts == 3) {
        if (d_n.isSet())
            throw ComponentError("set either n or nx ny nz, not both");
        n_ = {Index(d_nx.value()), Index(d_ny.value()), Index(d_nz.value())};
    }
    const Data<double>* bounds[6] = {&d_xmin, &d_ymin, &d_zmin, &d_xmax, &d_ymax, &d_zmax};
    int given = 0;
    for (const Data<double>* b : bounds)
        given += b->isSet();
    if (given != 0 && given != 6)
        throw ComponentError("give all six of xmin ymin zmin xmax ymax zmax, or use min and max");
    if (d_scale.isSet() && given == 0)
        throw ComponentError("scale applies to xmin ... zmax only (as in SOFA); none is given");
    if (given == 6) {
        if (d_min.isSet() || d_max.isSet())
            throw ComponentError("set either min max or xmin ... zmax, not both");
        const double s = d_scale.value();
        for (int a = 0; a < 3; ++a) {
            lo_[a] = s * bounds[a]->value();
            hi_[a] = s * bounds[a + 3]->value();
        }
    }
}

void RegularGridTopology::checkResolution() {
    const Vec3 lo = lo_, hi = hi_;
    const double width = d_cellWidth.value();
    if (width > 0) {
        if (d_n.isSet() || d_nx.isSet())
            throw ComponentError("set either n or cellWidth, not both");
        for (int a = 0; a < 3; ++a) {
            const double count = std::ceil((hi[a] - lo[a]) / width) + 1;
            if (!(count >= 1 && count <= maxNodes))
                throw ComponentError("cellWidth " + printValue(width) + " m gives " + printValue(count) +
                                     " nodes along " + axisName[a] + " (min " + printValue(lo[a]) + ", max " +
                                     printValue(hi[a]) + ")");
            n_[a] = static_cast<Index>(count);
        }
    }
    for (int a = 0; a < 3; ++a) {
        if (n_[a] < 1)
            throw ComponentError("n = " + printValue(n_) + ": every axis needs at least 1 node (" + axisName[a] +
                                 " has 0); SOFA would silently use 2 2 2");
        if (n_[a] > 1 && !(lo[a] < hi[a]))
            throw ComponentError("min " + printValue(lo[a]) + " must be below max " + printValue(hi[a]) + " along " +
                                 axisName[a] + " (n = " + std::to_string(n_[a]) + " nodes there)");
        if (n_[a] == 1 && !(lo[a] <= hi[a]))
            throw ComponentError("min " + printValue(lo[a]) + " is above max " + printValue(hi[a]) + " along " +
                                 axisName[a]);
    }
    if (double(n_[0]) * n_[1] * n_[2] > maxNodes)
        throw ComponentError("n = " + printValue(n_) + " makes more than 10 million nodes");
}

std::vector<Vec3> RegularGridTopology::nodePositions() const {
    const Vec3 lo = lo_, hi = hi_;
    Vec3 step, origin = lo;
    for (int a = 0; a < 3; ++a)
        step[a] = n_[a] > 1 ? (hi[a] - lo[a]) / (n_[a] - 1) : 0.0;
    for (int a = 0; a < 2; ++a) // SOFA centres a flat x or y axis, but not z
        if (n_[a] == 1)
            origin[a] = (lo[a] + hi[a]) / 2;
    if (d_p0.isSet())
        origin = d_p0.value();
    std::vector<Vec3> x;
    x.reserve(std::size_t(n_[0]) * n_[1] * n_[2]);
    for (Index k = 0; k < n_[2]; ++k)
        for (Index j = 0; j < n_[1]; ++j)
            for (Index i = 0; i < n_[0]; ++i)
                x.push_back(origin + Vec3(i * step[0], j * step[1], k * step[2]));
    return x;
}

std::vector<Quad> RegularGridTopology::allQuads() const {
    std::vector<Quad> q;
    const Index nx = n_[0], ny = n_[1], nz = n_[2];
    for (Index z = 0; z < nz; ++z) // normal to z
        for (Index y = 0; y + 1 < ny; ++y)
            for (Index x = 0; x + 1 < nx; ++x)
                q.push_back({node(x, y, z), node(x + 1, y, z), node(x + 1, y + 1, z), node(x, y + 1, z)});
    for (Index z = 0; z + 1 < nz; ++z) // normal to y
        for (Index y = 0; y < ny; ++y)
            for (Index x = 0; x + 1 < nx; ++x)
                q.push_back({node(x, y, z), node(x + 1, y, z), node(x + 1, y, z + 1), node(x, y, z + 1)});
    for (Index z = 0; z + 1 < nz; ++z) // normal to x
        for (Index y = 0; y + 1 < ny; ++y)
            for (Index x = 0; x < nx; ++x)
                q.push_back({node(x, y, z), node(x, y + 1, z), node(x, y + 1, z + 1), node(x, y, z + 1)});
    return q;
}

std::vector<Edge> RegularGridTopology::gridLines() const {
    std::vector<Edge> e;
    const Index nx = n_[0], ny = n_[1], nz = n_[2];
    for (Index z = 0; z < nz; ++z)
        for (Index y = 0; y < ny; ++y)
            for (Index x = 0; x + 1 < nx; ++x)
                e.push_back({node(x, y, z), node(x + 1, y, z)});
    for (Index z = 0; z < nz; ++z)
        for (Index y = 0; y + 1 < ny; ++y)
            for (Index x = 0; x < nx; ++x)
                e.push_back({node(x, y, z), node(x, y + 1, z)});
    for (Index z = 0; z + 1 < nz; ++z)
        for (Index y = 0; y < ny; ++y)
            for (Index x = 0; x < nx; ++x)
                e.push_back({node(x, y, z), node(x, y, z + 1)});
    return e;
}

void RegularGridTopology::init(InitContext&) {
    if (d_createTexCoords.value())
        throw ComponentError("createTexCoords is not supported: flexgraph has no renderer");
    readOlderForm();
    checkResolution();
    d_min.setValue(lo_); // as SOFA does, so that @grid.min and @grid.max show the box used
    d_max.setValue(hi_);
    d_n.setValue({n_[0], n_[1], n_[2]});
    try {
        build();
    } catch (const std::bad_alloc&) { // under the node guard, but more than this machine gives
        const std::uint64_t nodes = std::uint64_t{n_[0]} * n_[1] * n_[2]; // at most 10^7 (checkResolution)
        const auto megabytes = static_cast<std::uint64_t>(std::ceil(listBytes(double(nodes)) / 1e6));
        throw ComponentError("out of memory building the grid n = " + printValue(n_) + ": " + std::to_string(nodes) +
                             " nodes and their elements need about " + std::to_string(megabytes) + " MB");
    }
}

/// The bytes of the lists a grid of `nodes` nodes holds, all lists computed:
/// per node 1 point, about 1 hexahedron, 3 quads, 6 triangles and 9 edges.
double RegularGridTopology::listBytes(double nodes) {
    return nodes * (sizeof(Vec3) + sizeof(Hexahedron) + 3 * sizeof(Quad) + 6 * sizeof(Triangle) + 9 * sizeof(Edge));
}

void RegularGridTopology::build() {
    if (d_computePointList.value())
        d_position.setValue(nodePositions());
    std::vector<Hexahedron> cells;
    if (d_computeHexaList.value())
        for (Index z = 0; z + 1 < n_[2]; ++z)
            for (Index y = 0; y + 1 < n_[1]; ++y)
                for (Index x = 0; x + 1 < n_[0]; ++x)
                    cells.push_back({node(x, y, z), node(x + 1, y, z), node(x + 1, y + 1, z), node(x, y + 1, z),
                                     node(x, y, z + 1), node(x + 1, y, z + 1), node(x + 1, y + 1, z + 1),
                                     node(x, y + 1, z + 1)});
    d_hexahedra.setValue(std::move(cells));
    std::vector<Quad> quads;
    if (d_computeQuadList.value() || d_computeTriangleList.value())
        quads = allQuads();
    std::vector<Triangle> triangles;
    if (d_computeTriangleList.value())
        for (const Quad& q : quads) {
            triangles.push_back({q[0], q[1], q[2]});
            triangles.push_back({q[0], q[2], q[3]});
        }
    if (!d_computeQuadList.value())
        quads.clear();
    if (d_computeEdgeList.value())
        d_edges.setValue(triangles.empty() ? gridLines() : triangleEdges(triangles));
    d_quads.setValue(std::move(quads));
    d_triangles.setValue(std::move(triangles));
}

namespace {
const bool registered = registerComponent<RegularGridTopology>(
    {.tag = "RegularGridTopology",
     .description = "Regular box grid of n0 x n1 x n2 nodes between min and max: points, hexahedra, quads, "
                    "triangles, edges",
     .aliases = {"RegularGrid"}});
} // namespace

} // namespace flexgraph
