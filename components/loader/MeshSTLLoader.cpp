/// MeshSTLLoader (SOFA's tag and fields): an STL mesh, ASCII or binary
/// (StlReader.h), as a MeshLoader's outputs.

#include "components/loader/MeshLoader.h"
#include "components/loader/StlReader.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class MeshSTLLoader final : public MeshFileLoader {
protected:
    LoadedMesh read(const std::string& file) override { return readStl(file); }
};

const bool registered = registerComponent<MeshSTLLoader>(
    {.tag = "MeshSTLLoader",
     .description = "Reads an STL mesh (ASCII or binary): triangles, identical corners merged into points"});

} // namespace
} // namespace flexgraph
