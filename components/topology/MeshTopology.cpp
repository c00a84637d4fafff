#include "components/topology/MeshTopology.h"

#include "framework/core/ObjectFactory.h"

namespace flexgraph {

MeshTopology::MeshTopology() {
    addAlias(d_position, "points");
    addAlias(d_edges, "lines");
    addAlias(d_tetrahedra, "tetras");
    addAlias(d_hexahedra, "hexas");
}

namespace {

template <class Elements>
void checkIndices(const Elements& elements, std::size_t pointCount, const char* what) {
    for (std::size_t k = 0; k < elements.size(); ++k)
        for (Index i : elements[k])
            if (i >= pointCount)
                throw ComponentError(std::string(what) + " " + std::to_string(k) + " uses point " + std::to_string(i) +
                                     " but there are " + std::to_string(pointCount) + " points");
}

} // namespace

void MeshTopology::init(InitContext& ctx) {
    requireMappingsInNode(ctx);
    const std::size_t n = d_position.value().size();
    if (n == 0)
        return; // the state holds the points; elements are checked by their users
    checkIndices(d_edges.value(), n, "edge");
    checkIndices(d_triangles.value(), n, "triangle");
    checkIndices(d_quads.value(), n, "quad");
    checkIndices(d_tetrahedra.value(), n, "tetrahedron");
    checkIndices(d_hexahedra.value(), n, "hexahedron");
}

namespace {
const bool registered = registerComponent<MeshTopology>(
    {.tag = "MeshTopology", .description = "Points and elements (edges to hexahedra) of a mesh", .aliases = {"Mesh"}});
} // namespace

} // namespace flexgraph
