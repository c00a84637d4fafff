#pragma once
/// The part SOFA's mesh loaders share (MeshGmshLoader, MeshVTKLoader,
/// MeshOBJLoader, MeshSTLLoader, and the creators GridMeshCreator and
/// StringMeshCreator): a mesh read (or built) at init, SOFA's element options
/// (triangulate, createSubelements, flipNormals) and SOFA's transform applied
/// to its points in SOFA's order: scale (scale3d times scale), then rotate
/// (rotation, Euler angles in degrees about the fixed x, then y, then z axes),
/// then translate. The points and elements are outputs for a topology or a
/// visual model to copy with src="@loader"; normals and texcoords are per
/// point, index-aligned with position (normals rotated with the points).
/// Tetrahedra must be positively oriented and distinct: an inverted, flat or
/// repeated tetrahedron is an error naming it and its line in the file.

#include <array>
#include <string>

#include "components/loader/LoadedMesh.h"
#include "components/loader/PrimitiveGroup.h"
#include "framework/core/Component.h"
#include "framework/core/Data.h"

namespace flexgraph {

class MeshLoader : public Component {
public:
    /// `subelementsByDefault`: createSubelements' default (SOFA's Gmsh loader creates them unless told not to).
    explicit MeshLoader(bool subelementsByDefault = false);

    Data<Vec3> d_scale3d{this, "scale3d", Vec3(1, 1, 1), "scale factors applied to the points, per axis"};
    Data<std::vector<double>> d_scale{this,
                                      "scale",
                                      {},
                                      "a uniform scale factor, multiplying scale3d (SOFA's legacy "
                                      "attribute; three equal numbers are accepted, as SOFA "
                                      "reads the first)",
                                      uniformScaleRule()};
    Data<Vec3> d_rotation{this, "rotation", Vec3::Zero(),
                          "rotation applied after scaling: Euler angles (degrees) about the fixed x, then y, then z "
                          "axes, as SOFA's"};
    Data<Vec3> d_translation{this, "translation", Vec3::Zero(), "translation added to the points after rotating (m)"};
    Data<std::array<double, 16>> d_transformation{
        this, "transformation", identity4(),
        "a 4x4 affine matrix, row by row (last row 0 0 0 1), applied to the points instead of scale, rotation "
        "and translation (SOFA's; giving both is an error)",
        affineRule()};
    Data<bool> d_flipNormals{this, "flipNormals", false, "reverse the vertex order of every triangle and quad"};
    Data<bool> d_triangulate{this, "triangulate", false,
                             "split every quad (q0 q1 q2 q3) into the triangles (q0 q1 q2) and (q0 q2 q3)"};
    Data<bool> d_createSubelements;

    Data<std::vector<Vec3>> d_position{this, "position", {}, "the points (m)", {}, BaseData::Kind::Output};
    Data<std::vector<Vec3>> d_normals{
        this, "normals", {}, "per-point normals, when the file gives them", {}, BaseData::Kind::Output};
    Data<std::vector<Vec2>> d_texcoords{this, "texcoords",
                                        {},   "per-point texture coordinates (u, v), when the file gives them",
                                        {},   BaseData::Kind::Output};
    Data<std::vector<Index>> d_vertPosIdx{this,
                                          "vertPosIdx",
                                          {},
                                          "with handleSeams: per point, the index of the file position it copies "
                                          "(SOFA's field); empty otherwise",
                                          {},
                                          BaseData::Kind::Output};
    Data<std::vector<Edge>> d_edges{this, "edges", {}, "the line elements", {}, BaseData::Kind::Output};
    Data<std::vector<Triangle>> d_triangles{this, "triangles", {}, "the triangles", {}, BaseData::Kind::Output};
    Data<std::vector<Quad>> d_quads{this, "quads", {}, "the quads", {}, BaseData::Kind::Output};
    Data<std::vector<Tetrahedron>> d_tetrahedra{this, "tetrahedra", {}, "the tetrahedra", {}, BaseData::Kind::Output};
    Data<std::vector<Hexahedron>> d_hexahedra{this, "hexahedra", {}, "the hexahedra", {}, BaseData::Kind::Output};
    Data<std::vector<PrimitiveGroup>> d_edgesGroups{this, "edgesGroups",         {}, "named runs of edges (OBJ groups)",
                                                    {},   BaseData::Kind::Output};
    Data<std::vector<PrimitiveGroup>> d_trianglesGroups{
        this, "trianglesGroups", {}, "named runs of triangles (OBJ groups and materials)", {}, BaseData::Kind::Output};
    Data<std::vector<PrimitiveGroup>> d_quadsGroups{
        this, "quadsGroups", {}, "named runs of quads (OBJ groups and materials)", {}, BaseData::Kind::Output};

    void init(InitContext& ctx) override;

protected:
    /// The mesh before the element options and the transform, and what it
    /// came from (a file, for messages). Throw ComponentError on bad input.
    virtual LoadedMesh produceMesh(InitContext& ctx, std::string& source) = 0;

private:
    static Rule<std::vector<double>> uniformScaleRule();
    static std::array<double, 16> identity4();
    static Rule<std::array<double, 16>> affineRule();
    void transform(LoadedMesh& mesh) const;
    void checkTetrahedra(const LoadedMesh& mesh, const std::string& file) const;
};

/// A loader that reads a file (filename): every loader but the creators.
class MeshFileLoader : public MeshLoader {
public:
    using MeshLoader::MeshLoader;

    Data<FilePath> d_filename{this, "filename", FilePath(), "the mesh file, relative to the scene"};

protected:
    /// Reads `file`; throws std::runtime_error("FILE:LINE: what") on bad input. A loader may set outputs of its
    /// own here (MeshTrianLoader's border lists).
    virtual LoadedMesh read(const std::string& file) = 0;

private:
    LoadedMesh produceMesh(InitContext& ctx, std::string& source) final;
};

} // namespace flexgraph
