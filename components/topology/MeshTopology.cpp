#include "components/topology/MeshTopology.h"

#include <stdexcept>

#include "components/loader/MeshFile.h"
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

void MeshTopology::readFile() {
    if (!l_src.empty())
        throw ComponentError("give filename or src, not both");
    for (const BaseData* field :
         {static_cast<const BaseData*>(&d_position), static_cast<const BaseData*>(&d_edges),
          static_cast<const BaseData*>(&d_triangles), static_cast<const BaseData*>(&d_quads),
          static_cast<const BaseData*>(&d_tetrahedra), static_cast<const BaseData*>(&d_hexahedra),
          static_cast<const BaseData*>(&d_prisms), static_cast<const BaseData*>(&d_pyramids)})
        if (field->isSet())
            throw ComponentError("'" + field->name() + "' is given and filename too: the file gives the mesh");
    LoadedMesh mesh;
    try {
        mesh = readMeshFile(resolveFile(d_filename.value()));
    } catch (const std::runtime_error& e) {
        throw ComponentError(e.what());
    }
    d_position.setValue(std::move(mesh.points));
    d_edges.setValue(std::move(mesh.edges));
    d_triangles.setValue(std::move(mesh.triangles));
    d_quads.setValue(std::move(mesh.quads));
    d_tetrahedra.setValue(std::move(mesh.tetrahedra));
    d_hexahedra.setValue(std::move(mesh.hexahedra));
}

void MeshTopology::init(InitContext& ctx) {
    if (d_filename.isSet())
        readFile();
    requireMappingsInNode(ctx);
    const std::size_t n = d_position.value().size();
    if (n == 0)
        return; // the state holds the points; elements are checked by their users
    checkIndices(d_edges.value(), n, "edge");
    checkIndices(d_triangles.value(), n, "triangle");
    checkIndices(d_quads.value(), n, "quad");
    checkIndices(d_tetrahedra.value(), n, "tetrahedron");
    checkIndices(d_hexahedra.value(), n, "hexahedron");
    checkIndices(d_prisms.value(), n, "prism");
    checkIndices(d_pyramids.value(), n, "pyramid");
}

namespace {
const bool registered = registerComponent<MeshTopology>(
    {.tag = "MeshTopology",
     .description = "Points and elements (edges to hexahedra, prisms and pyramids) of a mesh",
     .aliases = {"Mesh"}});
} // namespace

} // namespace flexgraph
