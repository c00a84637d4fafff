/// Tetra2TriangleTopologicalMapping (SOFA's tag): fills a
/// TriangleSetTopologyContainer with the boundary surface of the input's
/// tetrahedra, the faces belonging to exactly one tetrahedron, oriented
/// outward (framework/topology/BoundarySurface.h), e.g. for a MeshObstacle,
/// contact or a VTKExporter. The output shares the input's points (same
/// indices) and gets a copy of their coordinates; its edges are those of the
/// surface triangles.

#include <algorithm>

#include "components/topology/TopologicalMapping.h"
#include "framework/core/ObjectFactory.h"
#include "framework/topology/BoundarySurface.h"

namespace flexgraph {

namespace {

class Tetra2TriangleTopologicalMapping final : public TopologicalMapping {
public:
    Data<bool> d_flipNormals{this, "flipNormals", false,
                             "orient the triangles inward (reversed vertex order) instead of outward"};
    // SOFA's options for topology changes during a run; flexgraph topologies are static.
    Data<bool> d_noNewTriangles{this, "noNewTriangles", false,
                                "SOFA: add no triangles when tetrahedra are removed during a run; flexgraph "
                                "topologies do not change, so this changes nothing (a notice says so)"};
    Data<bool> d_noInitialTriangles{this, "noInitialTriangles", false,
                                    "SOFA: start with no triangles and list only those that topology changes "
                                    "uncover; flexgraph topologies do not change, so only false is accepted"};

    void init(InitContext& ctx) override {
        if (d_noInitialTriangles.value())
            throw ComponentError("noInitialTriangles=true would leave the output empty: flexgraph topologies do "
                                 "not change during a run, so no triangle would ever be added");
        if (d_noNewTriangles.value())
            ctx.diagnostics().notice(location(), path(),
                                     "noNewTriangles changes nothing: flexgraph topologies do not change during a "
                                     "run");
        const Topology& input = resolveInput(ctx);
        MappableTopology& output = resolveOutput();
        if (output.level() < MappableTopology::Level::Triangle)
            throw ComponentError(
                "output " + output.path() + " is a <" + output.tag() +
                ">, which cannot hold triangles; use a TriangleSetTopologyContainer or a MeshTopology");
        if (input.tetrahedra().empty())
            throw ComponentError("input " + input.path() + " (<" + input.tag() + ">) has no tetrahedra");
        BoundarySurface surface = extractBoundarySurface(input.tetrahedra());
        if (d_flipNormals.value())
            for (Triangle& t : surface.triangles)
                std::swap(t[1], t[2]);
        MappableTopology::Mapped mapped;
        mapped.points = input.points();
        mapped.triangles = std::move(surface.triangles);
        output.receive(*this, std::move(mapped));
    }
};

const bool registered = registerComponent<Tetra2TriangleTopologicalMapping>(
    {.tag = "Tetra2TriangleTopologicalMapping",
     .description = "The outward boundary triangles of the input's tetrahedra, in a TriangleSetTopologyContainer"});

} // namespace
} // namespace flexgraph
