#pragma once
/// The part SOFA's mesh loaders share (MeshGmshLoader, MeshVTKLoader): a file
/// read at init, SOFA's scale3d and translation applied to its points (scale
/// first), and the points and elements as outputs for a topology to copy
/// with src="@loader". Tetrahedra must be positively oriented and distinct:
/// an inverted, flat or repeated tetrahedron is an error naming it and its
/// line in the file.

#include <string>

#include "components/loader/LoadedMesh.h"
#include "framework/core/Component.h"
#include "framework/core/Data.h"

namespace flexgraph {

class MeshLoader : public Component {
public:
    Data<FilePath> d_filename{this, "filename", FilePath(), "the mesh file, relative to the scene"};
    Data<Vec3> d_scale3d{this, "scale3d", Vec3(1, 1, 1), "scale factors applied to the points, per axis"};
    Data<Vec3> d_translation{this, "translation", Vec3::Zero(), "translation added to the points after scaling (m)"};

    Data<std::vector<Vec3>> d_position{this, "position", {}, "the points (m)", {}, BaseData::Kind::Output};
    Data<std::vector<Vec3>> d_normals{
        this, "normals", {}, "per-point normals, when the file gives them", {}, BaseData::Kind::Output};
    Data<std::vector<Vec2>> d_texcoords{this, "texcoords",
                                        {},   "per-point texture coordinates (u, v), when the file gives them",
                                        {},   BaseData::Kind::Output};
    Data<std::vector<Edge>> d_edges{this, "edges", {}, "the line elements", {}, BaseData::Kind::Output};
    Data<std::vector<Triangle>> d_triangles{this, "triangles", {}, "the triangles", {}, BaseData::Kind::Output};
    Data<std::vector<Quad>> d_quads{this, "quads", {}, "the quads", {}, BaseData::Kind::Output};
    Data<std::vector<Tetrahedron>> d_tetrahedra{this, "tetrahedra", {}, "the tetrahedra", {}, BaseData::Kind::Output};
    Data<std::vector<Hexahedron>> d_hexahedra{this, "hexahedra", {}, "the hexahedra", {}, BaseData::Kind::Output};

    void init(InitContext& ctx) override;

protected:
    /// Reads `file`; throws std::runtime_error("FILE:LINE: what") on bad input.
    virtual LoadedMesh read(const std::string& file) const = 0;

private:
    void checkTetrahedra(const LoadedMesh& mesh, const std::string& file) const;
};

} // namespace flexgraph
