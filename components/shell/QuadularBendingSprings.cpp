/// QuadularBendingSprings<Vec3d> (SOFA's tag and fields): for each edge (a, b)
/// shared by exactly two quads, two linear springs, one through each end: from
/// a's other neighbour in the first quad to a's other neighbour in the second,
/// and likewise for b (on a grid: springs two cells long, across the edge).
/// This is SOFA's construction, duplicates included: on a grid the spring
/// through a vertex is made once for each of the two edges along it that have
/// quads on both sides, as SOFA makes it. Rest lengths come from the rest
/// shape. Physics: SpringNetwork.h (E = 1/2 k (d - L)^2, exact Hessian;
/// damping along the spring, implicit where SOFA's is explicit).

#include <map>
#include <utility>

#include "components/spring/SpringNetwork.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class QuadularBendingSprings final : public SpringNetworkForceField {
public:
    Data<double> d_stiffness{this, "stiffness", 100000.0, "stiffness of every spring (N/m); SOFA's default 1e5",
                             rules::nonNegative<double>()};
    Data<double> d_damping{this, "damping", 1.0,
                           "damping along every spring (N s/m), implicit (SOFA: explicit); SOFA's default 1",
                           rules::nonNegative<double>()};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the quads; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        const std::vector<Quad>& quads = topology.quads();
        if (quads.empty())
            throw ComponentError(topology.path() + " has no quads");
        const std::vector<Vec3> rest = state_->restCenters();
        // Each edge (a, b) as the quad walks it, with the quad and the corner index k of a (b is at k + 1).
        std::map<std::pair<Index, Index>, std::vector<std::pair<std::size_t, int>>> around;
        for (std::size_t q = 0; q < quads.size(); ++q)
            for (int k = 0; k < 4; ++k) {
                if (quads[q][k] >= rest.size())
                    throw ComponentError("quad " + std::to_string(q) + " uses point " + std::to_string(quads[q][k]) +
                                         ", but " + state_->path() + " has " + std::to_string(rest.size()));
                const Index a = quads[q][k], b = quads[q][(k + 1) % 4];
                around[{std::min(a, b), std::max(a, b)}].push_back({q, k});
            }
        springs_.clear();
        for (const auto& [edge, sides] : around) {
            if (sides.size() != 2)
                continue;
            for (const Index end : {edge.first, edge.second}) {
                const Index from = otherNeighbour(quads[sides[0].first], sides[0].second, end);
                const Index to = otherNeighbour(quads[sides[1].first], sides[1].second, end);
                const double length = (rest[to] - rest[from]).norm();
                if (!(length > 0))
                    throw ComponentError("quads " + std::to_string(sides[0].first) + " and " +
                                         std::to_string(sides[1].first) + " around the edge " +
                                         std::to_string(edge.first) + " " + std::to_string(edge.second) +
                                         " give a spring of zero rest length between points " + std::to_string(from) +
                                         " and " + std::to_string(to));
                springs_.push_back({from, to, d_stiffness.value(), d_damping.value(), length, false});
            }
        }
        if (springs_.empty())
            throw ComponentError(topology.path() + " has no edge shared by two quads: no bending spring");
    }

    void compileInto(SystemBuilder& builder) override {
        network_.set(&state_->layout(), &state_->layout(), springs_, 3);
        SpringNetworkForceField::compileInto(builder);
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    /// The corner of quad q next to `end` that is not on the edge (q[k], q[k + 1]).
    static Index otherNeighbour(const Quad& q, int k, Index end) {
        return end == q[k] ? q[(k + 3) % 4] : q[(k + 2) % 4];
    }

    const MechanicalState* state_ = nullptr;
    std::vector<SpringNetwork::Spring> springs_;
};

const bool registered = registerComponent<QuadularBendingSprings>(
    {.tag = "QuadularBendingSprings",
     .description = "Two springs across every edge shared by two quads, through its ends (SOFA's bending springs of "
                    "quad meshes)",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
