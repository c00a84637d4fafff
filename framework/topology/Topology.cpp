#include "framework/topology/Topology.h"

#include <algorithm>

namespace flexgraph {

namespace {

template <class Elements>
Index largestIndex(const Elements& elements, Index current) {
    for (const auto& e : elements)
        for (Index i : e)
            current = std::max(current, i + 1);
    return current;
}

} // namespace

int Topology::pointCount() const {
    if (!points().empty())
        return static_cast<int>(points().size());
    Index n = 0;
    n = largestIndex(edges(), n);
    n = largestIndex(triangles(), n);
    n = largestIndex(quads(), n);
    n = largestIndex(tetrahedra(), n);
    n = largestIndex(hexahedra(), n);
    return static_cast<int>(n);
}

} // namespace flexgraph
