/// MeshObstacle: a fixed rigid surface given by triangles, e.g. a table top
/// or an imported fixture. Vertices and triangles are written on the
/// component (`position`, `triangles`) or taken from a linked topology
/// (`topology="@mesh"`, a MeshTopology with points and triangles).
///
/// Distances come from Bullet's bounding-volume tree (btBvhTriangleMeshShape,
/// BulletShape.h): the closest point among the triangles near the query
/// point, signed by the closest triangle's normal (right-hand rule on its
/// vertex order). The surface is one-sided and thin: a point that has gone
/// further through it than the query range is no longer seen.

#include "components/contact/BulletShape.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class MeshObstacle final : public Obstacle {
public:
    Data<std::vector<Vec3>> d_position{this, "position", {}, "vertices (m); or use `topology`"};
    Data<std::vector<Triangle>> d_triangles{this, "triangles", {}, "triangles, vertex indices; or use `topology`"};
    Link<Topology> l_topology{this, "topology",
                              "a topology holding the points and triangles (instead of "
                              "position and triangles)",
                              "Topology"};

    void init(InitContext& ctx) override {
        std::vector<Vec3> vertices = d_position.value();
        std::vector<Triangle> triangles = d_triangles.value();
        if (Topology* topology = l_topology.get()) {
            if (d_position.isSet() || d_triangles.isSet())
                throw ComponentError("give either topology or position and triangles, not both");
            ctx.require(*topology);
            vertices = topology->points();
            triangles = topology->triangles();
        }
        if (triangles.empty())
            throw ComponentError("no triangles: set triangles (and position) or link a topology with triangles");
        for (const Triangle& t : triangles)
            for (Index i : t)
                if (!indexBelow(i, vertices.size()))
                    throw ComponentError("triangle vertex index " + std::to_string(i) + " is out of range (" +
                                         std::to_string(vertices.size()) + " vertices)");
        bullet_.build(vertices, triangles);
        shape_.vertices = std::move(vertices);
        shape_.triangles = std::move(triangles);
    }

    ObstacleShape shape() const override { return shape_; }

protected:
    bool bulletClosest(const Vec3& p, double range, SurfacePoint& out) const override {
        return bullet_.closest(p, range, out);
    }

private:
    BulletTriangleMesh bullet_;
    ObstacleShape shape_; ///< Triangles, as authored
};

const bool registered = registerComponent<MeshObstacle>(
    {.tag = "MeshObstacle", .description = "A fixed rigid triangle surface (distances through Bullet's tree)"});

} // namespace
} // namespace flexgraph
