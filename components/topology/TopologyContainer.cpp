#include "components/topology/TopologyContainer.h"

#include <algorithm>
#include <map>

#include "components/topology/TopologicalMapping.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"

namespace flexgraph {

TopologyContainer::TopologyContainer() {
    addAlias(d_position, "points");
    addAlias(d_edges, "lines");
    addAlias(d_tetrahedra, "tetras");
    addAlias(d_hexahedra, "hexas");
}

void TopologyContainer::store(Mapped mapped) {
    d_position.setValue(std::move(mapped.points));
    d_triangles.setValue(std::move(mapped.triangles));
    d_tetrahedra.setValue(std::move(mapped.tetrahedra));
}

namespace {

template <class Elements>
void checkIndices(const Elements& elements, std::size_t pointCount, const char* what) {
    for (std::size_t k = 0; k < elements.size(); ++k)
        for (Index i : elements[k])
            if (!indexBelow(i, pointCount))
                throw ComponentError(std::string(what) + " " + std::to_string(k) + " uses point " + std::to_string(i) +
                                     " but there are " + std::to_string(pointCount) + " points");
}

/// The distinct edges of `elements` (local vertex pairs `pairs`), in order of first appearance.
template <class Element, std::size_t N>
std::vector<Edge> uniqueEdges(const std::vector<Element>& elements, const std::array<std::array<int, 2>, N>& pairs) {
    std::vector<Edge> edges;
    std::map<Edge, bool> seen;
    for (const Element& e : elements)
        for (const auto& p : pairs) {
            const Index a = e[p[0]], b = e[p[1]];
            if (seen.emplace(Edge{std::min(a, b), std::max(a, b)}, true).second)
                edges.push_back({a, b});
        }
    return edges;
}

constexpr std::array<std::array<int, 2>, 3> triangleEdgePairs = {{{0, 1}, {1, 2}, {2, 0}}};
constexpr std::array<std::array<int, 2>, 6> tetraEdgePairs = {{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

} // namespace

void TopologyContainer::checkLevel() const {
    const Level l = level();
    const auto refuse = [&](bool present, Level needed, const char* what) {
        if (present && l < needed)
            throw ComponentError("<" + tag() + "> cannot hold " + what + "; use a container of a higher level");
    };
    refuse(!d_edges.value().empty(), Level::Edge, "edges");
    refuse(!d_triangles.value().empty(), Level::Triangle, "triangles");
    refuse(!d_quads.value().empty(), Level::Quad, "quads");
    refuse(!d_tetrahedra.value().empty(), Level::Tetrahedron, "tetrahedra");
    refuse(!d_hexahedra.value().empty(), Level::Hexahedron, "hexahedra");
}

void TopologyContainer::deriveLowerElements() {
    const auto& tets = d_tetrahedra.value();
    if (d_triangles.value().empty() && !tets.empty()) {
        std::vector<Triangle> faces;
        std::map<Triangle, bool> seen;
        for (const Tetrahedron& t : tets)
            for (const Triangle& f : {Triangle{t[1], t[2], t[3]}, Triangle{t[0], t[3], t[2]},
                                      Triangle{t[0], t[1], t[3]}, Triangle{t[0], t[2], t[1]}}) {
                Triangle key = f;
                std::sort(key.begin(), key.end());
                if (seen.emplace(key, true).second)
                    faces.push_back(f);
            }
        d_triangles.setValue(std::move(faces));
    }
    if (d_edges.value().empty()) {
        if (!tets.empty())
            d_edges.setValue(uniqueEdges(tets, tetraEdgePairs));
        else if (!d_triangles.value().empty())
            d_edges.setValue(uniqueEdges(d_triangles.value(), triangleEdgePairs));
    }
}

void TopologyContainer::init(InitContext& ctx) {
    requireMappingsInNode(ctx);
    checkLevel();
    if (const std::size_t n = d_position.value().size(); n > 0) {
        checkIndices(d_edges.value(), n, "edge");
        checkIndices(d_triangles.value(), n, "triangle");
        checkIndices(d_quads.value(), n, "quad");
        checkIndices(d_tetrahedra.value(), n, "tetrahedron");
        checkIndices(d_hexahedra.value(), n, "hexahedron");
    }
    deriveLowerElements();
}

namespace {

template <TopologyContainer::Level L>
class LevelContainer final : public TopologyContainer {
public:
    Level level() const override { return L; }
};

template <TopologyContainer::Level L>
bool registerLevel(const char* tag, const char* what) {
    return registerComponent<LevelContainer<L>>({.tag = tag,
                                                 .description = std::string("Static topology of ") + what +
                                                                " (SOFA's container; filled by the "
                                                                "scene, a loader or a mapping)"});
}

using L = TopologyContainer::Level;
const bool registered =
    registerLevel<L::Point>("PointSetTopologyContainer", "points") &&
    registerLevel<L::Edge>("EdgeSetTopologyContainer", "edges") &&
    registerLevel<L::Triangle>("TriangleSetTopologyContainer", "triangles and their edges") &&
    registerLevel<L::Quad>("QuadSetTopologyContainer", "quads and their edges") &&
    registerLevel<L::Tetrahedron>("TetrahedronSetTopologyContainer", "tetrahedra, their faces and edges") &&
    registerLevel<L::Hexahedron>("HexahedronSetTopologyContainer", "hexahedra");

} // namespace

} // namespace flexgraph
