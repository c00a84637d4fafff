/// MeshVTKLoader (SOFA's tag and fields): a VTK mesh, legacy or XML
/// (VtkReader.h), as a MeshLoader's outputs.

#include "components/loader/MeshLoader.h"
#include "components/loader/VtkReader.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class MeshVTKLoader final : public MeshFileLoader {
protected:
    LoadedMesh read(const std::string& file) override { return readVtk(file); }
};

const bool registered = registerComponent<MeshVTKLoader>(
    {.tag = "MeshVTKLoader",
     .description = "Reads a VTK mesh: legacy .vtk (ASCII or binary; unstructured grid or polydata), XML .vtu and .vtp "
                    "(ASCII, base64, appended raw, zlib-compressed): points, normals, lines, triangles, quads, "
                    "tetrahedra, hexahedra"});

} // namespace
} // namespace flexgraph
