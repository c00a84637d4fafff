#include "components/loader/MeshLoader.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <new>
#include <stdexcept>

#include "framework/core/Text.h"

namespace flexgraph {

void MeshLoader::init(InitContext&) {
    if (!d_filename.isSet())
        throw ComponentError("no filename: give the mesh file");
    const std::string file = resolveFile(d_filename.value());
    LoadedMesh mesh;
    try {
        mesh = read(file);
    } catch (const std::runtime_error& e) {
        throw ComponentError(e.what());
    } catch (const std::bad_alloc&) { // the lists grow with the data read, so this is a huge file
        std::error_code ec;
        throw ComponentError(file + ": out of memory reading the mesh (" +
                             std::to_string(std::filesystem::file_size(file, ec)) + " bytes)");
    }
    const Vec3 scale = d_scale3d.value(), shift = d_translation.value();
    for (Vec3& p : mesh.points)
        p = p.cwiseProduct(scale) + shift;
    checkTetrahedra(mesh, file);
    d_position.setValue(std::move(mesh.points));
    d_normals.setValue(std::move(mesh.normals));
    d_texcoords.setValue(std::move(mesh.texcoords));
    d_edges.setValue(std::move(mesh.edges));
    d_triangles.setValue(std::move(mesh.triangles));
    d_quads.setValue(std::move(mesh.quads));
    d_tetrahedra.setValue(std::move(mesh.tetrahedra));
    d_hexahedra.setValue(std::move(mesh.hexahedra));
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
