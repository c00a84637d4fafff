/// MeshGmshLoader (SOFA's tag and fields): a Gmsh .msh mesh, ASCII 1, 2.2 or
/// 4.1 (GmshReader.h), as a MeshLoader's outputs. As SOFA's, it creates the
/// boundary elements (createSubelements) unless told not to.

#include "components/loader/GmshReader.h"
#include "components/loader/MeshLoader.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class MeshGmshLoader final : public MeshFileLoader {
public:
    MeshGmshLoader()
        : MeshFileLoader(true) {}

protected:
    LoadedMesh read(const std::string& file) override { return readGmsh(file); }
};

const bool registered = registerComponent<MeshGmshLoader>(
    {.tag = "MeshGmshLoader",
     .description = "Reads a Gmsh .msh mesh (ASCII 1, 2.2 or 4.1): points, lines, triangles, quads, tetrahedra, "
                    "hexahedra"});

} // namespace
} // namespace flexgraph
