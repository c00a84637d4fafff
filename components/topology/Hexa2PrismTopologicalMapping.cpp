/// Hexa2PrismTopologicalMapping (SOFA's tag and fields): fills a MeshTopology
/// with the input's hexahedra split into 2 prisms each, as SOFA splits them:
/// along the diagonal face c0 c5 c6 c3, the prisms
///   (c0 c5 c1 | c3 c6 c2) and (c0 c4 c5 | c3 c7 c6)
/// (triangles of the face c0 c1 c5 c4, extruded along the edges c0-c3,
/// c1-c2, c5-c6, c4-c7). Neighbouring cells of a grid cut their shared faces
/// c0 c1 c5 c4 / c3 c2 c6 c7 along the same diagonal, so the prisms conform.
/// The output shares the input's points (same indices), and gets a copy of
/// their coordinates. SOFA's output is a prism container; flexgraph's
/// containers that hold prisms are MeshTopology (components/topology/SolidCells.h).

#include "components/topology/SolidCells.h"
#include "components/topology/TopologicalMapping.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"

namespace flexgraph {

namespace {

class Hexa2PrismTopologicalMapping final : public TopologicalMapping {
public:
    void init(InitContext& ctx) override {
        const Topology& input = resolveInput(ctx);
        MappableTopology& output = resolveOutput();
        if (dynamic_cast<const SolidCells*>(&output) == nullptr)
            throw ComponentError("output " + output.path() + " is a <" + output.tag() +
                                 ">, which cannot hold prisms; use a MeshTopology");
        const std::vector<Hexahedron>& hexahedra = input.hexahedra();
        if (hexahedra.empty())
            throw ComponentError("input " + input.path() +
                                 " has no hexahedra (a RegularGridTopology needs n >= 2 on every axis)");
        const std::size_t pointCount = input.pointCount();
        MappableTopology::Mapped mapped;
        mapped.points = input.points();
        mapped.prisms.reserve(2 * hexahedra.size());
        for (std::size_t h = 0; h < hexahedra.size(); ++h) {
            const Hexahedron& c = hexahedra[h];
            for (Index v : c)
                if (!indexBelow(v, pointCount))
                    throw ComponentError("hexahedron " + std::to_string(h) + " uses point " + std::to_string(v) +
                                         " but the input has " + std::to_string(pointCount) + " points");
            mapped.prisms.push_back({c[0], c[5], c[1], c[3], c[6], c[2]});
            mapped.prisms.push_back({c[0], c[4], c[5], c[3], c[7], c[6]});
        }
        output.receive(*this, std::move(mapped));
    }
};

const bool registered = registerComponent<Hexa2PrismTopologicalMapping>(
    {.tag = "Hexa2PrismTopologicalMapping",
     .description = "Splits each hexahedron of the input topology into 2 prisms (SOFA's split along the diagonal "
                    "face c0 c5 c6 c3) in a MeshTopology"});

} // namespace
} // namespace flexgraph
