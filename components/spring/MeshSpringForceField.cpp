/// MeshSpringForceField: a spring on every edge of a topology's elements, as
/// SOFA builds it: the edges of lines, triangles and tetrahedra, the edges and
/// diagonals of quads, and all 28 vertex pairs of hexahedra. A spring's
/// stiffness is the element type's stiffness divided by its rest length
/// (so the value given is in N), likewise damping. `stiffness` and
/// `damping` set every element type, as in SOFA. Physics: SpringNetwork.h.

#include <set>

#include "components/spring/SpringNetwork.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class MeshSpringForceField final : public SpringNetworkForceField {
public:
    Data<double> d_stiffness{this, "stiffness", 0.0, "stiffness of every element type (N; per spring: / length)",
                             rules::nonNegative<double>()};
    Data<double> d_damping{this, "damping", 0.0, "damping of every element type (N s; per spring: / length)",
                           rules::nonNegative<double>()};
    Data<double> d_linesStiffness{this, "linesStiffness", 0.0, "stiffness of edge springs (N)",
                                  rules::nonNegative<double>()};
    Data<double> d_linesDamping{this, "linesDamping", 0.0, "damping of edge springs (N s)",
                                rules::nonNegative<double>()};
    Data<double> d_trianglesStiffness{this, "trianglesStiffness", 0.0, "stiffness of triangle edges (N)",
                                      rules::nonNegative<double>()};
    Data<double> d_trianglesDamping{this, "trianglesDamping", 0.0, "damping of triangle edges (N s)",
                                    rules::nonNegative<double>()};
    Data<double> d_quadsStiffness{this, "quadsStiffness", 0.0, "stiffness of quad edges and diagonals (N)",
                                  rules::nonNegative<double>()};
    Data<double> d_quadsDamping{this, "quadsDamping", 0.0, "damping of quad edges and diagonals (N s)",
                                rules::nonNegative<double>()};
    Data<double> d_tetrahedraStiffness{this, "tetrahedraStiffness", 0.0, "stiffness of tetrahedron edges (N)",
                                       rules::nonNegative<double>()};
    Data<double> d_tetrahedraDamping{this, "tetrahedraDamping", 0.0, "damping of tetrahedron edges (N s)",
                                     rules::nonNegative<double>()};
    Data<double> d_cubesStiffness{this, "cubesStiffness", 0.0, "stiffness of hexahedron vertex pairs (N)",
                                  rules::nonNegative<double>()};
    Data<double> d_cubesDamping{this, "cubesDamping", 0.0, "damping of hexahedron vertex pairs (N s)",
                                rules::nonNegative<double>()};
    Data<bool> d_noCompression{this, "noCompression", false, "springs resist stretching only"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the topology; default: the one in this node or an ancestor",
                              "Topology"};

    MeshSpringForceField() {
        addAlias(d_tetrahedraStiffness, "tetrasStiffness");
        addAlias(d_tetrahedraDamping, "tetrasDamping");
    }

    void init(InitContext& ctx) override {
        state_ = &resolveDependency(ctx, *this, l_state, "mechanical state");
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        if (!isPointKind(state_->kind()))
            throw ComponentError("springs join points (Vec1d, Vec2d, Vec3d); " + state_->path() + " is " +
                                 state_->templateName());
        requireElementsIn(topology.edges(), "edge", topology.path(), *state_);
        requireElementsIn(topology.triangles(), "triangle", topology.path(), *state_);
        requireElementsIn(topology.quads(), "quad", topology.path(), *state_);
        requireElementsIn(topology.tetrahedra(), "tetrahedron", topology.path(), *state_);
        requireElementsIn(topology.hexahedra(), "hexahedron", topology.path(), *state_);
        if (topology.pointCount() > pointCountOf(*state_)) // its points outnumber the state's
            throw ComponentError("the topology " + topology.path() + " uses " + std::to_string(topology.pointCount()) +
                                 " points but " + state_->path() + " has " + std::to_string(state_->size()));
        rest_ = state_->restCenters();
        pairs_.clear();
        springs_.clear();
        for (const Edge& e : topology.edges())
            addPairs(std::vector<Index>(e.begin(), e.end()), {{0, 1}}, d_linesStiffness, d_linesDamping);
        for (const Triangle& t : topology.triangles())
            addPairs(std::vector<Index>(t.begin(), t.end()), {{0, 1}, {1, 2}, {2, 0}}, d_trianglesStiffness,
                     d_trianglesDamping);
        for (const Quad& q : topology.quads())
            addPairs(std::vector<Index>(q.begin(), q.end()), {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}, {1, 3}},
                     d_quadsStiffness, d_quadsDamping);
        for (const Tetrahedron& t : topology.tetrahedra())
            addPairs(std::vector<Index>(t.begin(), t.end()), {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}},
                     d_tetrahedraStiffness, d_tetrahedraDamping);
        std::vector<std::pair<int, int>> allPairs;
        for (int i = 0; i < 8; ++i)
            for (int j = i + 1; j < 8; ++j)
                allPairs.emplace_back(i, j);
        for (const Hexahedron& h : topology.hexahedra())
            addPairs(std::vector<Index>(h.begin(), h.end()), allPairs, d_cubesStiffness, d_cubesDamping);
        if (springs_.empty())
            throw ComponentError("no springs: set a stiffness for an element type the topology has");
    }

    void compileInto(SystemBuilder& builder) override {
        network_.set(&state_->layout(), &state_->layout(), springs_, dofSize(state_->kind()));
        SpringNetworkForceField::compileInto(builder);
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    /// The element type's own value if written, else the shared one.
    double valueFor(const Data<double>& own, const Data<double>& shared) const {
        return own.isSet() ? own.value() : shared.value();
    }

    void addPairs(const std::vector<Index>& nodes, const std::vector<std::pair<int, int>>& pairs,
                  const Data<double>& stiffness, const Data<double>& damping) {
        const double ks = valueFor(stiffness, d_stiffness);
        const double kd = valueFor(damping, d_damping);
        if (ks == 0 && kd == 0)
            return;
        for (const auto& [i, j] : pairs) {
            const Index a = std::min(nodes[i], nodes[j]), b = std::max(nodes[i], nodes[j]);
            if (a == b || !pairs_.insert({a, b}).second)
                continue;
            const double length = (rest_[b] - rest_[a]).norm();
            if (length <= 0)
                throw ComponentError("points " + std::to_string(a) + " and " + std::to_string(b) +
                                     " coincide at rest: a spring between them has no length");
            springs_.push_back({a, b, ks / length, kd / length, length, d_noCompression.value()});
        }
    }

    const MechanicalState* state_ = nullptr;
    std::vector<Vec3> rest_;
    std::set<std::pair<Index, Index>> pairs_;
    std::vector<SpringNetwork::Spring> springs_;
};

const bool registered = registerComponent<MeshSpringForceField>(
    {.tag = "MeshSpringForceField",
     .description = "A spring on every edge of a topology's elements (SOFA's construction)",
     .templateName = "Vec3d",
     .templateAliases = {"Vec1d", "Vec2d"}});

} // namespace
} // namespace flexgraph
