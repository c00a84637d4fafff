/// Hexa2TetraTopologicalMapping (SOFA's tag and fields): fills a
/// TetrahedronSetTopologyContainer with the input's hexahedra split into 6
/// tetrahedra each (HexahedronSplit.h: SOFA's split around the diagonal
/// c0-c6, conforming on a grid, optionally mirrored cell by cell with
/// `swapping`). When the input has point coordinates, each tetrahedron is
/// ordered to have a positive volume, and a flat one is an error naming its
/// hexahedron. The output shares the input's points (same indices), and gets
/// a copy of their coordinates.

#include <cmath>

#include "components/topology/HexahedronSplit.h"
#include "components/topology/RegularGridTopology.h"
#include "components/topology/TopologicalMapping.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"

namespace flexgraph {

namespace {

double signedVolume(const Tetrahedron& t, const std::vector<Vec3>& x) {
    return (x[t[1]] - x[t[0]]).dot((x[t[2]] - x[t[0]]).cross(x[t[3]] - x[t[0]])) / 6;
}

class Hexa2TetraTopologicalMapping final : public TopologicalMapping {
public:
    Data<bool> d_swapping{this, "swapping", false,
                          "mirror the split cell by cell (x for even x, y for odd y, z for odd z) so that the "
                          "diagonals alternate, against the bias of one diagonal direction; needs a "
                          "RegularGridTopology input"};

    void init(InitContext& ctx) override {
        const Topology& input = resolveInput(ctx);
        MappableTopology& output = resolveOutput();
        if (output.level() < MappableTopology::Level::Tetrahedron)
            throw ComponentError(
                "output " + output.path() + " is a <" + output.tag() +
                ">, which cannot hold tetrahedra; use a TetrahedronSetTopologyContainer or a MeshTopology");
        const std::vector<Hexahedron>& hexahedra = input.hexahedra();
        if (hexahedra.empty())
            throw ComponentError("input " + input.path() +
                                 " has no hexahedra (a RegularGridTopology needs n >= 2 on every axis)");
        const auto* grid = dynamic_cast<const RegularGridTopology*>(&input);
        if (d_swapping.value() && grid == nullptr)
            throw ComponentError("swapping needs the cell coordinates of a RegularGridTopology input; " + input.path() +
                                 " is a <" + input.tag() + ">");
        const std::vector<Vec3>& x = input.points();
        const std::size_t pointCount = input.pointCount();
        MappableTopology::Mapped mapped;
        mapped.points = x;
        mapped.tetrahedra.reserve(6 * hexahedra.size());
        for (std::size_t h = 0; h < hexahedra.size(); ++h) {
            for (Index v : hexahedra[h])
                if (!indexBelow(v, pointCount))
                    throw ComponentError("hexahedron " + std::to_string(h) + " uses point " + std::to_string(v) +
                                         " but the input has " + std::to_string(pointCount) + " points");
            std::array<bool, 3> mirrors{false, false, false};
            if (d_swapping.value()) {
                const auto& n = grid->nodesPerAxis();
                const Index cx = n[0] - 1, cy = n[1] - 1;
                mirrors = hexsplit::swappingMirrors(h % cx, (h / cx) % cy, h / (cx * cy));
            }
            for (Tetrahedron t : hexsplit::split(hexahedra[h], mirrors)) {
                if (!x.empty())
                    orient(t, x, h);
                mapped.tetrahedra.push_back(t);
            }
        }
        output.receive(*this, std::move(mapped));
    }

private:
    static void orient(Tetrahedron& t, const std::vector<Vec3>& x, std::size_t hexahedron) {
        const double v = signedVolume(t, x);
        if (v < 0)
            std::swap(t[2], t[3]);
        else if (!(v > 0))
            throw ComponentError("hexahedron " + std::to_string(hexahedron) +
                                 " gives a flat tetrahedron: it is degenerate or its corners are not in SOFA's "
                                 "order (c0..c3 one face, c4..c7 the opposite face)");
    }
};

const bool registered = registerComponent<Hexa2TetraTopologicalMapping>(
    {.tag = "Hexa2TetraTopologicalMapping",
     .description = "Splits each hexahedron of the input topology into 6 positive tetrahedra (conforming) in a "
                    "TetrahedronSetTopologyContainer"});

} // namespace
} // namespace flexgraph
