#include "framework/topology/Topology.h"

#include <algorithm>

namespace flexgraph {

namespace {

template <class Elements>
std::size_t pointsUsed(const Elements& elements, std::size_t current) {
    for (const auto& e : elements)
        for (Index i : e)
            current = std::max(current, static_cast<std::size_t>(i) + 1);
    return current;
}

} // namespace

std::size_t Topology::pointCount() const {
    if (!points().empty())
        return points().size();
    std::size_t n = 0;
    n = pointsUsed(edges(), n);
    n = pointsUsed(triangles(), n);
    n = pointsUsed(quads(), n);
    n = pointsUsed(tetrahedra(), n);
    n = pointsUsed(hexahedra(), n);
    return n;
}

} // namespace flexgraph
