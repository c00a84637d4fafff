/// MeshTrianLoader (SOFA's tag and fields): a .trian triangulation
/// (TrianReader.h) as a MeshLoader's outputs, with its border edges and
/// border triangles. SOFA's trian2 variant is not read.

#include "components/loader/MeshLoader.h"
#include "components/loader/TrianReader.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class MeshTrianLoader final : public MeshFileLoader {
public:
    Data<bool> d_trian2{this, "trian2", false, "the file is SOFA's trian2 variant (not supported: only false)",
                        Rule<bool>{"false", [](const bool& v) {
                                       return v ? std::string("the trian2 variant is not supported") : std::string();
                                   }}};
    Data<std::vector<Edge>> d_edgesOnBorder{this, "edgesOnBorder",       {}, "the edges on the border of the mesh",
                                            {},   BaseData::Kind::Output};
    Data<std::vector<Index>> d_trianglesOnBorderList{
        this, "trianglesOnBorderList", {}, "the triangles with an edge on the border", {}, BaseData::Kind::Output};

protected:
    LoadedMesh read(const std::string& file) override {
        LoadedTrian trian = readTrian(file);
        d_edgesOnBorder.setValue(std::move(trian.borderEdges));
        d_trianglesOnBorderList.setValue(std::move(trian.borderTriangles));
        return std::move(trian.mesh);
    }
};

const bool registered = registerComponent<MeshTrianLoader>(
    {.tag = "MeshTrianLoader",
     .description = "Reads a SOFA .trian triangulation: points, triangles, border edges and border triangles"});

} // namespace
} // namespace flexgraph
