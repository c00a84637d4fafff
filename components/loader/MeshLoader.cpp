#include "components/loader/MeshLoader.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <new>
#include <stdexcept>

#include "components/loader/MeshElements.h"
#include "components/loader/PointTransform.h"
#include "framework/core/Text.h"

namespace flexgraph {

MeshLoader::MeshLoader(bool subelementsByDefault)
    : d_createSubelements{this, "createSubelements", subelementsByDefault,
                          "add the missing boundary elements: the quads of the hexahedra, the triangles of the "
                          "tetrahedra, the edges of the quads and triangles (SOFA's)"} {
}

Rule<std::vector<double>> MeshLoader::uniformScaleRule() {
    return {"one number (or three equal numbers)", [](const std::vector<double>& v) {
                if (v.size() == 1 || (v.size() == 3 && v[0] == v[1] && v[1] == v[2]))
                    return std::string();
                if (v.size() == 3)
                    return std::string("three different factors: SOFA would use only the first; give them as scale3d");
                return "must be one number, got " + std::to_string(v.size());
            }};
}

std::array<double, 16> MeshLoader::identity4() {
    return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

Rule<std::array<double, 16>> MeshLoader::affineRule() {
    return {"affine: last row 0 0 0 1", [](const std::array<double, 16>& m) {
                return m[12] == 0 && m[13] == 0 && m[14] == 0 && m[15] == 1
                           ? std::string()
                           : std::string("the last row must be 0 0 0 1 (an affine transformation)");
            }};
}

LoadedMesh MeshFileLoader::produceMesh(InitContext&, std::string& source) {
    if (!d_filename.isSet())
        throw ComponentError("no filename: give the mesh file");
    source = resolveFile(d_filename.value());
    try {
        return read(source);
    } catch (const std::runtime_error& e) {
        throw ComponentError(e.what());
    } catch (const std::bad_alloc&) { // the lists grow with the data read, so this is a huge file
        std::error_code ec;
        throw ComponentError(source + ": out of memory reading the mesh (" +
                             std::to_string(std::filesystem::file_size(source, ec)) + " bytes)");
    }
}

void MeshLoader::init(InitContext& ctx) {
    std::string file;
    LoadedMesh mesh = produceMesh(ctx, file);
    for (const std::string& warning : mesh.warnings)
        ctx.diagnostics().warning(location(), path(), file + ": " + warning);
    if (d_triangulate.value())
        triangulateQuads(mesh);
    if (d_createSubelements.value())
        createSubelements(mesh);
    if (d_flipNormals.value())
        flipElements(mesh);
    transform(mesh);
    checkTetrahedra(mesh, file);
    d_position.setValue(std::move(mesh.points));
    d_normals.setValue(std::move(mesh.normals));
    d_texcoords.setValue(std::move(mesh.texcoords));
    d_vertPosIdx.setValue(std::move(mesh.positionIndices));
    d_edges.setValue(std::move(mesh.edges));
    d_triangles.setValue(std::move(mesh.triangles));
    d_quads.setValue(std::move(mesh.quads));
    d_tetrahedra.setValue(std::move(mesh.tetrahedra));
    d_hexahedra.setValue(std::move(mesh.hexahedra));
    d_edgesGroups.setValue(std::move(mesh.edgeGroups));
    d_trianglesGroups.setValue(std::move(mesh.triangleGroups));
    d_quadsGroups.setValue(std::move(mesh.quadGroups));
}

void MeshLoader::transform(LoadedMesh& mesh) const {
    if (d_transformation.isSet()) {
        for (const BaseData* f :
             {static_cast<const BaseData*>(&d_scale3d), static_cast<const BaseData*>(&d_scale),
              static_cast<const BaseData*>(&d_rotation), static_cast<const BaseData*>(&d_translation)})
            if (f->isSet())
                throw ComponentError("give transformation or " + f->name() + ", not both (SOFA would ignore " +
                                     f->name() + ")");
        const std::array<double, 16>& m = d_transformation.value();
        Mat3 linear;
        linear << m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10];
        transformPoints(mesh.points, mesh.normals, linear, Vec3(m[3], m[7], m[11]));
        return;
    }
    Vec3 scale = d_scale3d.value();
    if (d_scale.isSet())
        scale *= d_scale.value()[0];
    transformPoints(mesh.points, mesh.normals, scale, d_rotation.value(), d_translation.value());
}

void MeshLoader::checkTetrahedra(const LoadedMesh& mesh, const std::string& file) const {
    std::map<Tetrahedron, std::size_t> seen;
    for (std::size_t i = 0; i < mesh.tetrahedra.size(); ++i) {
        const Tetrahedron& t = mesh.tetrahedra[i];
        const std::string where =
            "tetrahedron " + std::to_string(i) + " (" + file + ":" + std::to_string(mesh.tetrahedronLines[i]) + ")";
        const Vec3& a = mesh.points[t[0]];
        const double volume = (mesh.points[t[1]] - a).dot((mesh.points[t[2]] - a).cross(mesh.points[t[3]] - a)) / 6;
        if (!(volume > 0))
            throw ComponentError(where + " is " + (volume < 0 ? "inverted" : "flat") + ": volume " +
                                 text::formatDouble(volume) + " m^3");
        Tetrahedron sorted = t;
        std::sort(sorted.begin(), sorted.end());
        if (const auto [it, inserted] = seen.emplace(sorted, i); !inserted)
            throw ComponentError(where + " repeats tetrahedron " + std::to_string(it->second));
    }
}

} // namespace flexgraph
