/// StringMeshCreator (SOFA's tag and fields): a procedural 1-D mesh, a string
/// of `resolution` points evenly spaced from (0, 0, 0) to (1, 0, 0) (m) joined
/// by consecutive edges, then scaled, rotated and translated as a mesh
/// loader's points (PointTransform.h). Its outputs feed a topology
/// (position="@loader.position" edges="@loader.edges"), as in SOFA's
/// DistanceMapping examples.

#include "components/loader/PointTransform.h"
#include "framework/core/Component.h"
#include "framework/core/Data.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class StringMeshCreator final : public Component {
public:
    /// A bound on resolution: it allocates that many points and edges.
    static constexpr int maxResolution = 10'000'000;
    Data<int> d_resolution{this, "resolution", 2, "number of points of the string (at least 2)",
                           rules::inRange(2, maxResolution)};
    Data<Vec3> d_scale3d{this, "scale3d", Vec3(1, 1, 1), "scale factors applied to the points, per axis"};
    Data<Vec3> d_rotation{this, "rotation", Vec3::Zero(),
                          "rotation applied after scaling: Euler angles (degrees) about the fixed x, then y, then z "
                          "axes, as SOFA's"};
    Data<Vec3> d_translation{this, "translation", Vec3::Zero(), "translation added to the points last (m)"};
    Data<std::vector<Vec3>> d_position{this, "position", {}, "the points (m)", {}, BaseData::Kind::Output};
    Data<std::vector<Edge>> d_edges{this, "edges", {}, "the edges (i, i+1)", {}, BaseData::Kind::Output};

    void init(InitContext&) override {
        const int n = d_resolution.value();
        std::vector<Vec3> points;
        std::vector<Edge> edges;
        for (int i = 0; i < n; ++i)
            points.emplace_back(static_cast<double>(i) / (n - 1), 0.0, 0.0);
        for (int i = 1; i < n; ++i)
            edges.push_back({static_cast<Index>(i - 1), static_cast<Index>(i)});
        std::vector<Vec3> noNormals;
        transformPoints(points, noNormals, d_scale3d.value(), d_rotation.value(), d_translation.value());
        d_position.setValue(std::move(points));
        d_edges.setValue(std::move(edges));
    }
};

const bool registered = registerComponent<StringMeshCreator>(
    {.tag = "StringMeshCreator",
     .description = "Creates a 1-D mesh: resolution points from (0,0,0) to (1,0,0) joined by edges"});

} // namespace
} // namespace flexgraph
