/// MeshGmshLoader (SOFA's tag and fields): reads a Gmsh .msh file (ASCII
/// 2.2 or 4.1, see GmshReader.h) at init and offers its points and elements
/// as outputs, for a topology to copy with src="@loader" or by links. SOFA's
/// scale3d and translation apply to the points (scale first). Tetrahedra must
/// be positively oriented and distinct: an inverted, flat or repeated
/// tetrahedron is an error naming it and its line in the file.

#include <algorithm>
#include <map>
#include <stdexcept>

#include "components/loader/GmshReader.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"

namespace flexgraph {

namespace {

class MeshGmshLoader final : public Component {
public:
    Data<FilePath> d_filename{this, "filename", FilePath(), "the .msh file (ASCII 2.2 or 4.1), relative to the scene"};
    Data<Vec3> d_scale3d{this, "scale3d", Vec3(1, 1, 1), "scale factors applied to the points, per axis"};
    Data<Vec3> d_translation{this, "translation", Vec3::Zero(), "translation added to the points after scaling (m)"};

    Data<std::vector<Vec3>> d_position{this, "position", {}, "the points (m)", {}, BaseData::Kind::Output};
    Data<std::vector<Edge>> d_edges{this, "edges", {}, "the line elements", {}, BaseData::Kind::Output};
    Data<std::vector<Triangle>> d_triangles{this, "triangles", {}, "the triangles", {}, BaseData::Kind::Output};
    Data<std::vector<Quad>> d_quads{this, "quads", {}, "the quads", {}, BaseData::Kind::Output};
    Data<std::vector<Tetrahedron>> d_tetrahedra{this, "tetrahedra", {}, "the tetrahedra", {}, BaseData::Kind::Output};
    Data<std::vector<Hexahedron>> d_hexahedra{this, "hexahedra", {}, "the hexahedra", {}, BaseData::Kind::Output};

    void init(InitContext&) override {
        if (!d_filename.isSet())
            throw ComponentError("no filename: give the .msh file");
        GmshMesh mesh;
        try {
            mesh = readGmsh(resolveFile(d_filename.value()));
        } catch (const std::runtime_error& e) {
            throw ComponentError(e.what());
        }
        const Vec3 scale = d_scale3d.value(), shift = d_translation.value();
        for (Vec3& p : mesh.points)
            p = p.cwiseProduct(scale) + shift;
        checkTetrahedra(mesh);
        d_position.setValue(std::move(mesh.points));
        d_edges.setValue(std::move(mesh.edges));
        d_triangles.setValue(std::move(mesh.triangles));
        d_quads.setValue(std::move(mesh.quads));
        d_tetrahedra.setValue(std::move(mesh.tetrahedra));
        d_hexahedra.setValue(std::move(mesh.hexahedra));
    }

private:
    void checkTetrahedra(const GmshMesh& mesh) const {
        const std::string file = resolveFile(d_filename.value());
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
};

const bool registered = registerComponent<MeshGmshLoader>(
    {.tag = "MeshGmshLoader",
     .description = "Reads a Gmsh .msh mesh (ASCII 2.2 or 4.1): points, lines, triangles, quads, tetrahedra, "
                    "hexahedra"});

} // namespace
} // namespace flexgraph
