/// MeshOBJLoader (SOFA's tag and fields): a Wavefront OBJ mesh (ObjReader.h)
/// as a MeshLoader's outputs, with SOFA's handleSeams.

#include "components/loader/MeshLoader.h"
#include "components/loader/ObjReader.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class MeshOBJLoader final : public MeshFileLoader {
public:
    Data<bool> d_handleSeams{this, "handleSeams", false,
                             "make a point for each distinct (position, texture coordinate, normal) the faces use, "
                             "so that UV and normal seams are kept; else one point per position of the file"};

protected:
    LoadedMesh read(const std::string& file) override {
        return readObj(file, {.triangulate = d_triangulate.value(), .handleSeams = d_handleSeams.value()});
    }
};

const bool registered = registerComponent<MeshOBJLoader>(
    {.tag = "MeshOBJLoader",
     .description = "Reads a Wavefront OBJ mesh: positions, normals, texture coordinates, triangles (polygons "
                    "split), quads, edges, groups"});

} // namespace
} // namespace flexgraph
