/// SphereLoader (SOFA's tag and fields): the spheres of a .sph file
/// (SphereReader.h), their centres and radii as outputs, the centres scaled,
/// rotated and translated as a mesh loader's points (PointTransform.h). As
/// in SOFA's code, the radii are not scaled.

#include <filesystem>
#include <new>
#include <stdexcept>

#include "components/loader/PointTransform.h"
#include "components/loader/SphereReader.h"
#include "framework/core/Component.h"
#include "framework/core/Data.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class SphereLoader final : public Component {
public:
    SphereLoader() {
        addAlias(d_position, "sphere_centers");
        addAlias(d_scale, "scale3d");
    }

    Data<FilePath> d_filename{this, "filename", FilePath(), "the sphere file (.sph), relative to the scene"};
    Data<Vec3> d_scale{this, "scale", Vec3(1, 1, 1), "scale factors applied to the centres, per axis (not the radii)"};
    Data<Vec3> d_rotation{this, "rotation", Vec3::Zero(),
                          "rotation applied after scaling: Euler angles (degrees) about the fixed x, then y, then z "
                          "axes, as SOFA's"};
    Data<Vec3> d_translation{this, "translation", Vec3::Zero(), "translation added to the centres last (m)"};
    Data<std::vector<Vec3>> d_position{this, "position", {}, "the sphere centres (m)", {}, BaseData::Kind::Output};
    Data<std::vector<double>> d_listRadius{this, "listRadius", {}, "the sphere radii (m)", {}, BaseData::Kind::Output};

    void init(InitContext&) override {
        if (!d_filename.isSet())
            throw ComponentError("no filename: give the sphere file");
        const std::string file = resolveFile(d_filename.value());
        LoadedSpheres spheres;
        try {
            spheres = readSpheres(file);
        } catch (const std::runtime_error& e) {
            throw ComponentError(e.what());
        } catch (const std::bad_alloc&) {
            std::error_code ec;
            throw ComponentError(file + ": out of memory reading the spheres (" +
                                 std::to_string(std::filesystem::file_size(file, ec)) + " bytes)");
        }
        std::vector<Vec3> noNormals;
        transformPoints(spheres.centers, noNormals, d_scale.value(), d_rotation.value(), d_translation.value());
        d_position.setValue(std::move(spheres.centers));
        d_listRadius.setValue(std::move(spheres.radii));
    }
};

const bool registered = registerComponent<SphereLoader>(
    {.tag = "SphereLoader", .description = "Reads a SOFA sphere file (.sph): sphere centres and radii"});

} // namespace
} // namespace flexgraph
