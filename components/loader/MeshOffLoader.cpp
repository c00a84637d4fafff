/// MeshOffLoader (SOFA's tag and fields): an OFF mesh (OffReader.h) as a
/// MeshLoader's outputs.

#include "components/loader/MeshLoader.h"
#include "components/loader/OffReader.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class MeshOffLoader final : public MeshFileLoader {
protected:
    LoadedMesh read(const std::string& file) override { return readOff(file); }
};

const bool registered = registerComponent<MeshOffLoader>(
    {.tag = "MeshOffLoader", .description = "Reads an OFF mesh: points, triangles, quads"});

} // namespace
} // namespace flexgraph
