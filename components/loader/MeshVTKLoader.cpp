/// MeshVTKLoader (SOFA's tag and fields): a legacy VTK unstructured grid,
/// ASCII (VtkReader.h), as a MeshLoader's outputs.

#include "components/loader/MeshLoader.h"
#include "components/loader/VtkReader.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class MeshVTKLoader final : public MeshLoader {
protected:
    LoadedMesh read(const std::string& file) const override { return readLegacyVtk(file); }
};

const bool registered = registerComponent<MeshVTKLoader>(
    {.tag = "MeshVTKLoader",
     .description = "Reads a legacy VTK unstructured grid (ASCII .vtk): points, lines, triangles, quads, "
                    "tetrahedra, hexahedra"});

} // namespace
} // namespace flexgraph
