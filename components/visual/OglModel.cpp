/// OglModel: the surface of a deformable object for snapshots, following its
/// mechanical state (SOFA's tag; here it reads the state in its node or an
/// ancestor directly, as SOFA's OglModel under an IdentityMapping would).
/// A topology with tetrahedra is drawn by their boundary surface
/// (framework/topology/BoundarySurface.h; a container's triangle list would
/// also hold the inner faces), so the paper's tetrahedral ring is drawn by its
/// outer faces; otherwise the topology's triangles are drawn. Normals are per vertex,
/// area-weighted over the current triangles, recomputed for every frame.
/// With colorField (ScalarColoring.h) the surface shows a scalar through a
/// colour map, e.g. the FEM's elementEnergyDensity, each tetrahedron's value
/// averaged to its corners by rest volume; `lighting="false"` draws the map's
/// colours unshaded, exactly as the map gives them.

#include "components/visual/ScalarColoring.h"
#include "components/visual/VisualColor.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/render/VisualModel.h"
#include "framework/topology/BoundarySurface.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class OglModel final : public VisualModel {
public:
    Data<std::string> d_color{this, "color", "0.2 0.45 0.85", "surface colour: a name or 'r g b [a]' in [0, 1]",
                              colorRule()};
    Link<MechanicalState> l_state{this, "mstate", "state giving the vertices; default: the one in context",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology",
                              "topology giving the triangles (or tetrahedra); default: the one in context", "Topology"};
    ScalarColoring coloring_{this, "tetrahedron", "tetrahedra"};
    Data<bool> d_lighting{this, "lighting", true,
                          "shade the surface; false: flat vertex colours (a colour map's values read exactly)"};

    void init(InitContext& ctx) override {
        state_ = &resolveDependency(ctx, *this, l_state, "mechanical state");
        Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        // A volume's container also lists its inner faces (as SOFA's do): draw only the boundary.
        triangles_ = topology.tetrahedra().empty() ? topology.triangles()
                                                   : extractBoundarySurface(topology.tetrahedra()).triangles;
        if (triangles_.empty())
            throw ComponentError("the topology '" + topology.path() + "' has no triangles or tetrahedra to draw");
        for (const Triangle& t : triangles_)
            requireIndicesIn(t, *state_, "triangle vertex");
        initColoring(topology);
    }

    void draw(RenderScene& scene) const override {
        const std::vector<Vec3> points = state_->centers();
        const RenderColor color = colorOf(d_color);
        const auto [values, range] = coloring_.prepare(scene);
        SurfaceMesh& mesh = scene.addMesh();
        mesh.lit = d_lighting.value();
        for (std::size_t i = 0; i < points.size(); ++i)
            mesh.addVertex(points[i], Vec3::UnitZ(), values.empty() ? color : coloring_.color(values[i], range));
        for (const Triangle& t : triangles_)
            mesh.addTriangle(t[0], t[1], t[2]);
        mesh.computeNormals();
    }

private:
    /// Per-tetrahedron fields are averaged to the corners by rest volume.
    void initColoring(const Topology& topology) {
        std::vector<Index> corners;
        std::vector<double> volumes;
        if (!coloring_.active()) {
            coloring_.init(0, corners, 4, volumes); // checks showColorBar alone
            return;
        }
        const std::vector<Vec3> rest = state_->restCenters();
        for (const Tetrahedron& t : topology.tetrahedra()) {
            for (Index i : t)
                requireIndexBelow(i, rest.size(), state_->path(), "tetrahedron vertex");
            corners.insert(corners.end(), t.begin(), t.end());
            const Vec3& a = rest[t[0]];
            volumes.push_back(std::abs((rest[t[1]] - a).dot((rest[t[2]] - a).cross(rest[t[3]] - a))) / 6);
        }
        coloring_.init(state_->size(), corners, 4, volumes);
    }

    const MechanicalState* state_ = nullptr;
    std::vector<Triangle> triangles_;
};

const bool registered = registerComponent<OglModel>(
    {.tag = "OglModel",
     .description = "Draws the triangles (or the boundary of the tetrahedra) of a topology at the current state"});

} // namespace
} // namespace flexgraph
