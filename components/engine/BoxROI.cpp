/// BoxROI: selects the points, and the elements, that lie inside one or more
/// axis-aligned boxes (SOFA's tag and fields). Its outputs (indices, ...)
/// are read by other components through links: indices="@box.indices".
/// The elements tested are those given (edges="@loader.edges", ...), else
/// those of the topology in its context; computeEdges=false and its
/// siblings leave a kind out. The selection is made once, at init, on the
/// rest positions: doUpdate (SOFA's re-selection every step) is refused.

#include <array>

#include "components/topology/TopologyChoice.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

using Box = std::array<double, 6>;

class BoxROI final : public Component {
public:
    Data<std::vector<Box>> d_box{this, "box", {}, "boxes 'xmin ymin zmin xmax ymax zmax' (m)"};
    Data<std::vector<Vec3>> d_position{
        this, "position", {}, "points to test; default: the rest positions of the state in this node"};
    Data<bool> d_strict{this, "strict", true,
                        "an element is inside when all its points are (true) or when its centre is (false)"};
    Link<Topology> l_topology{this, "topology", "elements to test; default: the topology in this node, if any",
                              "Topology"};
    Link<Base> l_src{this, "src", "a loader or topology whose same-named fields (position, edges, ...) fill these",
                     "component", BaseLink::Role::Source};
    Data<std::vector<Edge>> d_edges{this, "edges", {}, "edges to test, instead of the topology's"};
    Data<std::vector<Triangle>> d_triangles{this, "triangles", {}, "triangles to test, instead of the topology's"};
    Data<std::vector<Quad>> d_quads{this, "quads", {}, "quads to test, instead of the topology's"};
    Data<std::vector<Tetrahedron>> d_tetrahedra{
        this, "tetrahedra", {}, "tetrahedra to test, instead of the topology's"};
    Data<std::vector<Hexahedron>> d_hexahedra{this, "hexahedra", {}, "hexahedra to test, instead of the topology's"};
    Data<bool> d_computeEdges{this, "computeEdges", true, "select edges"};
    Data<bool> d_computeTriangles{this, "computeTriangles", true, "select triangles"};
    Data<bool> d_computeQuads{this, "computeQuads", true, "select quads"};
    Data<bool> d_computeTetrahedra{this, "computeTetrahedra", true, "select tetrahedra"};
    Data<bool> d_computeHexahedra{this, "computeHexahedra", true, "select hexahedra"};
    Data<bool> d_doUpdate{this, "doUpdate", false,
                          "SOFA's re-selection at every step; flexgraph selects once, at init, so only false"};

    Data<std::vector<Index>> d_indices{this, "indices", {}, "indices of the points inside", {}, BaseData::Kind::Output};
    Data<std::vector<Vec3>> d_pointsInROI{this, "pointsInROI", {}, "the points inside", {}, BaseData::Kind::Output};
    Data<std::vector<Index>> d_edgeIndices{this, "edgeIndices",         {}, "indices of the edges inside",
                                           {},   BaseData::Kind::Output};
    Data<std::vector<Index>> d_triangleIndices{this, "triangleIndices",     {}, "indices of the triangles inside",
                                               {},   BaseData::Kind::Output};
    Data<std::vector<Index>> d_quadIndices{this, "quadIndices",         {}, "indices of the quads inside",
                                           {},   BaseData::Kind::Output};
    Data<std::vector<Index>> d_tetrahedronIndices{this, "tetrahedronIndices",  {}, "indices of the tetrahedra inside",
                                                  {},   BaseData::Kind::Output};
    Data<std::vector<Index>> d_hexahedronIndices{this, "hexahedronIndices",   {}, "indices of the hexahedra inside",
                                                 {},   BaseData::Kind::Output};
    Data<std::vector<Edge>> d_edgesInROI{this, "edgesInROI", {}, "the edges inside", {}, BaseData::Kind::Output};
    Data<std::vector<Triangle>> d_trianglesInROI{this, "trianglesInROI",      {}, "the triangles inside",
                                                 {},   BaseData::Kind::Output};
    Data<std::vector<Tetrahedron>> d_tetrahedraInROI{this, "tetrahedraInROI",     {}, "the tetrahedra inside",
                                                     {},   BaseData::Kind::Output};
    Data<unsigned> d_count{this, "nbIndices", 0, "number of points inside", {}, BaseData::Kind::Output};

    void init(InitContext& ctx) override {
        if (d_box.value().empty())
            throw ComponentError("no box given: set box=\"xmin ymin zmin xmax ymax zmax\"");
        boxes_ = d_box.value();
        for (Box& b : boxes_)
            for (int k = 0; k < 3; ++k)
                if (b[k] > b[k + 3])
                    std::swap(b[k], b[k + 3]);
        if (d_doUpdate.value())
            throw ComponentError("doUpdate=true: flexgraph's BoxROI selects once, at init, on the rest positions");
        points_ = d_position.isSet() || l_src.boundObject() != nullptr ? d_position.value() : defaultPoints(ctx);
        selectPoints();
        Topology* topology = l_topology.get();
        if (topology == nullptr && !elementsGiven())
            topology = volumeTopologyInContext(ctx, *node()); // TopologyChoice.h
        if (topology != nullptr)
            ctx.require(*topology);
        selectElements(topology);
    }

private:
    std::vector<Vec3> defaultPoints(InitContext& ctx) {
        MechanicalState* state = findInContext<MechanicalState>(*node(), "mechanical state");
        if (state == nullptr)
            throw ComponentError("no points to test: set position, or put the BoxROI beside a MechanicalObject");
        ctx.require(*state);
        return state->restCenters();
    }

    bool inside(const Vec3& p) const {
        for (const Box& b : boxes_)
            if (p.x() >= b[0] && p.y() >= b[1] && p.z() >= b[2] && p.x() <= b[3] && p.y() <= b[4] && p.z() <= b[5])
                return true;
        return false;
    }

    void selectPoints() {
        std::vector<Index> indices;
        std::vector<Vec3> inRoi;
        for (std::size_t i = 0; i < points_.size(); ++i)
            if (inside(points_[i])) {
                indices.push_back(static_cast<Index>(i));
                inRoi.push_back(points_[i]);
            }
        d_count.setValue(static_cast<unsigned>(indices.size()));
        d_indices.setValue(std::move(indices));
        d_pointsInROI.setValue(std::move(inRoi));
    }

    template <class Element>
    bool elementInside(const Element& e) const {
        Vec3 centre = Vec3::Zero();
        for (Index i : e) {
            if (!indexBelow(i, points_.size()))
                throw ComponentError("an element uses point " + std::to_string(i) + " but only " +
                                     std::to_string(points_.size()) + " points are tested");
            if (d_strict.value() && !inside(points_[i]))
                return false;
            centre += points_[i];
        }
        return d_strict.value() || inside(centre / static_cast<double>(e.size()));
    }

    template <class Element>
    void select(const std::vector<Element>& elements, Data<std::vector<Index>>& indices,
                Data<std::vector<Element>>* selected) {
        std::vector<Index> idx;
        std::vector<Element> chosen;
        for (std::size_t k = 0; k < elements.size(); ++k)
            if (elementInside(elements[k])) {
                idx.push_back(static_cast<Index>(k));
                chosen.push_back(elements[k]);
            }
        indices.setValue(std::move(idx));
        if (selected != nullptr)
            selected->setValue(std::move(chosen));
    }

    bool elementsGiven() const {
        return d_edges.isSet() || d_triangles.isSet() || d_quads.isSet() || d_tetrahedra.isSet() ||
               d_hexahedra.isSet() || l_src.boundObject() != nullptr;
    }

    /// The given elements of one kind (written, or followed from src) when
    /// any are given, else the topology's (none without one).
    template <class Element>
    const std::vector<Element>& tested(const Data<std::vector<Element>>& given,
                                       const std::vector<Element>& (Topology::*ofTopology)() const,
                                       const Topology* topology) const {
        static const std::vector<Element> none;
        if (elementsGiven())
            return given.value();
        return topology == nullptr ? none : (topology->*ofTopology)();
    }

    void selectElements(const Topology* t) {
        if (d_computeEdges.value())
            select(tested(d_edges, &Topology::edges, t), d_edgeIndices, &d_edgesInROI);
        if (d_computeTriangles.value())
            select(tested(d_triangles, &Topology::triangles, t), d_triangleIndices, &d_trianglesInROI);
        if (d_computeQuads.value())
            select<Quad>(tested(d_quads, &Topology::quads, t), d_quadIndices, nullptr);
        if (d_computeTetrahedra.value())
            select(tested(d_tetrahedra, &Topology::tetrahedra, t), d_tetrahedronIndices, &d_tetrahedraInROI);
        if (d_computeHexahedra.value())
            select<Hexahedron>(tested(d_hexahedra, &Topology::hexahedra, t), d_hexahedronIndices, nullptr);
    }

    std::vector<Box> boxes_;
    std::vector<Vec3> points_;
};

const bool registered =
    registerComponent<BoxROI>({.tag = "BoxROI",
                               .description = "Selects the points and elements inside axis-aligned boxes",
                               .templateName = "Vec3d",
                               .templateAliases = {"Rigid3d"}});

} // namespace
} // namespace flexgraph
